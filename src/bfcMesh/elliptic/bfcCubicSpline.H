/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    First derivatives of points along a grid line (unit spacing in the
    computational coordinate) from the interpolating cubic spline: the
    starred derivatives of Eq. (1). The spline's nodal slopes d_i solve

        d_{i-1} + 4 d_i + d_{i+1} = 3 (x_{i+1} - x_{i-1})

    with the third-order end closures d_0 + 2 d_1 = (-5 x_0 + 4 x_1 + x_2)/2
    (and its mirror), so that cubics are differentiated exactly.

SourceFiles
    bfcCubicSpline.C
\*---------------------------------------------------------------------------*/

#ifndef bfcCubicSpline_H
#define bfcCubicSpline_H

#include "vectorList.H"
#include "scalarList.H"

namespace Foam
{
namespace bfc
{

//- Spline slopes of x (n >= 2 points; 2 points: the difference)
void splineDerivative(const UList<vector>& x, UList<vector>& dx);

//- Scalar version (for tests and 1-D use)
void splineDerivative(const UList<scalar>& x, UList<scalar>& dx);

} // End namespace bfc
} // End namespace Foam

#endif
