/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Shared by the verification scenes (demVerificationCases, demContactLawCases):
    the reference sphere, wall-clock timing, relative error, result stamping.
\*---------------------------------------------------------------------------*/
#ifndef demVerificationSupport_H
#define demVerificationSupport_H

#include "demVerificationCases.H"
#include "demSpecies.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace Foam
{
namespace dem
{
namespace verification
{
namespace support
{

using clock = std::chrono::steady_clock;

constexpr double d0 = 0.01;       //!< diameter [m]
constexpr double rho0 = 2500;     //!< density
constexpr double kn0 = 1e5;       //!< linear stiffness [N/m]
constexpr double E0 = 5e7;        //!< Young's modulus for Hertz [Pa]

inline double seconds(clock::time_point t0)
{
    return std::chrono::duration<double>(clock::now() - t0).count();
}

inline double rel(double a, double b)
{
    return std::abs(a - b)/std::max(std::abs(b), 1e-300);
}

//- Every result of one case gets the run's wall time, steps and step
inline std::vector<result> stamped(std::vector<result> out, double secs, long steps, double dt)
{
    for (auto& q : out)
    {
        q.seconds = secs;
        q.steps = steps;
        q.dt = dt;
    }
    return out;
}

//- The reference sphere (linear: with kn0)
inline speciesParams sphere(const std::string& name, double e, double mu, bool linear)
{
    speciesParams s;
    s.name = name;
    s.diameter = d0;
    s.density = rho0;
    s.youngsModulus = E0;
    s.poissonRatio = 0.3;
    s.restitution = e;
    s.friction = mu;
    if (linear) s.kn = kn0;
    return s;
}

} // namespace support
} // namespace verification
} // namespace dem
} // namespace Foam

#endif
