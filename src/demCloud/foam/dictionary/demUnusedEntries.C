/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demUnusedEntries.H"
#include "demWallPatches.H"

namespace
{
using namespace Foam;

//- Whether the wallPairs entry of wall material w and species s gives key
//  (the table holds what readDemWallPairTable read: one parser)
bool wallPairGives(const dem::demSpeciesTable& table, int w, int s, const std::string& key)
{
    const dem::pairOverride* o = table.wallOverride(w, s);
    if (!o) return false;
    if (key == "e") return bool(o->restitution);
    if (key == "mu") return bool(o->friction);
    if (key == "muR") return bool(o->rollingFriction);
    if (key == "kn") return bool(o->kn);
    return false;
}

//- Why a wall's keyword of another motion or geometry is not read
std::string wallKeyReason(const word& key, const word& motion, const word& geometry)
{
    const std::string m = "motion " + motion;
    const std::string g = "geometry " + geometry;
    if (key == "U") return m + ": only a translating wall has a surface velocity U";
    if (key == "omega" || key == "revolutionsPerSecond")
    {
        return m + ": only a rotating wall has an angular speed";
    }
    if (key == "startTime") return m + ": a fixed wall has no motion to start";
    if (key == "origin" || key == "axis")
    {
        return m + ", " + g + ": only a rotating wall or a cylinder has an axis";
    }
    if (key == "radius") return g + ": only a cylinder has a radius";
    if (key == "point" || key == "normal") return g + ": only a plane has a point and a normal";
    return m + ", " + g + ": not read";
}

} // End anonymous namespace


std::vector<Foam::demUnusedEntry> Foam::findDemUnusedEntries
(
    const dictionary& cloudDict,
    const dem::demSpeciesTable& table,
    dem::contactModelType model,
    bool parallel
)
{
    using dem::contactModelType;
    using dem::rollingModelType;
    std::vector<demUnusedEntry> unused;
    const dem::contactOptions& opt = table.options();
    const bool linear = model == contactModelType::linearSpringDashpot;
    const bool noRolling = opt.rolling == rollingModelType::none;
    const int nS = table.nSpecies();
    const int nW = table.nWallMaterials();
    auto pairGives = [&](int w, int s, const char* key)
    {
        return wallPairGives(table, w, s, key);
    };
    auto add = [&](const std::string& scope, const char* key, const std::string& reason)
    {
        unused.push_back({scope, key, reason});
    };

    // The linear law's kn of each pair without E (demSpecies.C mix, mixWall)
    auto speciesPairKn = [&](int i, int j)
    {
        return table.species(i).kn && table.species(j).kn;
    };
    auto wallPairKn = [&](int w, int i)
    {
        return pairGives(w, i, "kn") || table.wall(w).kn || table.species(i).kn;
    };
    bool everyPairKn = true;
    for (int i = 0; i < nS; ++i)
    {
        for (int j = i; j < nS; ++j) everyPairKn = everyPairKn && speciesPairKn(i, j);
        for (int w = 0; w < nW; ++w) everyPairKn = everyPairKn && wallPairKn(w, i);
    }

    const std::string lsd = "contactModel linearSpringDashpot";
    const std::string hm = "contactModel hertzMindlin";
    const std::string noneRoll = "rollingModel none: no rolling resistance acts";

    const dictionary& speciesDict = cloudDict.subDict("species");
    for (int i = 0; i < nS; ++i)
    {
        const dem::speciesParams& s = table.species(i);
        const dictionary& d = speciesDict.subDict(s.name);
        const std::string scope = "species " + s.name;
        if (!linear && d.found("kn"))
        {
            add(scope, "kn", hm + " takes its stiffness from E and nu");
        }
        if (linear && d.found("E"))
        {
            // E enters a pair only through a derived kn, or through
            // kt/kn = 4 G*/E* when the partner's nu differs
            bool used = false;
            for (int j = 0; j < nS; ++j)
            {
                used = used || !speciesPairKn(i, j)
                    || table.species(j).poissonRatio != s.poissonRatio;
            }
            for (int w = 0; w < nW; ++w)
            {
                used = used || !wallPairKn(w, i)
                    || (!table.wall(w).rigid && table.wall(w).poissonRatio != s.poissonRatio);
            }
            if (!used)
            {
                add(scope, "E", lsd + ": kn is given for every pair of this species; "
                    "E only derives kn where none is given, and kt/kn follows from nu");
            }
        }
        if (noRolling && d.found("muR")) add(scope, "muR", noneRoll);
    }

    const dictionary& matDict = cloudDict.subDict("wallMaterials");
    for (int w = 0; w < nW; ++w)
    {
        const dem::wallMaterial& m = table.wall(w);
        const dictionary& d = matDict.subDict(m.name);
        const std::string scope = "wallMaterials " + m.name;
        if (m.rigid)
        {
            for (const char* key : {"E", "nu"})
            {
                if (d.found(key)) add(scope, key, "rigid yes: a rigid wall has no compliance");
            }
        }
        if (d.found("kn"))
        {
            bool used = false;
            for (int i = 0; i < nS; ++i) used = used || !pairGives(w, i, "kn");
            if (!linear)
            {
                add(scope, "kn", hm + " takes its stiffness from E and nu");
            }
            else if (!used)
            {
                add(scope, "kn", "a wallPairs entry gives kn for every species");
            }
        }
        if (linear && !m.rigid && d.found("E"))
        {
            bool used = false;
            for (int i = 0; i < nS; ++i)
            {
                used = used || !wallPairKn(w, i)
                    || m.poissonRatio != table.species(i).poissonRatio;
            }
            if (!used)
            {
                add(scope, "E", lsd + ": kn is given for every pair of this wall; "
                    "E only derives kn where none is given, and kt/kn follows from nu");
            }
        }
        // the wall's e, mu, muR: by wallPairRule, unless a wallPairs entry wins
        for (const char* key : {"e", "mu", "muR"})
        {
            if (!d.found(key)) continue;
            if (std::string(key) == "muR" && noRolling)
            {
                add(scope, key, noneRoll);
                continue;
            }
            if (opt.wallRule == dem::wallPairRule::species)
            {
                add(scope, key, "wallPairRule species: the particle-wall pairs take the species' value");
                continue;
            }
            bool used = false;
            for (int i = 0; i < nS; ++i) used = used || !pairGives(w, i, key);
            if (!used) add(scope, key, "a wallPairs entry gives it for every species");
        }
    }

    for (int w = 0; w < nW; ++w)
    {
        for (int i = 0; i < nS; ++i)
        {
            const std::string scope =
                "wallPairs " + table.wall(w).name + "-" + table.species(i).name;
            if (!linear && pairGives(w, i, "kn")) add(scope, "kn", hm + " takes its stiffness from E and nu");
            if (noRolling && pairGives(w, i, "muR")) add(scope, "muR", noneRoll);
        }
    }

    // A wall's keywords of another motion or geometry: what each one reads
    // comes from demWallPatches, the reader
    if (const dictionary* wallsDict = cloudDict.findDict("walls"))
    {
        for (const entry& e : *wallsDict)
        {
            if (!e.isDict()) continue;
            const dictionary& d = e.dict();
            const word motion = demWallMotionName(d);
            const word geometry = demWallGeometryName(d);
            const wordList byMotion = demWallMotionKeywords(motion);
            const wordList byGeometry = demWallGeometryKeywords(geometry);
            for (const word& key : demWallChoiceKeywords())
            {
                if (!d.found(key) || byMotion.found(key) || byGeometry.found(key)) continue;
                add("walls " + e.keyword(), key.c_str(), wallKeyReason(key, motion, geometry));
            }
        }
    }

    // Top-level entries that only some choices read
    if (cloudDict.found("rollingDampingRatio") && opt.rolling != rollingModelType::epsd)
    {
        add("", "rollingDampingRatio", "rollingModel " + dem::rollingModelName(opt.rolling)
            + ": only epsd has a rolling dashpot");
    }
    if (linear && everyPairKn && cloudDict.found("characteristicVelocity"))
    {
        add("", "characteristicVelocity", lsd + ": kn is given for every pair; "
            "it only derives kn from E");
    }
    if (cloudDict.found("skinFactor") && cloudDict.getOrDefault<scalar>("skin", 0) > 0)
    {
        add("", "skinFactor", "skin > 0 is the Verlet skin");
    }
    if (!parallel)
    {
        for (const char* key : {"haloWidth", "checkParticlesEveryStep"})
        {
            if (cloudDict.found(key)) add("", key, "a serial run has no processor exchange");
        }
    }
    return unused;
}


void Foam::reportDemUnusedEntries
(
    const dictionary& cloudDict,
    const word& cloudName,
    const std::vector<demUnusedEntry>& unused
)
{
    for (const demUnusedEntry& u : unused)
    {
        Info<< "demCloud " << cloudName << ": unused entry in " << cloudDict.name() << ": "
            << (u.scope.empty() ? std::string() : u.scope + ": ").c_str()
            << "'" << u.keyword.c_str() << "' is not used (" << u.reason.c_str() << ")"
            << endl;
    }
}
