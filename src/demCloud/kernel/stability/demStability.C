/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demStability.H"
#include "demErrors.H"

#include <cmath>
#include <limits>
#include <sstream>

namespace
{
double contactTime
(
    const Foam::dem::pairParams& p,
    Foam::dem::contactModelType model,
    double vChar
)
{
    using namespace Foam::dem;
    if (model == contactModelType::linearSpringDashpot)
    {
        return linearContactDuration(p.kn, p.etaNFactor*std::sqrt(p.mRefMin), p.mRefMin);
    }
    return hertzContactDuration(p.Estar, p.rRefMin, p.mRefMin, vChar);
}
} // namespace

Foam::dem::stabilityReport Foam::dem::analyseStability
(
    const demSpeciesTable& table,
    contactModelType model,
    double ratio,
    const std::vector<int>& wallMaterialsUsed
)
{
    if (!std::isfinite(ratio) || !(ratio >= 1))
    {
        throw parameterError("timeStepRatio", ratio, "[1, inf)", "stability");
    }
    stabilityReport r;
    r.ratio = ratio;
    r.tcMin = std::numeric_limits<double>::infinity();
    const int nS = table.nSpecies();
    auto consider = [&](const pairParams& p)
    {
        const double tc = contactTime(p, model, table.characteristicVelocity());
        r.entries.push_back({p.name, tc});
        if (tc < r.tcMin)
        {
            r.tcMin = tc;
            r.pairMin = p.name;
        }
    };
    for (int i = 0; i < nS; ++i)
    {
        for (int j = i; j < nS; ++j) consider(table.pair(i, j));
    }
    for (int w = 0; w < table.nWallMaterials(); ++w)
    {
        bool used = wallMaterialsUsed.empty();
        for (int u : wallMaterialsUsed) used = used || u == w;
        if (!used) continue;
        for (int i = 0; i < nS; ++i) consider(table.wallPair(w, i));
    }
    r.dtMax = r.tcMin/ratio;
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
    os  << "time step " << toString(dt) << " s is larger than t_c/" << toString(r.ratio)
        << " for pair " << r.pairMin << " (t_c = " << toString(r.tcMin)
        << " s); the largest allowed time step is " << toString(r.dtMax)
        << " s (or set autoSubStep)";
    throw stabilityError(os.str(), r.pairMin, r.dtMax);
}

std::string Foam::dem::stabilityReport::summary() const
{
    std::ostringstream os;
    os << "DEM contact durations (t_c):\n";
    for (const auto& e : entries)
    {
        os << "    " << e.pair << ": " << toString(e.tc) << " s\n";
    }
    os  << "shortest t_c = " << toString(tcMin) << " s (" << pairMin << ")"
        << ", stable time step t_c/" << toString(ratio) << " = " << toString(dtMax) << " s";
    if (dt > 0)
    {
        os << ", requested " << toString(dt) << " s in " << nSubSteps << " sub-step(s)";
    }
    return os.str();
}
