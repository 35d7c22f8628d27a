/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The algebraic start: point distributions with grading, and transfinite
    interpolation (TFI) of a block from its edges and faces.

    Order for one block: corners; the 12 edges (curved edges from the
    description, straight ones projected onto the surfaces of the projected
    faces they bound); the 6 faces by 2-D TFI of their edges, then projected;
    the interior by 3-D TFI of the faces.

SourceFiles
    bfcTransfinite.C
\*---------------------------------------------------------------------------*/

#ifndef bfcTransfinite_H
#define bfcTransfinite_H

#include "bfcMeshDescription.H"
#include "scalarList.H"

namespace Foam
{
namespace bfc
{

//- Parameter s_i, i = 0..n, in [0, 1] for n cells with expansion ratio
//  'ratio' = last/first cell size
scalarList gradedDistribution(const label n, const scalar ratio);

//- Fill all points of block b by transfinite interpolation
void transfinite(const meshDescription& desc, const label b, block& blk);

} // End namespace bfc
} // End namespace Foam

#endif
