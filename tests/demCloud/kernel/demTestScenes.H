/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Small helpers shared by the DEM kernel tests.
\*---------------------------------------------------------------------------*/
#ifndef demTestScenes_H
#define demTestScenes_H

#include "demSystem.H"

#include <cstdint>

namespace demTest
{
using namespace Foam::dem;

inline speciesParams glass(double d = 0.01)
{
    speciesParams s;
    s.name = "glass";
    s.diameter = d;
    s.density = 2500;
    s.youngsModulus = 5e7;
    s.poissonRatio = 0.3;
    s.restitution = 0.9;
    s.friction = 0.5;
    return s;
}

inline wallMaterial steel()
{
    wallMaterial w;
    w.name = "steel";
    w.youngsModulus = 5e7;
    w.poissonRatio = 0.3;
    w.restitution = 0.9;
    w.friction = 0.5;
    return w;
}

struct rng
{
    std::uint64_t s = 88172645463325252ull;
    double operator()()
    {
        s ^= s << 13; s ^= s >> 7; s ^= s << 17;
        return double(s >> 11)/double(1ull << 53);
    }
};

} // namespace demTest

#endif
