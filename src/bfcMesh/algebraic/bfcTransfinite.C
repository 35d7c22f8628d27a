/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcTransfinite.H"

Foam::scalarList Foam::bfc::gradedDistribution
(
    const label n,
    const scalar ratio
)
{
    scalarList s(n + 1);
    if (n == 1 || mag(ratio - 1) < SMALL)
    {
        forAll(s, i) s[i] = scalar(i)/n;
        return s;
    }
    const scalar q = std::pow(ratio, 1.0/(n - 1));
    const scalar qn = std::pow(q, n);
    forAll(s, i)
    {
        s[i] = (1 - std::pow(q, i))/(1 - qn);
    }
    s[0] = 0;
    s[n] = 1;
    return s;
}


namespace
{
using namespace Foam;

//- Index of the point at parameter position t along edge e of the block
FixedList<label, 3> edgePoint(const bfc::block& blk, const label e, const label t)
{
    const label d = e/4;
    FixedList<label, 3> ijk = blk.cornerIJK(bfc::block::edgeCorners[e][0]);
    ijk[d] = t;
    return ijk;
}

} // End anonymous namespace


void Foam::bfc::transfinite
(
    const meshDescription& desc,
    const label b,
    block& blk
)
{
    pointField& x = blk.points();
    const pointField& verts = desc.vertices();

    scalarList s[3];
    for (label d = 0; d < 3; ++d)
    {
        s[d] = gradedDistribution(blk.nCells(d), blk.grading(d));
    }

    const label ni = blk.nCells(0);
    const label nj = blk.nCells(1);
    const label nk = blk.nCells(2);

    // Corners
    for (label c = 0; c < 8; ++c)
    {
        const FixedList<label, 3> ijk = blk.cornerIJK(c);
        x[blk.index(ijk[0], ijk[1], ijk[2])] = verts[blk.vertex(c)];
    }

    // Edges
    for (label e = 0; e < 12; ++e)
    {
        const label d = e/4;
        const label va = blk.vertex(block::edgeCorners[e][0]);
        const label vb = blk.vertex(block::edgeCorners[e][1]);
        const curvedEdge* ce = desc.findEdge(va, vb);
        const labelList& surfs = desc.edgeSurfaces(va, vb);

        for (label t = 1; t < blk.nCells(d); ++t)
        {
            const scalar st = s[d][t];
            point p;
            if (ce)
            {
                p = ce->position(va, st);
            }
            else
            {
                p = (1 - st)*verts[va] + st*verts[vb];
                for (const label si : surfs)
                {
                    p = desc.surfaces()[si].project(p);
                }
            }
            const FixedList<label, 3> ijk = edgePoint(blk, e, t);
            x[blk.index(ijk[0], ijk[1], ijk[2])] = p;
        }
    }

    // Faces: 2-D TFI in the two tangential directions, then projection
    for (label f = 0; f < 6; ++f)
    {
        const label dn = f/2;
        const label d1 = (dn + 1) % 3;
        const label d2 = (dn + 2) % 3;
        const label fixedIdx = (f % 2)*blk.nCells(dn);
        const label surf = desc.faceSurface(b, f);

        FixedList<label, 3> ijk;
        ijk[dn] = fixedIdx;

        auto X = [&](const label a, const label c) -> point
        {
            FixedList<label, 3> q;
            q[dn] = fixedIdx;
            q[d1] = a;
            q[d2] = c;
            return x[blk.index(q[0], q[1], q[2])];
        };

        const label n1 = blk.nCells(d1);
        const label n2 = blk.nCells(d2);

        for (label a = 1; a < n1; ++a)
        {
            for (label c = 1; c < n2; ++c)
            {
                const scalar u = s[d1][a];
                const scalar v = s[d2][c];
                point p =
                    (1 - u)*X(0, c) + u*X(n1, c)
                  + (1 - v)*X(a, 0) + v*X(a, n2)
                  - (1 - u)*(1 - v)*X(0, 0) - u*(1 - v)*X(n1, 0)
                  - (1 - u)*v*X(0, n2) - u*v*X(n1, n2);
                if (surf >= 0)
                {
                    p = desc.surfaces()[surf].project(p);
                }
                ijk[d1] = a;
                ijk[d2] = c;
                x[blk.index(ijk[0], ijk[1], ijk[2])] = p;
            }
        }
    }

    // Interior: 3-D TFI (Boolean sum of the face, edge and corner terms)
    auto P = [&](const label i, const label j, const label k) -> const point&
    {
        return x[blk.index(i, j, k)];
    };

    for (label k = 1; k < nk; ++k)
    {
        const scalar w = s[2][k];
        for (label j = 1; j < nj; ++j)
        {
            const scalar v = s[1][j];
            for (label i = 1; i < ni; ++i)
            {
                const scalar u = s[0][i];
                const scalar U[2] = {1 - u, u};
                const scalar V[2] = {1 - v, v};
                const scalar W[2] = {1 - w, w};
                const label I[2] = {0, ni};
                const label J[2] = {0, nj};
                const label K[2] = {0, nk};

                point p(Zero);
                for (label a = 0; a < 2; ++a)
                {
                    p += U[a]*P(I[a], j, k) + V[a]*P(i, J[a], k)
                       + W[a]*P(i, j, K[a]);
                    for (label c = 0; c < 2; ++c)
                    {
                        p -= U[a]*V[c]*P(I[a], J[c], k)
                           + V[a]*W[c]*P(i, J[a], K[c])
                           + U[a]*W[c]*P(I[a], j, K[c]);
                        for (label e = 0; e < 2; ++e)
                        {
                            p += U[a]*V[c]*W[e]*P(I[a], J[c], K[e]);
                        }
                    }
                }
                x[blk.index(i, j, k)] = p;
            }
        }
    }
}
