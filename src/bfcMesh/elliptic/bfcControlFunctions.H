/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Control functions of Eq. (1), written P_m = g^{mm} phi_m (no sum), with
    phi_m in computational (index) units:

    - boundary: phi_m = -(x_m . x_mm)/|x_m|^2 from the point distribution of
      the algebraic start on the four block faces along which xi_m varies,
      blended into the block by 2-D transfinite interpolation (Thomas and
      Middlecoff). With it the elliptic grid keeps the boundary spacing and
      grading of the algebraic start.
    - attraction: phi_m += -a sign(xi_m - xi_0) exp(-c |xi_m - xi_0|/N_m)
      for a block face at xi_m = xi_0 (amplitude a, decay c): coordinate
      surfaces are drawn towards that face.

SourceFiles
    bfcControlFunctions.C
\*---------------------------------------------------------------------------*/

#ifndef bfcControlFunctions_H
#define bfcControlFunctions_H

#include "bfcBlock.H"
#include "scalarField.H"

namespace Foam
{
namespace bfc
{

//- phi_m for the points of a block (m = 0, 1, 2)
FixedList<scalarField, 3> controlFunctions
(
    const block& blk,
    const bool fromBoundary
);

} // End namespace bfc
} // End namespace Foam

#endif
