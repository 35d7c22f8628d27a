/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Builds the OpenFOAM polyMesh of the blocks: shared points merged (so the
    block interfaces become internal faces), hex cells block by block (cell
    zones named after the blocks), the patches of the dictionary (patch,
    wall, cyclic pairs, symmetryPlane, empty). The faces of the second patch
    of a cyclic pair are ordered to match the first (translational
    cyclics: face centres matched after the shift between the patch
    centroids).

SourceFiles
    bfcPolyMeshWriter.C
\*---------------------------------------------------------------------------*/

#ifndef bfcPolyMeshWriter_H
#define bfcPolyMeshWriter_H

#include "bfcMeshDescription.H"
#include "bfcInterfaces.H"
#include "polyMesh.H"

namespace Foam
{
namespace bfc
{

//- The polyMesh of the blocks' current points (scaled by convertToMeters)
autoPtr<polyMesh> makePolyMesh
(
    const IOobject& io,
    const meshDescription& desc,
    const interfaces& ifaces,
    const PtrList<block>& blocks,
    const bool withZones = true
);

} // End namespace bfc
} // End namespace Foam

#endif
