/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcControlFunctions.H"

Foam::FixedList<Foam::scalarField, 3> Foam::bfc::controlFunctions
(
    const block& blk,
    const bool fromBoundary
)
{
    FixedList<scalarField, 3> phi;
    const label N[3] = {blk.nCells(0), blk.nCells(1), blk.nCells(2)};

    for (label m = 0; m < 3; ++m)
    {
        phi[m].setSize(blk.nPoints(), 0);
    }

    if (fromBoundary)
    {
        for (label m = 0; m < 3; ++m)
        {
            scalarField& f = phi[m];
            if (N[m] < 2) continue;

            const label n1 = (m + 1) % 3;
            const label n2 = (m + 2) % 3;

            // raw values on all points (used on the faces)
            label q[3];
            for (q[2] = 0; q[2] <= N[2]; ++q[2])
            for (q[1] = 0; q[1] <= N[1]; ++q[1])
            for (q[0] = 0; q[0] <= N[0]; ++q[0])
            {
                label c[3] = {q[0], q[1], q[2]};
                c[m] = min(max(q[m], 1), N[m] - 1);
                label lo[3] = {c[0], c[1], c[2]};
                label hi[3] = {c[0], c[1], c[2]};
                --lo[m];
                ++hi[m];
                const point& x0 = blk.x(c[0], c[1], c[2]);
                const point& xl = blk.x(lo[0], lo[1], lo[2]);
                const point& xh = blk.x(hi[0], hi[1], hi[2]);
                const vector xm = 0.5*(xh - xl);
                const vector xmm = xh - 2*x0 + xl;
                f[blk.index(q[0], q[1], q[2])] =
                    -(xm & xmm)/max(magSqr(xm), VSMALL);
            }

            // interior: 2-D TFI across (n1, n2) from the 4 side faces
            scalarField g(f);
            auto F = [&](label a, label b, label mm) -> scalar
            {
                label r[3];
                r[m] = mm;
                r[n1] = a;
                r[n2] = b;
                return f[blk.index(r[0], r[1], r[2])];
            };
            for (q[2] = 0; q[2] <= N[2]; ++q[2])
            for (q[1] = 0; q[1] <= N[1]; ++q[1])
            for (q[0] = 0; q[0] <= N[0]; ++q[0])
            {
                const label a = q[n1];
                const label b = q[n2];
                if (a == 0 || a == N[n1] || b == 0 || b == N[n2]) continue;
                const scalar u = scalar(a)/N[n1];
                const scalar v = scalar(b)/N[n2];
                const label mm = q[m];
                g[blk.index(q[0], q[1], q[2])] =
                    (1 - u)*F(0, b, mm) + u*F(N[n1], b, mm)
                  + (1 - v)*F(a, 0, mm) + v*F(a, N[n2], mm)
                  - (1 - u)*(1 - v)*F(0, 0, mm) - u*(1 - v)*F(N[n1], 0, mm)
                  - (1 - u)*v*F(0, N[n2], mm) - u*v*F(N[n1], N[n2], mm);
            }
            f = g;
        }
    }

    for (const attraction& a : blk.attractions())
    {
        const label m = a.face/2;
        const scalar xi0 = (a.face % 2)*N[m];
        label q[3];
        for (q[2] = 0; q[2] <= N[2]; ++q[2])
        for (q[1] = 0; q[1] <= N[1]; ++q[1])
        for (q[0] = 0; q[0] <= N[0]; ++q[0])
        {
            const scalar dxi = q[m] - xi0;
            const scalar sgn = dxi > 0 ? 1 : (dxi < 0 ? -1 : 0);
            phi[m][blk.index(q[0], q[1], q[2])] -=
                a.amplitude*sgn*std::exp(-a.decay*mag(dxi)/N[m]);
        }
    }

    return phi;
}
