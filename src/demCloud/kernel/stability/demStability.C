/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demStability.H"
#include "demErrors.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <sstream>

namespace
{
using namespace Foam::dem;

double contactTime(const pairParams& p, contactModelType model, double vChar)
{
    if (model == contactModelType::linearSpringDashpot)
    {
        const double tc = linearContactDuration(p.kn, p.etaNFactor*std::sqrt(p.mRefMin), p.mRefMin);
        // critically damped (e = 0): the undamped half period
        return tc > 0 ? tc : pi*std::sqrt(p.mRefMin/p.kn);
    }
    return hertzContactDuration(p.Estar, p.rRefMin, p.mRefMin, vChar);
}

// The stiffest mode of a pair: its explicit stability limit and name
std::pair<double, const char*> modeLimit
(
    const pairParams& p, contactModelType model, rollingModelType rolling,
    double vChar, double C
)
{
    const double m = p.mRefMin;
    double kn, kt, etaN, etaT;
    if (model == contactModelType::linearSpringDashpot)
    {
        kn = p.kn;
        kt = p.kt;
        etaN = p.etaNFactor*std::sqrt(m);
        etaT = p.etaTFactor*std::sqrt(m);
    }
    else
    {
        // tangent stiffnesses at the maximum overlap of the characteristic impact
        const double R = p.rRefMin;
        const double dmax = hertzMaxOverlap(p.Estar, R, m, vChar);
        const double a = std::sqrt(R*dmax);
        kn = 2*p.Estar*a;
        kt = 8*p.Gstar*a;
        etaN = p.hertzDampN*std::sqrt(a*m);
        etaT = p.hertzDampT*std::sqrt(a*m);
    }
    std::pair<double, const char*> best(dashpotStabilityLimit(kn, m, etaN, C), "normal");
    auto consider = [&](double dt, const char* name)
    {
        if (dt < best.first) best = {dt, name};
    };
    consider(dashpotStabilityLimit(kt, 2.0/7.0*m, etaT, C), "tangential");
    if (rolling == rollingModelType::epsd && p.kRollFactor > 0)
    {
        // rolling inertia I + m r^2 = 7/5 m r^2 of the smallest sphere, halved
        // for a pair of equal spheres (the wall pair has mRefMin = m)
        const double Ir = 0.7*m*p.rRefMin*p.rRefMin;
        const double kr = p.kRollFactor*kn*p.rRefMin*p.rRefMin;
        consider(dashpotStabilityLimit(kr, Ir, 2*p.rollDampRatio*std::sqrt(Ir*kr), C), "rolling");
    }
    return best;
}
} // namespace

double Foam::dem::dashpotStabilityLimit(double k, double m, double eta, double C)
{
    if (!(k > 0) || !(m > 0)) return std::numeric_limits<double>::infinity();
    const double w1 = std::sqrt(k/m);
    const double z1 = eta/(2*std::sqrt(k*m));
    const double sC = std::sqrt(C);
    // 2 (sqrt(1 + z^2) - z) written as 2/(sqrt(1 + z^2) + z): no cancellation
    const double z = sC*z1;
    return 2/((std::sqrt(1 + z*z) + z)*sC*w1);
}

Foam::dem::stabilityReport Foam::dem::analyseStability
(
    const demSpeciesTable& table,
    contactModelType model,
    double ratio,
    const std::vector<int>& wallMaterialsUsed,
    double coordinationNumber,
    const std::vector<bool>& speciesUsed
)
{
    if (!std::isfinite(ratio) || !(ratio >= 1))
    {
        throw parameterError("timeStepRatio", ratio, "[1, inf)", "stability");
    }
    stabilityReport r;
    r.ratio = ratio;
    r.coordination = coordinationNumber;
    r.tcMin = std::numeric_limits<double>::infinity();
    r.dtStabMin = std::numeric_limits<double>::infinity();
    const int nS = table.nSpecies();
    const double vc = table.characteristicVelocity();
    const rollingModelType rolling = table.options().rolling;
    auto consider = [&](const pairParams& p)
    {
        const double tc = contactTime(p, model, vc);
        const auto lim = modeLimit(p, model, rolling, vc, coordinationNumber);
        r.entries.push_back({p.name, tc, lim.first, lim.second});
        if (tc < r.tcMin)
        {
            r.tcMin = tc;
            r.pairMin = p.name;
        }
        if (lim.first < r.dtStabMin)
        {
            r.dtStabMin = lim.first;
            r.stabPairMin = p.name;
            r.stabModeMin = lim.second;
        }
    };
    if (!speciesUsed.empty() && int(speciesUsed.size()) != nS)
    {
        throw parameterError("speciesInUse", double(speciesUsed.size()),
            "one entry per species (" + std::to_string(nS) + ")", "stability");
    }
    const bool anyUsed =
        std::find(speciesUsed.begin(), speciesUsed.end(), true) != speciesUsed.end();
    const auto inUse = [&](int i) { return !anyUsed || speciesUsed[std::size_t(i)]; };
    for (int i = 0; i < nS; ++i)
    {
        for (int j = i; j < nS; ++j)
        {
            if (inUse(i) && inUse(j)) consider(table.pair(i, j));
        }
    }
    for (int w = 0; w < table.nWallMaterials(); ++w)
    {
        bool used = wallMaterialsUsed.empty();
        for (int u : wallMaterialsUsed) used = used || u == w;
        if (!used) continue;
        for (int i = 0; i < nS; ++i)
        {
            if (inUse(i)) consider(table.wallPair(w, i));
        }
    }
    r.dtMax = std::min(r.tcMin/ratio, r.dtStabMin);
    return r;
}

void Foam::dem::checkTimeStep(stabilityReport& r, double dt, bool autoSubStep)
{
    if (!std::isfinite(dt) || !(dt > 0))
    {
        throw parameterError("deltaT", dt, "> 0", "time step");
    }
    r.dt = dt;
    r.nSubSteps = 1;
    if (dt <= r.dtMax*(1 + 1e-12)) return;
    if (autoSubStep)
    {
        r.nSubSteps = int(std::ceil(dt/r.dtMax*(1 - 1e-12)));
        return;
    }
    std::ostringstream os;
    if (r.tcMin/r.ratio <= r.dtStabMin)
    {
        os  << "time step " << toString(dt) << " s is larger than t_c/" << toString(r.ratio)
            << " for pair " << r.pairMin << " (t_c = " << toString(r.tcMin)
            << " s); the largest allowed time step is " << toString(r.dtMax)
            << " s (or set autoSubStep)";
        throw stabilityError(os.str(), r.pairMin, r.dtMax);
    }
    os  << "time step " << toString(dt) << " s is beyond the stability limit "
        << toString(r.dtStabMin) << " s of the " << r.stabModeMin << " dashpot of pair "
        << r.stabPairMin << " (explicit damping with coordinationNumber "
        << toString(r.coordination) << " contacts); the largest allowed time step is "
        << toString(r.dtMax) << " s (or set autoSubStep)";
    throw stabilityError(os.str(), r.stabPairMin, r.dtMax);
}

std::string Foam::dem::stabilityReport::summary() const
{
    std::ostringstream os;
    os << "DEM contact durations (t_c):\n";
    for (const auto& e : entries)
    {
        os  << "    " << e.pair << ": " << toString(e.tc) << " s, dashpot limit "
            << toString(e.dtStab) << " s (" << e.mode << ")\n";
    }
    os  << "shortest t_c = " << toString(tcMin) << " s (" << pairMin << "), t_c/"
        << toString(ratio) << " = " << toString(tcMin/ratio) << " s; dashpot stability limit "
        << toString(dtStabMin) << " s (" << stabModeMin << ", " << stabPairMin
        << ", coordinationNumber " << toString(coordination) << "); largest step "
        << toString(dtMax) << " s";
    if (dt > 0)
    {
        os << ", requested " << toString(dt) << " s in " << nSubSteps << " sub-step(s)";
    }
    return os.str();
}
