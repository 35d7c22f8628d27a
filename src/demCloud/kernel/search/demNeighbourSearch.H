/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Linked-cell (counting-sorted cells) neighbour search with a Verlet skin.

    Cell size h >= 2 r_max + skin, so that every pair with
    |x_a - x_b| < r_a + r_b + skin lies in adjacent cells (27-cell stencil).
    Cost O(N) per build. With a 4:1 size ratio a cell holds up to ~64 small
    particles per big-particle volume: still linear, the constant grows with
    the ratio cubed (see docs/dem-kernel.md for why this is acceptable here).

    Each pair is stored once, a being the lower stable id of the two, so
    that it is evaluated the same way whatever the storage order. Ordered
    (the default) the list is sorted by the order (orderKey, id) of the
    particles: in rows, one per particle o in increasing order, each with
    the partners after o, in increasing order. A plain scatter of the pair
    forces in list order then adds every particle's contacts in increasing
    partner order (the partners before it come from earlier rows, those
    after it from its own row), so the sum is bitwise independent of the
    storage order, the ghosts and the decomposition without a contact
    buffer or a per-particle sort. With all keys 0 that is the id order; a
    spatial key (demSystem::setOrderKeys) makes the rows follow the space,
    and with the storage in the same order the walk reads memory in order.
    Unordered: a in storage order, partners in cell order (reproducible for
    one storage order only).
    spatialOrder() gives a Morton-curve permutation for reordering the
    storage (locality at large N).

    Periodic directions: positions are wrapped into [lo, hi) at each build;
    the image of b used by a pair is stored as an integer shift.
\*---------------------------------------------------------------------------*/
#ifndef demNeighbourSearch_H
#define demNeighbourSearch_H

#include "demTypes.H"
#include "demParticles.H"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace Foam
{
namespace dem
{

struct demPeriodicBox
{
    std::array<bool, 3> periodic{{false, false, false}};
    vec3 lo = vec3::Zero();
    vec3 hi = vec3::Zero();

    bool any() const { return periodic[0] || periodic[1] || periodic[2]; }
    vec3 length() const { return hi - lo; }

    //- Wrap x into the box in the periodic directions
    void wrap(vec3& x) const
    {
        for (int k = 0; k < 3; ++k)
        {
            if (periodic[k])
            {
                const double L = hi[k] - lo[k];
                x[k] -= L*std::floor((x[k] - lo[k])/L);
                if (x[k] >= hi[k]) x[k] = lo[k];
            }
        }
    }
};

//- One candidate pair (12 bytes: the force loop streams these; the spring
//  lives in a parallel array touched only by pairs in contact)
struct demPairSlot
{
    std::uint32_t a;          //!< storage index, lower stable id
    std::uint32_t b;          //!< storage index, higher stable id
    std::array<std::int8_t, 3> shift;  //!< periodic image of b (x_b + s L)
    std::uint8_t hasHist;     //!< in contact at the last evaluation (spring set)
};

//- Storage permutation along a Morton curve of cells of size h
std::vector<std::size_t> spatialOrder(const demParticles& p, double h);

class demNeighbourSearch
{
    double cellSize_ = 0;
    std::array<int, 3> n_{{1, 1, 1}};
    vec3 lo_ = vec3::Zero();
    std::vector<std::uint32_t> cellStart_;
    std::vector<std::uint32_t> cellParticles_;
    std::vector<std::uint32_t> cellOf_;
    std::vector<std::uint32_t> idOrder_;

public:
    //- Build the pair list (ordered: sorted by (id_a, id_b), see above)
    void build
    (
        const demParticles& p,
        double skin,
        const demPeriodicBox& box,
        std::vector<demPairSlot>& pairs,
        bool ordered = true
    );

    //- Storage indices in increasing (orderKey, id) (valid after build)
    const std::vector<std::uint32_t>& idOrder() const { return idOrder_; }

    double cellSize() const { return cellSize_; }
    std::array<int, 3> nCells() const { return n_; }
    std::size_t memoryBytes() const;
};

} // namespace dem
} // namespace Foam

#endif
