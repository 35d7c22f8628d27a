/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The block-to-sub-domain decomposition: the cell-to-processor list
    (constant/cellDecomposition, read by decomposePar's 'manual' method) and
    system/decomposeParDict with method manual, so that decomposePar then
    mpirun -np <n> <solver> -parallel runs one sub-block per processor.

SourceFiles
    bfcDecomposition.C
\*---------------------------------------------------------------------------*/

#ifndef bfcDecomposition_H
#define bfcDecomposition_H

#include "bfcBlock.H"
#include "polyMesh.H"

namespace Foam
{
namespace bfc
{

//- Sub-domain of every cell (cells ordered block by block)
labelList cellDecomposition(const PtrList<block>& blocks);

//- Write constant/cellDecomposition and system/decomposeParDict
void writeDecomposition
(
    const polyMesh& mesh,
    const labelList& cellToProc,
    const label nDomains
);

} // End namespace bfc
} // End namespace Foam

#endif
