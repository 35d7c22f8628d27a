/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The counters of demPassProfile.H (compiled to nothing without
    DEM_PASS_PROFILE)
\*---------------------------------------------------------------------------*/
#include "demPassProfile.H"

#ifdef DEM_PASS_PROFILE

#include <chrono>
#include <cstdio>
#if defined(__x86_64__)
#include <x86intrin.h>
#endif

namespace
{
std::uint64_t cycles[Foam::dem::passProfile::nPasses] = {};
std::uint64_t slotCount = 0, contactCount = 0;

struct report
{
    ~report()
    {
        using namespace Foam::dem::passProfile;
        const char* names[nPasses] =
            {"filter", "geometry", "rootsAndVelocities", "springs", "law", "scatter"};
        std::uint64_t total = 0;
        for (const std::uint64_t c : cycles) total += c;
        if (total == 0 || contactCount == 0) return;
#if defined(__x86_64__)
        const char* unit = "time-stamp cycles";
#else
        const char* unit = "ns";
#endif
        std::fprintf(stderr, "PASSPROFILE unit=\"%s\" slotsPerContact=%.3f totalPerContact=%.2f",
            unit, double(slotCount)/double(contactCount), double(total)/double(contactCount));
        for (int p = 0; p < nPasses; ++p)
        {
            std::fprintf(stderr, " %s=%.2f", names[p], double(cycles[p])/double(contactCount));
        }
        std::fprintf(stderr, "\n");
    }
} reportAtExit;
} // namespace

std::uint64_t Foam::dem::passProfile::now()
{
#if defined(__x86_64__)
    return __rdtsc();
#else
    return std::uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::steady_clock::now().time_since_epoch()).count());
#endif
}

void Foam::dem::passProfile::mark(std::uint64_t& t, pass p)
{
    const std::uint64_t t1 = now();
    cycles[p] += t1 - t;
    t = t1;
}

void Foam::dem::passProfile::count(std::size_t slots, std::size_t contacts)
{
    slotCount += slots;
    contactCount += contacts;
}

#endif
