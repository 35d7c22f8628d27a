// Entries of demCloudProperties the selected models do not use: each rule
// reports what the kernel really ignores (cross-checked by perturbing the
// entry and comparing the pair constants the law reads), and nothing else.
#include "../demFoamTestSupport.H"
#include "demSpeciesDict.H"
#include "demUnusedEntries.H"
#include "demWallPatches.H"

#include <sstream>

using namespace Foam;

namespace
{

const dem::contactModelType lsd = dem::contactModelType::linearSpringDashpot;
const dem::contactModelType hm = dem::contactModelType::hertzMindlin;

//- The table of a demCloudProperties text, as demCloud builds it
dem::demSpeciesTable tableOf(const dictionary& d)
{
    dem::demSpeciesTable table;
    table.setContactOptions(readDemContactOptions(d));
    for (const auto& s : readDemSpeciesList(d)) table.addSpecies(s);
    const HashTable<label> mats = readDemWallMaterials(d, table);
    readDemWallPairTable(d, mats, table);
    return table;
}

std::vector<demUnusedEntry> unusedOf
(
    const std::string& text, dem::contactModelType model, bool parallel = false
)
{
    const dictionary d = demTest::dictFromString(text);
    return findDemUnusedEntries(d, tableOf(d), model, parallel);
}

bool reported
(
    const std::vector<demUnusedEntry>& u, const std::string& scope, const std::string& key
)
{
    for (const auto& e : u) if (e.scope == scope && e.keyword == key) return true;
    return false;
}

std::string list(const std::vector<demUnusedEntry>& u)
{
    std::string s;
    for (const auto& e : u) s += "[" + e.scope + ": " + e.keyword + "] ";
    return s;
}

// Two species of equal nu with E and kn, a wall with E and kn: the tutorials' setup
const std::string base =
    "species {"
    " N3 { diameter 3.3e-3; density 1140; E 5e4; kn 5e4; nu 0.46; e 0.77; mu 0.4; }"
    " A3 { diameter 3.3e-3; density 3600; E 7e4; kn 4e4; nu 0.46; e 0.82; mu 0.4; } }"
    " wallMaterials { drum { E 5e4; kn 5e4; nu 0.46; e 0.8; mu 0.4; } }";

//- The linear law's constants of every pair (what it reads)
std::vector<double> linearConstants(dem::demSpeciesTable t)
{
    t.build();
    std::vector<double> c;
    for (const auto* ps : {&t.pairs(), &t.wallPairs()})
    {
        for (const auto& p : *ps)
        {
            for (double v : {p.kn, p.kt, p.etaNFactor, p.etaTFactor}) c.push_back(v);
        }
    }
    return c;
}

} // End anonymous namespace


TEST(demUnusedEntries, eWithKnUnderTheLinearLaw)
{
    const auto u = unusedOf(base + " characteristicVelocity 1;", lsd);
    EXPECT_TRUE(reported(u, "species N3", "E")) << list(u);
    EXPECT_TRUE(reported(u, "species A3", "E")) << list(u);
    EXPECT_TRUE(reported(u, "wallMaterials drum", "E")) << list(u);
    EXPECT_TRUE(reported(u, "", "characteristicVelocity")) << list(u);
    // nu sets kt/kn, kn the stiffness: both used
    for (const char* key : {"nu", "kn", "e", "mu"})
    {
        EXPECT_FALSE(reported(u, "species N3", key)) << key << ": " << list(u);
    }
    EXPECT_EQ(u.size(), 4u) << list(u);
}


TEST(demUnusedEntries, eIsUsedWhereAPairDerivesKnOrNuDiffers)
{
    // N6 gives no kn: the pairs N3-N6 and N6-N6 derive kn from E (drum-N6
    // takes the wall's kn): N3's and N6's E are used, the wall's is not
    const std::string mixed =
        "species {"
        " N3 { diameter 3.3e-3; density 1140; E 5e4; kn 5e4; nu 0.46; e 0.77; mu 0.4; }"
        " N6 { diameter 6.4e-3; density 1140; E 5e4; nu 0.46; e 0.78; mu 0.4; } }"
        " wallMaterials { drum { E 5e4; kn 5e4; nu 0.46; e 0.8; mu 0.4; } }"
        " characteristicVelocity 1;";
    auto u = unusedOf(mixed, lsd);
    EXPECT_FALSE(reported(u, "species N3", "E")) << list(u);
    EXPECT_FALSE(reported(u, "species N6", "E")) << list(u);
    EXPECT_FALSE(reported(u, "", "characteristicVelocity")) << list(u);
    EXPECT_TRUE(reported(u, "wallMaterials drum", "E")) << list(u);

    // kn everywhere, but A3's nu differs: kt/kn = 4 G*/E* of N3-A3 depends on E
    const std::string nuDiffers =
        "species {"
        " N3 { diameter 3.3e-3; density 1140; E 5e4; kn 5e4; nu 0.46; e 0.77; mu 0.4; }"
        " A3 { diameter 3.3e-3; density 3600; E 7e4; kn 4e4; nu 0.3; e 0.82; mu 0.4; } }"
        " wallMaterials { drum { rigid yes; kn 5e4; e 0.8; mu 0.4; } }";
    u = unusedOf(nuDiffers, lsd);
    EXPECT_FALSE(reported(u, "species N3", "E")) << list(u);
    EXPECT_FALSE(reported(u, "species A3", "E")) << list(u);
}


TEST(demUnusedEntries, reportedEIsWhatTheKernelIgnores)
{
    // Perturb each species' E: the linear law's constants change exactly
    // when E is not reported as unused
    for (const std::string& text :
    {
        base,
        std::string(
        "species {"
        " N3 { diameter 3.3e-3; density 1140; E 5e4; kn 5e4; nu 0.46; e 0.77; mu 0.4; }"
        " N6 { diameter 6.4e-3; density 1140; E 5e4; nu 0.46; e 0.78; mu 0.4; } }"
        " wallMaterials { drum { E 5e4; kn 5e4; nu 0.46; e 0.8; mu 0.4; } }"),
        std::string(
        "species {"
        " N3 { diameter 3.3e-3; density 1140; E 5e4; kn 5e4; nu 0.46; e 0.77; mu 0.4; }"
        " A3 { diameter 3.3e-3; density 3600; E 7e4; kn 4e4; nu 0.3; e 0.82; mu 0.4; } }"
        " wallMaterials { drum { E 5e4; nu 0.3; e 0.8; mu 0.4; } }")
    })
    {
        const dictionary d = demTest::dictFromString(text);
        const dem::demSpeciesTable t = tableOf(d);
        const auto u = findDemUnusedEntries(d, t, lsd, false);
        const std::vector<double> ref = linearConstants(t);
        for (int i = 0; i < t.nSpecies(); ++i)
        {
            dem::demSpeciesTable p;
            p.setContactOptions(t.options());
            for (int j = 0; j < t.nSpecies(); ++j)
            {
                dem::speciesParams s = t.species(j);
                if (j == i) s.youngsModulus *= 3;
                p.addSpecies(s);
            }
            for (int w = 0; w < t.nWallMaterials(); ++w) p.addWallMaterial(t.wall(w));
            const std::vector<double> per = linearConstants(p);
            bool same = true;
            for (std::size_t k = 0; k < ref.size(); ++k)
            {
                same = same && std::abs(per[k] - ref[k]) <= 1e-12*std::abs(ref[k]);
            }
            EXPECT_EQ(same, reported(u, "species " + t.species(i).name, "E"))
                << t.species(i).name << " in " << text << ": " << list(u);
        }
    }
}


TEST(demUnusedEntries, knUnderHertzMindlin)
{
    const auto u = unusedOf
    (
        base + " wallPairs { drum-N3 { e 0.5; kn 3e4; } } characteristicVelocity 1;", hm
    );
    EXPECT_TRUE(reported(u, "species N3", "kn")) << list(u);
    EXPECT_TRUE(reported(u, "species A3", "kn")) << list(u);
    EXPECT_TRUE(reported(u, "wallMaterials drum", "kn")) << list(u);
    EXPECT_TRUE(reported(u, "wallPairs drum-N3", "kn")) << list(u);
    // Hertz reads E, nu and the characteristic velocity (t_c)
    EXPECT_FALSE(reported(u, "species N3", "E")) << list(u);
    EXPECT_FALSE(reported(u, "", "characteristicVelocity")) << list(u);
    EXPECT_FALSE(reported(u, "wallPairs drum-N3", "e")) << list(u);
}


TEST(demUnusedEntries, rollingEntriesByRollingModel)
{
    const std::string muR =
        "species {"
        " N3 { diameter 3.3e-3; density 1140; E 5e4; nu 0.46; e 0.77; mu 0.4; muR 0.1; } }"
        " wallMaterials { drum { E 5e4; nu 0.46; e 0.8; mu 0.4; muR 0.2; } }"
        " wallPairs { drum-N3 { muR 0.3; } } rollingDampingRatio 0.3;";
    auto u = unusedOf(muR + " rollingModel none;", lsd);
    EXPECT_TRUE(reported(u, "species N3", "muR")) << list(u);
    EXPECT_TRUE(reported(u, "wallMaterials drum", "muR")) << list(u);
    EXPECT_TRUE(reported(u, "wallPairs drum-N3", "muR")) << list(u);
    EXPECT_TRUE(reported(u, "", "rollingDampingRatio")) << list(u);

    u = unusedOf(muR + " rollingModel constantTorque;", lsd);
    EXPECT_FALSE(reported(u, "species N3", "muR")) << list(u);
    EXPECT_FALSE(reported(u, "wallPairs drum-N3", "muR")) << list(u);
    EXPECT_TRUE(reported(u, "", "rollingDampingRatio")) << list(u);
    // the wallPairs entry gives the only species' muR: the wall's is unused
    EXPECT_TRUE(reported(u, "wallMaterials drum", "muR")) << list(u);

    u = unusedOf(muR + " rollingModel epsd;", lsd);
    EXPECT_FALSE(reported(u, "", "rollingDampingRatio")) << list(u);
    EXPECT_FALSE(reported(u, "species N3", "muR")) << list(u);
}


TEST(demUnusedEntries, wallMaterialEntries)
{
    const std::string species =
        "species { N3 { diameter 3.3e-3; density 1140; E 5e4; nu 0.46; e 0.77; mu 0.4; } }";
    // a rigid wall drops its E and nu
    auto u = unusedOf(species + " wallMaterials { steel { rigid yes; E 2e11; nu 0.3; e 0.8; mu 0.4; } }", hm);
    EXPECT_TRUE(reported(u, "wallMaterials steel", "E")) << list(u);
    EXPECT_TRUE(reported(u, "wallMaterials steel", "nu")) << list(u);
    // wallPairRule species: the wall's e and mu are not taken
    u = unusedOf
    (
        species + " wallMaterials { drum { E 5e4; nu 0.46; e 0.8; mu 0.4; } }"
        " wallPairRule species;", hm
    );
    EXPECT_TRUE(reported(u, "wallMaterials drum", "e")) << list(u);
    EXPECT_TRUE(reported(u, "wallMaterials drum", "mu")) << list(u);
    u = unusedOf
    (
        species + " wallMaterials { drum { E 5e4; nu 0.46; e 0.8; mu 0.4; } }"
        " wallPairRule mean;", hm
    );
    EXPECT_TRUE(u.empty()) << list(u);
    // a wallPairs entry for every species replaces the wall's kn and e
    u = unusedOf
    (
        species + " wallMaterials { drum { E 5e4; nu 0.46; e 0.8; mu 0.4; kn 5e4; } }"
        " wallPairs { drum-N3 { e 0.5; kn 3e4; } }", lsd
    );
    EXPECT_TRUE(reported(u, "wallMaterials drum", "kn")) << list(u);
    EXPECT_TRUE(reported(u, "wallMaterials drum", "e")) << list(u);
    EXPECT_FALSE(reported(u, "wallMaterials drum", "mu")) << list(u);
}


TEST(demUnusedEntries, wallPairsAreTakenFromTheTable)
{
    // the report reads the wall pairs the table holds (what
    // readDemWallPairTable parsed), not the dictionary again: one parser
    const dictionary d = demTest::dictFromString(base);
    dem::demSpeciesTable t = tableOf(d);
    auto u = findDemUnusedEntries(d, t, lsd, false);
    EXPECT_FALSE(reported(u, "wallMaterials drum", "kn")) << list(u);
    dem::pairOverride o;
    o.kn = 3e4;
    for (int i = 0; i < t.nSpecies(); ++i) t.setWallOverride(0, i, o);
    u = findDemUnusedEntries(d, t, lsd, false);
    EXPECT_TRUE(reported(u, "wallMaterials drum", "kn")) << list(u);
    u = findDemUnusedEntries(d, t, hm, false);
    EXPECT_TRUE(reported(u, "wallPairs drum-N3", "kn")) << list(u);
    EXPECT_TRUE(reported(u, "wallPairs drum-A3", "kn")) << list(u);
}


TEST(demUnusedEntries, wallKeysOfAnotherMotionOrGeometry)
{
    const auto u = unusedOf
    (
        base + " walls {"
        " still { material drum; U (1 0 0); omega 5; revolutionsPerSecond 1; startTime 0.5;"
        "   origin (0 0 0); axis (0 0 1); radius 0.1; point (0 0 0); normal (0 0 1); }"
        " drum { material drum; motion rotating; geometry cylinder; origin (0 0 0);"
        "   axis (0 0 1); radius 0.025; omega 5; startTime 0.5; U (1 0 0); point (0 0 0); }"
        " lid { material drum; motion translating; geometry plane; point (0 0 0);"
        "   normal (0 0 1); U (1 0 0); startTime 0.1; radius 0.1; axis (0 0 1); omega 2; }"
        " end { material drum; motion rotating; origin (0 0 0); axis (0 0 1);"
        "   revolutionsPerSecond 1; radius 0.1; normal (0 0 1); } }",
        lsd
    );
    // the defaults, fixed and patch, read none of them
    for (const char* key :
        {"U", "omega", "revolutionsPerSecond", "startTime", "origin", "axis", "radius",
         "point", "normal"})
    {
        EXPECT_TRUE(reported(u, "walls still", key)) << key << ": " << list(u);
    }
    // a rotating cylinder shares origin and axis between motion and geometry
    EXPECT_TRUE(reported(u, "walls drum", "U")) << list(u);
    EXPECT_TRUE(reported(u, "walls drum", "point")) << list(u);
    for (const char* key : {"origin", "axis", "radius", "omega", "startTime", "material"})
    {
        EXPECT_FALSE(reported(u, "walls drum", key)) << key << ": " << list(u);
    }
    for (const char* key : {"radius", "axis", "omega"})
    {
        EXPECT_TRUE(reported(u, "walls lid", key)) << key << ": " << list(u);
    }
    for (const char* key : {"point", "normal", "U", "startTime"})
    {
        EXPECT_FALSE(reported(u, "walls lid", key)) << key << ": " << list(u);
    }
    EXPECT_TRUE(reported(u, "walls end", "radius")) << list(u);
    EXPECT_TRUE(reported(u, "walls end", "normal")) << list(u);
    EXPECT_FALSE(reported(u, "walls end", "axis")) << list(u);
    EXPECT_FALSE(reported(u, "walls end", "revolutionsPerSecond")) << list(u);
    EXPECT_EQ(u.size(), 3u + 9u + 2u + 3u + 2u) << list(u);   // base: three E
    // the reason names the choice
    for (const auto& e : u)
    {
        if (e.scope == "walls still" && e.keyword == "omega")
        {
            EXPECT_EQ(e.reason, "motion fixed: only a rotating wall has an angular speed");
        }
        if (e.scope == "walls lid" && e.keyword == "radius")
        {
            EXPECT_EQ(e.reason, "geometry plane: only a cylinder has a radius");
        }
    }
}


TEST(demUnusedEntries, reportedWallMotionKeysAreWhatTheMotionIgnores)
{
    // Perturb each motion keyword of a wall: the wall's velocity at t = 0.7
    // (startTime 0.5 or 1) changes exactly when the keyword is not reported
    struct value { std::string key, given, perturbed; };
    for (const char* rate : {"omega", "revolutionsPerSecond"})
    {
        const std::vector<value> values
        {
            {"U", "(1 0 0)", "(0 2 0)"}, {"origin", "(0 0 0.1)", "(0.1 0 0.1)"},
            {"axis", "(0 0 1)", "(1 0 0)"}, {rate, "2", "3"}, {"startTime", "0.5", "1"}
        };
        for (const char* motion : {"fixed", "translating", "rotating"})
        {
            auto wallText = [&](const std::string& perturb)
            {
                std::string t = std::string("material drum; motion ") + motion + ";";
                for (const value& v : values)
                {
                    t += " " + v.key + " " + (v.key == perturb ? v.perturbed : v.given) + ";";
                }
                return t;
            };
            auto velocityAt = [&](const std::string& text)
            {
                const dictionary d = demTest::dictFromString(text);
                dem::demWalls walls;
                const dem::demWallMotion m = readDemWallMotion(d);
                walls.addPlane(dem::vec3(0, 0, 0), dem::vec3(0, 0, 1), 0, m);
                const List<demScheduledMotion> scheduled
                ({
                    {demScheduledMotion::kind::plane, 0, m, d.get<scalar>("startTime")}
                });
                applyDemWallMotions(scheduled, 0.7, walls);
                return walls.planes[0].motion.velocityAt(dem::vec3(0.3, 0.2, 0.1));
            };
            const auto u = unusedOf(base + " walls { w { " + wallText("") + " } }", lsd);
            const dem::vec3 ref = velocityAt(wallText(""));
            for (const value& v : values)
            {
                const bool same = (velocityAt(wallText(v.key)) - ref).norm() == 0;
                EXPECT_EQ(same, reported(u, "walls w", v.key))
                    << motion << ", " << v.key << ": " << list(u);
            }
        }
    }
}


TEST(demUnusedEntries, runSettings)
{
    const std::string s = base + " skin 1e-4; skinFactor 0.2; haloWidth 0.01;"
        " checkParticlesEveryStep yes;";
    auto u = unusedOf(s, lsd, false);
    EXPECT_TRUE(reported(u, "", "skinFactor")) << list(u);
    EXPECT_TRUE(reported(u, "", "haloWidth")) << list(u);
    EXPECT_TRUE(reported(u, "", "checkParticlesEveryStep")) << list(u);
    u = unusedOf(s, lsd, true);
    EXPECT_FALSE(reported(u, "", "haloWidth")) << list(u);
    EXPECT_FALSE(reported(u, "", "checkParticlesEveryStep")) << list(u);
}


TEST(demUnusedEntries, reportNamesFileScopeKeywordAndModel)
{
    const dictionary d = demTest::dictFromString(base);
    std::ostringstream os;
    std::streambuf* old = std::cout.rdbuf(os.rdbuf());
    reportDemUnusedEntries(d, "demCloud", findDemUnusedEntries(d, tableOf(d), lsd, false));
    std::cout.rdbuf(old);
    const std::string out = os.str();
    EXPECT_NE(out.find("unused entry"), std::string::npos) << out;
    EXPECT_NE(out.find("species N3: 'E' is not used (contactModel linearSpringDashpot"),
        std::string::npos) << out;
}
