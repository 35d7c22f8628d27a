/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcCubicSpline.H"

namespace
{
using namespace Foam;

template<class Type>
void solveSpline(const UList<Type>& x, UList<Type>& d)
{
    const label n = x.size();
    if (n < 2)
    {
        forAll(d, i) d[i] = Zero;
        return;
    }
    if (n == 2)
    {
        d[0] = d[1] = x[1] - x[0];
        return;
    }

    // Tridiagonal system a_i d_{i-1} + b_i d_i + c_i d_{i+1} = r_i (Thomas)
    List<scalar> cp(n);
    List<Type> rp(n);

    const label m = n - 1;
    // row 0
    scalar b = 1, c = 2;
    Type r = 0.5*(-5*x[0] + 4*x[1] + x[2]);
    cp[0] = c/b;
    rp[0] = r/b;
    for (label i = 1; i < m; ++i)
    {
        const scalar a = 1;
        b = 4;
        c = 1;
        r = 3*(x[i + 1] - x[i - 1]);
        const scalar den = b - a*cp[i - 1];
        cp[i] = c/den;
        rp[i] = (r - a*rp[i - 1])/den;
    }
    {
        const scalar a = 2;
        b = 1;
        r = 0.5*(5*x[m] - 4*x[m - 1] - x[m - 2]);
        const scalar den = b - a*cp[m - 1];
        rp[m] = (r - a*rp[m - 1])/den;
    }

    d[m] = rp[m];
    for (label i = m - 1; i >= 0; --i)
    {
        d[i] = rp[i] - cp[i]*d[i + 1];
    }
}

} // End anonymous namespace


void Foam::bfc::splineDerivative(const UList<vector>& x, UList<vector>& dx)
{
    solveSpline(x, dx);
}


void Foam::bfc::splineDerivative(const UList<scalar>& x, UList<scalar>& dx)
{
    solveSpline(x, dx);
}
