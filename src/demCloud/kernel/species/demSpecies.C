/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demSpecies.H"
#include "demContactModels.H"
#include "demErrors.H"
#include "demTypes.H"

#include <cmath>
#include <sstream>

namespace
{
using Foam::dem::parameterError;

void requirePositive(const char* key, double v, const std::string& ctx)
{
    if (!std::isfinite(v) || !(v > 0))
    {
        throw parameterError(key, v, "> 0", ctx);
    }
}

void checkNu(double v, const std::string& ctx)
{
    if (std::isnan(v) || !(v > -1.0 && v < 0.5))
    {
        throw parameterError("poissonRatio", v, "(-1, 0.5)", ctx);
    }
}

void checkE(double v, const std::string& ctx)
{
    if (std::isnan(v) || !(v >= 0 && v <= 1))
    {
        throw parameterError("restitution", v, "[0, 1]", ctx);
    }
}

void checkMuR(double v, const std::string& ctx)
{
    if (!std::isfinite(v) || !(v >= 0))
    {
        throw parameterError("rollingFriction", v, ">= 0", ctx);
    }
}

struct namedRule { const char* name; Foam::dem::wallPairRule rule; };
const namedRule wallRules[] =
{
    {"wall", Foam::dem::wallPairRule::wall},
    {"species", Foam::dem::wallPairRule::species},
    {"mean", Foam::dem::wallPairRule::mean}
};

struct namedRolling { const char* name; Foam::dem::rollingModelType type; };
const namedRolling rollingModels[] =
{
    {"none", Foam::dem::rollingModelType::none},
    {"constantTorque", Foam::dem::rollingModelType::constantTorque},
    {"epsd", Foam::dem::rollingModelType::epsd}
};


void checkMu(double v, const std::string& ctx)
{
    if (!std::isfinite(v) || !(v >= 0))
    {
        throw parameterError("friction", v, ">= 0", ctx);
    }
}
} // namespace

void Foam::dem::speciesParams::validate() const
{
    const std::string ctx = "species " + name;
    requirePositive("diameter", diameter, ctx);
    if (diameterMin != 0 || diameterMax != 0)
    {
        if (!std::isfinite(diameterMin) || !(diameterMin > 0 && diameterMin <= diameter))
        {
            throw parameterError("diameterMin", diameterMin, "(0, diameter]", ctx);
        }
        if (!std::isfinite(diameterMax) || !(diameterMax >= diameter))
        {
            throw parameterError("diameterMax", diameterMax, "[diameter, inf)", ctx);
        }
    }
    requirePositive("density", density, ctx);
    requirePositive("youngsModulus", youngsModulus, ctx);
    checkNu(poissonRatio, ctx);
    checkE(restitution, ctx);
    checkMu(friction, ctx);
    checkMuR(rollingFriction, ctx);
    if (kn)
    {
        requirePositive("kn", *kn, ctx);
    }
}

void Foam::dem::wallMaterial::validate() const
{
    const std::string ctx = "wall material " + name;
    if (!rigid)
    {
        requirePositive("youngsModulus", youngsModulus, ctx);
        checkNu(poissonRatio, ctx);
    }
    checkE(restitution, ctx);
    checkMu(friction, ctx);
    checkMuR(rollingFriction, ctx);
    if (kn)
    {
        requirePositive("kn", *kn, ctx);
    }
}

void Foam::dem::pairOverride::validate(const std::string& ctx) const
{
    if (restitution) checkE(*restitution, ctx);
    if (friction) checkMu(*friction, ctx);
    if (rollingFriction) checkMuR(*rollingFriction, ctx);
    if (kn) requirePositive("kn", *kn, ctx);
    if (ktOverKn) requirePositive("ktOverKn", *ktOverKn, ctx);
}

void Foam::dem::contactOptions::validate() const
{
    if (!std::isfinite(rollingDampingRatio) || !(rollingDampingRatio >= 0))
    {
        throw parameterError("rollingDampingRatio", rollingDampingRatio, "[0, inf)", "contact model");
    }
}

Foam::dem::wallPairRule Foam::dem::wallPairRuleFromName(const std::string& name)
{
    std::string allowed;
    for (const auto& e : wallRules)
    {
        if (name == e.name) return e.rule;
        allowed += (allowed.empty() ? "" : " | ") + std::string(e.name);
    }
    throw parameterError("wallPairRule", name, allowed);
}

std::string Foam::dem::wallPairRuleName(wallPairRule r)
{
    for (const auto& e : wallRules) if (e.rule == r) return e.name;
    return "unknown";
}

Foam::dem::rollingModelType Foam::dem::rollingModelFromName(const std::string& name)
{
    std::string allowed;
    for (const auto& e : rollingModels)
    {
        if (name == e.name) return e.type;
        allowed += (allowed.empty() ? "" : " | ") + std::string(e.name);
    }
    throw parameterError("rollingModel", name, allowed);
}

std::string Foam::dem::rollingModelName(rollingModelType t)
{
    for (const auto& e : rollingModels) if (e.type == t) return e.name;
    return "unknown";
}

void Foam::dem::demSpeciesTable::setContactOptions(const contactOptions& o)
{
    o.validate();
    options_ = o;
    built_ = false;
}

double Foam::dem::demSpeciesTable::betaFromRestitution(double e)
{
    if (e >= 1) return 0;
    if (e <= 0) return 1;   // the limit of -ln e/sqrt(ln^2 e + pi^2): critical damping
    const double l = std::log(e);
    return -l/std::sqrt(l*l + pi*pi);
}

int Foam::dem::demSpeciesTable::addSpecies(const speciesParams& s)
{
    s.validate();
    for (const auto& o : species_)
    {
        if (o.name == s.name)
        {
            throw parameterError("name", s.name, "a name not used by another species", "species");
        }
    }
    species_.push_back(s);
    built_ = false;
    return static_cast<int>(species_.size()) - 1;
}

int Foam::dem::demSpeciesTable::addWallMaterial(const wallMaterial& w)
{
    w.validate();
    walls_.push_back(w);
    built_ = false;
    return static_cast<int>(walls_.size()) - 1;
}

void Foam::dem::demSpeciesTable::setOverride(int i, int j, const pairOverride& o)
{
    if (i < 0 || j < 0 || i >= nSpecies() || j >= nSpecies())
    {
        throw parameterError("pair", std::to_string(i) + "," + std::to_string(j),
            "species indices in [0, " + std::to_string(nSpecies()) + ")", "pair override");
    }
    o.validate("pair override " + species_[i].name + "-" + species_[j].name);
    overrides_[{std::min(i, j), std::max(i, j)}] = o;
    built_ = false;
}

void Foam::dem::demSpeciesTable::setWallOverride(int w, int i, const pairOverride& o)
{
    if (w < 0 || i < 0 || w >= nWallMaterials() || i >= nSpecies())
    {
        throw parameterError("pair", std::to_string(w) + "," + std::to_string(i),
            "valid wall material and species indices", "wall pair override");
    }
    o.validate("wall pair override " + walls_[w].name + "-" + species_[i].name);
    wallOverrides_[{w, i}] = o;
    built_ = false;
}

void Foam::dem::demSpeciesTable::setCharacteristicVelocity(double v)
{
    requirePositive("characteristicVelocity", v, "contact model");
    vChar_ = v;
    built_ = false;
}

int Foam::dem::demSpeciesTable::speciesIndex(const std::string& name) const
{
    for (std::size_t i = 0; i < species_.size(); ++i)
    {
        if (species_[i].name == name) return static_cast<int>(i);
    }
    throw parameterError("species", name, "one of the declared species", "particle");
}

void Foam::dem::demSpeciesTable::derive
(
    pairParams& p, std::optional<double> kn, double mNom, double rNom,
    double mMin, double rMin, const pairOverride* ovr
) const
{
    // kn: given, else the linear stiffness with the same maximum overlap as
    // Hertz at vChar:
    //   delta_max = (15 m* v^2/(16 E* sqrt(R*)))^(2/5),  kn = m* v^2/delta_max^2
    if (kn)
    {
        p.kn = *kn;
    }
    else
    {
        const double dmax = hertzMaxOverlap(p.Estar, rNom, mNom, vChar_);
        p.kn = mNom*(vChar_*vChar_)/(dmax*dmax);
    }
    p.ktOverKn = 4*p.Gstar/p.Estar;   // = 2(1-nu)/(2-nu) for like materials

    if (ovr)
    {
        if (ovr->restitution) p.e = *ovr->restitution;
        if (ovr->friction) p.mu = *ovr->friction;
        if (ovr->rollingFriction) p.muR = *ovr->rollingFriction;
        if (ovr->kn) p.kn = *ovr->kn;
        if (ovr->ktOverKn) p.ktOverKn = *ovr->ktOverKn;
    }
    p.kt = p.ktOverKn*p.kn;
    p.beta = betaFromRestitution(p.e);
    p.etaNFactor = 2*p.beta*std::sqrt(p.kn);
    p.hertzDamp = 2*std::sqrt(5.0/6.0)*p.beta;
    p.hertzDampN = p.hertzDamp*std::sqrt(2*p.Estar);
    // the tangential dashpot off: both laws see a zero coefficient (no branch)
    const double tBeta = options_.tangentialDamping ? 1.0 : 0.0;
    p.etaTFactor = tBeta*2*p.beta*std::sqrt(p.kt);
    p.hertzDampT = tBeta*p.hertzDamp*std::sqrt(8*p.Gstar);
    p.mRefMin = mMin;
    p.rRefMin = rMin;
    p.clipFn = options_.clipNormalForce;
    p.kRollFactor = options_.rolling == rollingModelType::epsd ? 2.25*p.muR*p.muR : 0.0;
    p.rollDampRatio = options_.rolling == rollingModelType::epsd ? options_.rollingDampingRatio : 0.0;
}


Foam::dem::pairParams Foam::dem::demSpeciesTable::mix
(
    const std::string& name,
    const speciesParams& si, const speciesParams& sj,
    double mNom, double rNom, double mMin, double rMin,
    const pairOverride* ovr
) const
{
    pairParams p;
    p.name = name;
    const double Ei = si.youngsModulus, nui = si.poissonRatio;
    const double Ej = sj.youngsModulus, nuj = sj.poissonRatio;
    p.Estar = 1.0/((1 - nui*nui)/Ei + (1 - nuj*nuj)/Ej);
    const double Gi = Ei/(2*(1 + nui));
    const double Gj = Ej/(2*(1 + nuj));
    p.Gstar = 1.0/((2 - nui)/Gi + (2 - nuj)/Gj);
    p.e = 0.5*(si.restitution + sj.restitution);
    p.mu = 0.5*(si.friction + sj.friction);
    p.muR = 0.5*(si.rollingFriction + sj.rollingFriction);
    std::optional<double> kn;
    if (si.kn && sj.kn) kn = 2*(*si.kn)*(*sj.kn)/((*si.kn) + (*sj.kn));
    derive(p, kn, mNom, rNom, mMin, rMin, ovr);
    return p;
}


Foam::dem::pairParams Foam::dem::demSpeciesTable::mixWall
(
    const speciesParams& si, const wallMaterial& w,
    double mNom, double rNom, double mMin, double rMin,
    const pairOverride* ovr
) const
{
    pairParams p;
    p.name = w.name + "-" + si.name;
    const double Ei = si.youngsModulus, nui = si.poissonRatio;
    const double Gi = Ei/(2*(1 + nui));
    if (w.rigid)
    {
        p.Estar = 1.0/((1 - nui*nui)/Ei);
        p.Gstar = 1.0/((2 - nui)/Gi);
    }
    else
    {
        const double Ej = w.youngsModulus, nuj = w.poissonRatio;
        p.Estar = 1.0/((1 - nui*nui)/Ei + (1 - nuj*nuj)/Ej);
        const double Gj = Ej/(2*(1 + nuj));
        p.Gstar = 1.0/((2 - nui)/Gi + (2 - nuj)/Gj);
    }
    switch (options_.wallRule)
    {
        case wallPairRule::wall:
            p.e = w.restitution;
            p.mu = w.friction;
            p.muR = w.rollingFriction;
            break;
        case wallPairRule::species:
            p.e = si.restitution;
            p.mu = si.friction;
            p.muR = si.rollingFriction;
            break;
        case wallPairRule::mean:
            p.e = 0.5*(si.restitution + w.restitution);
            p.mu = 0.5*(si.friction + w.friction);
            p.muR = 0.5*(si.rollingFriction + w.rollingFriction);
            break;
    }
    // a wall's own kn wins, else the species' (the particle-wall stiffness)
    std::optional<double> kn = w.kn ? w.kn : si.kn;
    derive(p, kn, mNom, rNom, mMin, rMin, ovr);
    return p;
}


std::string Foam::dem::demSpeciesTable::summary() const
{
    std::ostringstream os;
    os  << "DEM pair parameters (wallPairRule " << wallPairRuleName(options_.wallRule)
        << ", tangentialDamping " << (options_.tangentialDamping ? "yes" : "no")
        << ", clipNormalForce " << (options_.clipNormalForce ? "yes" : "no")
        << ", rollingModel " << rollingModelName(options_.rolling) << "):";
    auto line = [&](const pairParams& p, bool ovr)
    {
        os  << "\n    " << p.name << ": e " << toString(p.e) << ", mu " << toString(p.mu);
        if (options_.rolling != rollingModelType::none) os << ", muR " << toString(p.muR);
        os  << ", E* " << toString(p.Estar) << " Pa, kn " << toString(p.kn) << " N/m"
            << (ovr ? " (pair override)" : "");
    };
    const std::size_t nS = species_.size();
    for (std::size_t i = 0; i < nS; ++i)
    {
        for (std::size_t j = i; j < nS; ++j)
        {
            line(pairs_[i*nS + j], overrides_.count({int(i), int(j)}) > 0);
        }
    }
    for (std::size_t w = 0; w < walls_.size(); ++w)
    {
        for (std::size_t i = 0; i < nS; ++i)
        {
            line(wallPairs_[w*nS + i], wallOverrides_.count({int(w), int(i)}) > 0);
            if (walls_[w].rigid) os << " (rigid wall)";
        }
    }
    return os.str();
}


void Foam::dem::demSpeciesTable::build()
{
    const std::size_t nS = species_.size();
    pairs_.assign(nS*nS, pairParams());
    wallPairs_.assign(walls_.size()*nS, pairParams());

    auto massOf = [](const speciesParams& s, double d)
    {
        return s.density*pi*d*d*d/6.0;
    };

    for (std::size_t i = 0; i < nS; ++i)
    {
        const auto& a = species_[i];
        for (std::size_t j = 0; j < nS; ++j)
        {
            const auto& b = species_[j];
            const auto key = std::make_pair(int(std::min(i, j)), int(std::max(i, j)));
            const auto it = overrides_.find(key);
            const double ma = massOf(a, a.diameter), mb = massOf(b, b.diameter);
            const double ra = 0.5*a.diameter, rb = 0.5*b.diameter;
            const double maMin = massOf(a, a.dMin()), mbMin = massOf(b, b.dMin());
            const double raMin = 0.5*a.dMin(), rbMin = 0.5*b.dMin();
            // mix symmetrically: always (lower index, higher index)
            const bool sw = i > j;
            const auto& s1 = sw ? b : a;
            const auto& s2 = sw ? a : b;
            pairs_[i*nS + j] = mix
            (
                a.name + "-" + b.name, s1, s2,
                ma*mb/(ma + mb), ra*rb/(ra + rb),
                maMin*mbMin/(maMin + mbMin), raMin*rbMin/(raMin + rbMin),
                it == overrides_.end() ? nullptr : &it->second
            );
        }
        for (std::size_t w = 0; w < walls_.size(); ++w)
        {
            const auto& wm = walls_[w];
            wallPairs_[w*nS + i] = mixWall
            (
                a, wm,
                massOf(a, a.diameter), 0.5*a.diameter,
                massOf(a, a.dMin()), 0.5*a.dMin(),
                wallOverride(int(w), int(i))
            );
        }
    }
    built_ = true;
}
