/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Basic types of the DEM kernel (pure C++17 + Eigen, no OpenFOAM headers).
\*---------------------------------------------------------------------------*/
#ifndef demTypes_H
#define demTypes_H

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <cstddef>
#include <cmath>

namespace Foam
{
namespace dem
{

//- 3-vector used throughout the kernel
using vec3 = Eigen::Vector3d;

//- Stable particle identity: (origProcId << 40) | origId, unique over all ranks
using particleId = std::uint64_t;

inline particleId makeParticleId(std::uint32_t origProc, std::uint64_t origId)
{
    return (static_cast<particleId>(origProc) << 40) | (origId & ((particleId(1) << 40) - 1));
}

inline std::uint32_t origProcOf(particleId id) { return static_cast<std::uint32_t>(id >> 40); }
inline std::uint64_t origIdOf(particleId id) { return id & ((particleId(1) << 40) - 1); }

//- All components finite (quiet: raises no floating-point exception)
inline bool isFinite(const vec3& v)
{
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

constexpr double pi = 3.14159265358979323846;

} // namespace dem
} // namespace Foam

#endif
