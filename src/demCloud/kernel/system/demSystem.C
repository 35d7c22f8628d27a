/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demSystem: settings, construction, particles, the force sequence of one
    evaluation, initialise and the step entry points. The stages live in
    their own files:
        demSystemLists.C        list building and contact history
        demSystemPairForces.C   particle-particle contacts
        demSystemWallForces.C   particle-wall contacts (planes, cylinders, surfaces)
        demSystemIntegration.C  the velocity-Verlet sub-step (kicks, drift)
\*---------------------------------------------------------------------------*/
#include "demSystem.H"
#include "demErrors.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * * * * Settings  * * * * * * * * * * * * * * * //

void Foam::dem::demSettings::validate() const
{
    contactModelFromName(contactModel);
    if (!isFinite(gravity))
    {
        throw parameterError("gravity", "non-finite vector", "finite vector", "DEM settings");
    }
    if (!std::isfinite(skin) || skin < 0)
    {
        throw parameterError("skin", skin, "[0, inf) (0: skinFactor times the largest diameter)",
            "DEM settings");
    }
    if (!std::isfinite(sizeDiameter) || sizeDiameter < 0)
    {
        throw parameterError("sizeDiameter", sizeDiameter,
            "[0, inf) (0: the largest diameter of the species and particles)", "DEM settings");
    }
    if (skin <= 0 && (!std::isfinite(skinFactor) || !(skinFactor > 0)))
    {
        throw parameterError("skinFactor", skinFactor, "> 0 (or give skin > 0)", "DEM settings");
    }
    if (!std::isfinite(timeStepRatio) || !(timeStepRatio >= 1))
    {
        throw parameterError("timeStepRatio", timeStepRatio, "[1, inf)", "DEM settings");
    }
    if (!std::isfinite(fluidDensity) || !(fluidDensity >= 0))
    {
        throw parameterError("fluidDensity", fluidDensity, ">= 0", "DEM settings");
    }
    if (!std::isfinite(coordinationNumber) || !(coordinationNumber >= 1))
    {
        throw parameterError("coordinationNumber", coordinationNumber, "[1, inf)", "DEM settings");
    }
    if (spatialSumOrder && reorderInterval != 0)
    {
        throw parameterError("reorderInterval", reorderInterval,
            "0 with spatialSumOrder (which keeps the storage in its own order)", "DEM settings");
    }
    if (spatialSumOrder && !deterministicSum)
    {
        throw parameterError("spatialSumOrder", std::string("on"), "off without deterministicSum",
            "DEM settings");
    }
    if (!std::isfinite(maxInitialOverlap) || !(maxInitialOverlap > 0))
    {
        throw parameterError("maxInitialOverlap", maxInitialOverlap, "> 0", "DEM settings");
    }
    for (int k = 0; k < 3; ++k)
    {
        if (periodic.periodic[k] && !(periodic.hi[k] > periodic.lo[k]))
        {
            throw parameterError("periodic box", periodic.hi[k] - periodic.lo[k],
                "hi > lo", "DEM settings, direction " + std::to_string(k));
        }
    }
}

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

Foam::dem::demSystem::demSystem
(
    const demSpeciesTable& table,
    const demSettings& settings
)
:
    table_(table),
    settings_(settings),
    model_(contactModelFromName(settings.contactModel)),
    rolling_(table.options().rolling)
{
    settings_.validate();
    if (table_.nSpecies() == 0)
    {
        throw parameterError("species", "none", "at least one species", "DEM settings");
    }
    table_.build();
}

// * * * * * * * * * * * * * * * * Particles * * * * * * * * * * * * * * * //

std::size_t Foam::dem::demSystem::addParticle
(
    particleId id, int s, double d, const vec3& x, const vec3& v,
    const vec3& omega, bool ghost
)
{
    if (s < 0 || s >= table_.nSpecies())
    {
        throw parameterError("species", double(s),
            "[0, " + std::to_string(table_.nSpecies()) + ")", "particle");
    }
    if (!std::isfinite(d) || !(d > 0))
    {
        throw parameterError("diameter", d, "> 0", "particle");
    }
    needRebuild_ = true;
    return particles_.add(id, s, 0.5*d, table_.species(s).density, x, v, omega, ghost);
}

void Foam::dem::demSystem::removeParticle(std::size_t i)
{
    particles_.remove(i);
    needRebuild_ = true;
}

void Foam::dem::demSystem::sortById()
{
    std::vector<std::size_t> perm(particles_.size());
    for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
    std::sort(perm.begin(), perm.end(),
        [&](std::size_t i, std::size_t j) { return particles_.id[i] < particles_.id[j]; });
    particles_.reorder(perm);
    needRebuild_ = true;
}

void Foam::dem::demSystem::sortByOrderKey()
{
    demParticles& P = particles_;
    const std::size_t N = P.size();
    const auto before = [&](std::size_t i, std::size_t j)
    {
        if (P.ghost[i] != P.ghost[j]) return P.ghost[j] != 0;
        if (P.orderKey[i] != P.orderKey[j]) return P.orderKey[i] < P.orderKey[j];
        return P.id[i] < P.id[j];
    };
    bool sorted = true;
    for (std::size_t i = 1; i < N && sorted; ++i) sorted = !before(i, i - 1);
    if (sorted) return;
    std::vector<std::size_t> perm(N);
    for (std::size_t i = 0; i < N; ++i) perm[i] = i;
    std::sort(perm.begin(), perm.end(), before);
    reorderStorage(perm);
    needRebuild_ = true;
}

void Foam::dem::demSystem::setSizeDiameter(double d)
{
    if (!std::isfinite(d) || d < 0)
    {
        throw parameterError("sizeDiameter", d,
            "[0, inf) (0: the largest diameter of the species and particles)", "DEM settings");
    }
    settings_.sizeDiameter = d;
}

void Foam::dem::demSystem::setSpeciesInUse(std::vector<bool> used)
{
    if (int(used.size()) != table_.nSpecies())
    {
        throw parameterError("speciesInUse", double(used.size()),
            "one entry per species (" + std::to_string(table_.nSpecies()) + ")",
            "DEM settings");
    }
    settings_.speciesInUse = std::move(used);
}

double Foam::dem::demSystem::sizeDiameter() const
{
    double d = settings_.sizeDiameter;
    if (!(d > 0))
    {
        for (int s = 0; s < table_.nSpecies(); ++s) d = std::max(d, table_.species(s).dMax());
        for (double r : particles_.radius) d = std::max(d, 2*r);
    }
    return d;
}

double Foam::dem::demSystem::verletSkin() const
{
    return settings_.skin > 0 ? settings_.skin : settings_.skinFactor*sizeDiameter();
}

void Foam::dem::demSystem::reorderStorage(const std::vector<std::size_t>& perm)
{
    const std::size_t N = particles_.size();
    particles_.reorder(perm);
    // the predicted end-of-step velocities move with their particles
    for (std::vector<vec3>* a : {&vEnd_, &wEnd_})
    {
        if (a->size() != N) continue;
        std::vector<vec3> b(N);
        for (std::size_t i = 0; i < N; ++i) b[i] = (*a)[perm[i]];
        a->swap(b);
    }
}

void Foam::dem::demSystem::setOrderKeys()
{
    if (!settings_.spatialSumOrder) return;
    double h = settings_.sizeDiameter;
    for (int s = 0; s < table_.nSpecies() && !(h > 0); ++s)
    {
        h = std::max(h, table_.species(s).diameter);
    }
    demParticles& P = particles_;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        std::uint32_t key = 0;
        for (int q = 2; q >= 0; --q)
        {
            // the cell modulo 1024 (exact: floor of a double, then fmod)
            double c = std::floor(P.x[i][q]/h);
            c -= 1024.0*std::floor(c/1024.0);
            const std::uint32_t ci = c >= 0 && c < 1024 ? std::uint32_t(c) : 0u;
            key = key << 10 | ci;
        }
        P.orderKey[i] = key;
    }
    keysChanged_ = true;
    needRebuild_ = true;
}

// * * * * * * * * * * * * * * * * Forces  * * * * * * * * * * * * * * * * //

void Foam::dem::demSystem::computeForces(double dtHist)
{
    demParticles& P = particles_;
    const std::size_t N = P.size();
    const vec3 g = settings_.gravity;
    const double rhoF = settings_.fluidDensity;
    for (std::size_t i = 0; i < N; ++i)
    {
        const double r = P.radius[i];
        const double mB = P.mass[i] - rhoF*(4.0/3.0)*pi*r*r*r;  // buoyancy hook
        // the fluid drag is not in f: the kicks integrate it (driftKick)
        P.f[i] = mB*g + P.fExt[i];
        P.torque[i] = P.tExt[i];
    }
    // predicted end-of-step velocities (set by substep; mid-step = end here
    // for the first evaluation and for ghosts)
    if (recordContacts_) records_.clear();
    pairForces(dtHist);
    wallForces(dtHist);
}

// * * * * * * * * * * * * * * * * Stepping  * * * * * * * * * * * * * * * //

void Foam::dem::demSystem::checkInitialOverlaps() const
{
    const demParticles& P = particles_;
    const bool periodic = settings_.periodic.any();
    const vec3 L = settings_.periodic.length();
    for (const demPairSlot& s : pairs_)
    {
        vec3 d = P.x[s.a] - P.x[s.b];
        if (periodic) d -= vec3(s.shift[0]*L[0], s.shift[1]*L[1], s.shift[2]*L[2]);
        const double delta = P.radius[s.a] + P.radius[s.b] - d.norm();
        const double rmin = std::min(P.radius[s.a], P.radius[s.b]);
        if (delta > settings_.maxInitialOverlap*rmin)
        {
            std::ostringstream os;
            os  << "initial overlap of particles " << P.id[s.a] << " and " << P.id[s.b]
                << " is " << toString(delta/rmin) << " of the smaller radius (allowed: "
                << "maxInitialOverlap = " << toString(settings_.maxInitialOverlap)
                << "); the insertion would fling them apart";
            throw numericalError(os.str(), P.id[s.a], 0);
        }
    }
    auto checkWall = [&](const auto& walls, const std::vector<wallSlot>& slots)
    {
        for (const wallSlot& s : slots)
        {
            vec3 n;
            const double delta = P.radius[s.p] - walls[s.w].distance(P.x[s.p], n);
            if (delta > settings_.maxInitialOverlap*P.radius[s.p])
            {
                std::ostringstream os;
                os  << "initial overlap of particle " << P.id[s.p] << " with a wall is "
                    << toString(delta/P.radius[s.p]) << " of its radius (allowed: "
                    << "maxInitialOverlap = " << toString(settings_.maxInitialOverlap) << ")";
                throw numericalError(os.str(), P.id[s.p], 0);
            }
        }
    };
    checkWall(walls_.planes, planeSlots_);
    checkWall(walls_.cylinders, cylSlots_);
}

const Foam::dem::stabilityReport& Foam::dem::demSystem::initialise
(
    double dt,
    bool restartForces
)
{
    skin_ = verletSkin();

    std::vector<int> mats;
    for (const auto& w : walls_.planes) mats.push_back(w.material);
    for (const auto& w : walls_.cylinders) mats.push_back(w.material);
    for (const auto& w : walls_.surfaces) mats.push_back(w.material);
    for (int m : mats)
    {
        if (m < 0 || m >= table_.nWallMaterials())
        {
            throw parameterError("material", double(m),
                "[0, " + std::to_string(table_.nWallMaterials()) + ")", "wall");
        }
    }
    report_ = analyseStability(table_, model_, settings_.timeStepRatio,
        mats.empty() ? std::vector<int>{-1} : mats, settings_.coordinationNumber,
        settings_.speciesInUse);
    checkTimeStep(report_, dt, settings_.autoSubStep);
    dt_ = dt;
    dtSub_ = dt/report_.nSubSteps;

    for (std::size_t i = 0; i < particles_.size(); ++i)
    {
        if (!isFinite(particles_.x[i]) || !isFinite(particles_.v[i])
         || !isFinite(particles_.omega[i]))
        {
            throw numericalError("non-finite initial state of particle "
                + std::to_string(particles_.id[i]), particles_.id[i], 0);
        }
    }
    // parallel: migrate and receive the ghosts before the first forces
    if (exchange_)
    {
        exchange_->rebuild(*this);
    }
    rebuild();
    vEnd_ = particles_.v;
    wEnd_ = particles_.omega;
    // a restart continues with the written forces; its overlaps are the
    // contacts of the run, not a bad insertion
    if (!restartForces)
    {
        checkInitialOverlaps();
        computeForces(0);
    }
    initialised_ = true;
    return report_;
}

void Foam::dem::demSystem::setTimeStep(double dt)
{
    checkTimeStep(report_, dt, settings_.autoSubStep);
    dt_ = dt;
    dtSub_ = dt/report_.nSubSteps;
}

// * * * * * * * * * * * * * * * * Stepping  * * * * * * * * * * * * * * * //

void Foam::dem::demSystem::redistribute()
{
    if (!initialised_)
    {
        throw parameterError("initialise", "not called", "call initialise(dt) first", "demSystem");
    }
    if (exchange_)
    {
        exchange_->rebuild(*this);
    }
    rebuild();
}

void Foam::dem::demSystem::step()
{
    if (!initialised_)
    {
        throw parameterError("initialise", "not called", "call initialise(dt) first", "demSystem");
    }
    for (int k = 0; k < report_.nSubSteps; ++k) substep();
}

void Foam::dem::demSystem::advance(double deltaT)
{
    if (!initialised_)
    {
        throw parameterError("initialise", "not called", "call initialise(dt) first", "demSystem");
    }
    if (!std::isfinite(deltaT) || !(deltaT > 0)) throw parameterError("deltaT", deltaT, "> 0", "advance");
    const double dtMax = dt_/report_.nSubSteps;
    const long n = std::max(1L, long(std::ceil(deltaT/dtMax*(1 - 1e-12))));
    const double saved = dtSub_;
    dtSub_ = deltaT/double(n);
    for (long k = 0; k < n; ++k) substep();
    dtSub_ = saved;
}

double Foam::dem::demSystem::kineticEnergy() const
{
    const demParticles& P = particles_;
    double e = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.ghost[i]) continue;
        e += 0.5*P.mass[i]*P.v[i].squaredNorm() + 0.5*P.inertia[i]*P.omega[i].squaredNorm();
    }
    return e;
}

std::size_t Foam::dem::demSystem::memoryBytes() const
{
    return particles_.memoryBytes()
        + pairs_.capacity()*sizeof(demPairSlot)
        + (pairHist_.capacity() + pairRoll_.capacity())*sizeof(vec3)
        + touching_.capacity()*sizeof(std::uint32_t)
        + pairConst_.capacity()*sizeof(pairConstants)
        + triHist_.capacity()*sizeof(triHistory)
        + pairKeys_.capacity()*sizeof(pairKeys_[0])
        + pairOrderKeys_.capacity()*sizeof(pairOrderKeys_[0])
        + (planeSlots_.capacity() + cylSlots_.capacity())*sizeof(wallSlot)
        + (planeKeys_.capacity() + cylKeys_.capacity())*sizeof(planeKeys_[0])
        + (x0_.capacity() + vEnd_.capacity() + wEnd_.capacity())*sizeof(vec3)
        + (kickV_.capacity() + kickW_.capacity())*sizeof(kickFactorMemo)
        + search_.memoryBytes()
        + (triCand_.capacity() + triCandStart_.capacity() + triCandParticle_.capacity()
          + triCandSurface_.capacity())*sizeof(std::uint32_t);
}
