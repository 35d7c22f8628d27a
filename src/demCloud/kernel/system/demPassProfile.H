/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Where the pair loop's time goes, pass by pass: a build with
    -DDEM_PASS_PROFILE counts the processor's time-stamp cycles of each pass
    of demSystem::pairLoop (summed over blocks and steps) and, at the exit of
    the process, prints them per contact to stderr. Without the macro (every
    normal build) the marks expand to nothing. Built and run by
    bench/demThroughput/passProfile.sh.
\*---------------------------------------------------------------------------*/
#ifndef demPassProfile_H
#define demPassProfile_H

#ifdef DEM_PASS_PROFILE

#include <cstddef>
#include <cstdint>

namespace Foam
{
namespace dem
{
namespace passProfile
{

//- The pair loop's passes, in their order in a block
enum pass { filter, geometry, rootsAndVelocities, springs, law, scatter, nPasses };

//- Time stamp (cycles of the constant-rate counter on x86-64, else ns)
std::uint64_t now();

//- Add the time since *t to pass p and restart *t
void mark(std::uint64_t& t, pass p);

//- Count the slots and contacts of one pair loop
void count(std::size_t slots, std::size_t contacts);

} // namespace passProfile
} // namespace dem
} // namespace Foam

#define DEM_PASS_START std::uint64_t demPassT_ = passProfile::now();
#define DEM_PASS_END(p) passProfile::mark(demPassT_, passProfile::p);
#define DEM_PASS_COUNT(slots, contacts) passProfile::count(slots, contacts);

#else

#define DEM_PASS_START
#define DEM_PASS_END(p)
#define DEM_PASS_COUNT(slots, contacts)

#endif

#endif
