/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The kernel's view of a parallel run, with no MPI in the kernel:

    demExchange     called by demSystem between the drift and the force
                    evaluation of every step. The OpenFOAM layer implements it
                    (demProcessorExchange: migration and halo ghosts through
                    processor patches).
    historyRecord   one tangential-spring history entry of a particle, so that
                    a migrating particle takes its contact history along:
                      kind 0  pair       a, b: the two particle ids (a < b)
                      kind 1  plane      a: wall index
                      kind 2  cylinder   a: wall index
                      kind 3  surface    a: surface index, b: feature key
                    kinds 4-7: the rolling spring torque (EPSD) of the same
                    contacts, keyed as kinds 0-3
\*---------------------------------------------------------------------------*/
#ifndef demExchange_H
#define demExchange_H

#include "demTypes.H"

#include <cstdint>

namespace Foam
{
namespace dem
{

class demSystem;

struct historyRecord
{
    static constexpr std::int32_t rollingKind = 4;   //!< offset of the rolling kinds
    std::int32_t kind = 0;
    std::uint64_t a = 0;
    std::uint64_t b = 0;
    vec3 hist = vec3::Zero();
};

class demExchange
{
public:
    virtual ~demExchange() = default;

    //- Whether all processors rebuild their neighbour lists this step
    virtual bool globalRebuild(bool localNeedsRebuild) = 0;

    //- At a rebuild: migrate particles and rebuild the ghosts
    virtual void rebuild(demSystem& s) = 0;

    //- Between rebuilds: refresh the ghosts' state
    virtual void update(demSystem& s) = 0;
};

} // namespace dem
} // namespace Foam

#endif
