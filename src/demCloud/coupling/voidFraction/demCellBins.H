/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    A uniform grid of bins over a mesh's bounding box, each marked when the
    bounding box of some cell's points overlaps it. A point in an unmarked
    bin (or outside the grid) lies in no cell: a cell's tetrahedra (cell
    centre, face base point and two face points) lie within the bounding box
    of its points, so the test never rejects a point that findCell
    (CELL_TETS) would find. It answers, in a few operations, the point
    locations that would otherwise search the cell tree and test its
    candidate cells: in parallel, the sample points of ghost particles that
    lie on the neighbour's side of a processor boundary.

    The boxes are widened by 1e-6 of the mesh's extent, far above the
    round-off of the tetrahedron tests. Bins are about a quarter of the mean
    cell size (at most 2^21 bins in all).

SourceFiles
    demCellBins.C
\*---------------------------------------------------------------------------*/

#ifndef demCellBins_H
#define demCellBins_H

#include "polyMesh.H"

#include <cstdint>
#include <vector>

namespace Foam
{

class demCellBins
{
    //- Lower corner of the grid and the inverse bin size per direction
    vector origin_;
    vector invSize_;

    //- Bins per direction (0: not built, every point may be in a cell)
    label nx_, ny_, nz_;

    //- Built for a mesh without cells: no point is in a cell
    bool noCells_;

    //- 1 where a (widened) cell box overlaps the bin, x fastest
    std::vector<std::uint8_t> occupied_;

public:

    //- An empty grid: every point may be in a cell (build first)
    demCellBins();

    //- Mark the bins of the mesh's cells (again after its points or cells changed)
    void build(const polyMesh& mesh);

    bool built() const { return nx_ > 0 || noCells_; }

    //- false only when no cell can contain p
    bool mayContain(const point& p) const;
};

} // End namespace Foam

#endif
