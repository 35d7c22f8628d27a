/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Species parameters: validation messages (keyword, value, range), mixing
    rules, overrides, wall pairs, model names.
\*---------------------------------------------------------------------------*/
#include "demTestScenes.H"

#include <gtest/gtest.h>
#include <cmath>
#include <functional>

using namespace demTest;

namespace
{
void expectParamError
(
    const std::function<void()>& f, const std::string& key, const std::string& range
)
{
    try
    {
        f();
        ADD_FAILURE() << "no parameterError for " << key;
    }
    catch (const parameterError& e)
    {
        EXPECT_EQ(e.keyword(), key);
        EXPECT_EQ(e.allowed(), range);
        const std::string msg = e.what();
        EXPECT_NE(msg.find(key), std::string::npos) << msg;
        EXPECT_NE(msg.find(range), std::string::npos) << msg;
        EXPECT_NE(msg.find(e.value()), std::string::npos) << msg;
    }
}
} // namespace

TEST(DemSpecies, RejectsImpossibleValues)
{
    auto bad = [](std::function<void(speciesParams&)> mod)
    {
        return [mod]()
        {
            speciesParams s = glass();
            mod(s);
            demSpeciesTable t;
            t.addSpecies(s);
        };
    };
    expectParamError(bad([](speciesParams& s) { s.diameter = 0; }), "diameter", "> 0");
    expectParamError(bad([](speciesParams& s) { s.diameter = -1; }), "diameter", "> 0");
    expectParamError(bad([](speciesParams& s) { s.density = 0; }), "density", "> 0");
    expectParamError(bad([](speciesParams& s) { s.youngsModulus = -5; }), "youngsModulus", "> 0");
    expectParamError(bad([](speciesParams& s) { s.kn = 0.0; }), "kn", "> 0");
    expectParamError(bad([](speciesParams& s) { s.restitution = -0.1; }), "restitution", "[0, 1]");
    expectParamError(bad([](speciesParams& s) { s.rollingFriction = -0.1; }), "rollingFriction", ">= 0");
    expectParamError(bad([](speciesParams& s) { s.restitution = 1.01; }), "restitution", "[0, 1]");
    expectParamError(bad([](speciesParams& s) { s.poissonRatio = 0.5; }), "poissonRatio", "(-1, 0.5)");
    expectParamError(bad([](speciesParams& s) { s.poissonRatio = -1; }), "poissonRatio", "(-1, 0.5)");
    expectParamError(bad([](speciesParams& s) { s.friction = -0.1; }), "friction", ">= 0");
    expectParamError(bad([](speciesParams& s) { s.density = std::nan(""); }), "density", "> 0");
    expectParamError(bad([](speciesParams& s) { s.diameterMin = 0.02; }), "diameterMin", "(0, diameter]");

    wallMaterial w = steel();
    w.restitution = -1;
    demSpeciesTable t;
    expectParamError([&]() { t.addWallMaterial(w); }, "restitution", "[0, 1]");
    contactOptions o;
    o.rollingDampingRatio = -1;
    expectParamError([&]() { t.setContactOptions(o); }, "rollingDampingRatio", "[0, inf)");
    expectParamError([]() { rollingModelFromName("cone"); }, "rollingModel",
        "none | constantTorque | epsd");
    expectParamError([]() { wallPairRuleFromName("max"); }, "wallPairRule", "wall | species | mean");
}

TEST(DemSpecies, RigidWallIsTheExactLimitOfAStiffWall)
{
    speciesParams s = glass();
    wallMaterial rigid = steel();
    rigid.rigid = true;
    rigid.youngsModulus = 0;        // not needed: not read
    wallMaterial stiff = steel();
    stiff.youngsModulus = 1e20;
    demSpeciesTable t;
    t.addSpecies(s);
    t.addWallMaterial(rigid);
    t.addWallMaterial(stiff);
    t.build();
    const double nu = s.poissonRatio, E = s.youngsModulus, G = E/(2*(1 + nu));
    EXPECT_DOUBLE_EQ(t.wallPair(0, 0).Estar, E/(1 - nu*nu));
    EXPECT_DOUBLE_EQ(t.wallPair(0, 0).Gstar, G/(2 - nu));
    EXPECT_NEAR(t.wallPair(1, 0).Estar, t.wallPair(0, 0).Estar, 1e-9*t.wallPair(0, 0).Estar);
    EXPECT_NEAR(t.wallPair(1, 0).kn, t.wallPair(0, 0).kn, 1e-9*t.wallPair(0, 0).kn);
}

TEST(DemSpecies, WallPairRuleChoosesRestitutionFrictionAndRolling)
{
    speciesParams s = glass();
    s.restitution = 0.5;
    s.friction = 0.2;
    s.rollingFriction = 0.1;
    wallMaterial w = steel();
    w.restitution = 0.9;
    w.friction = 0.6;
    w.rollingFriction = 0.3;
    auto pairWith = [&](wallPairRule r)
    {
        demSpeciesTable t;
        contactOptions o;
        o.wallRule = r;
        o.rolling = rollingModelType::epsd;
        t.setContactOptions(o);
        t.addSpecies(s);
        t.addWallMaterial(w);
        t.build();
        EXPECT_NE(t.summary().find("wallPairRule " + wallPairRuleName(r)), std::string::npos);
        return t.wallPair(0, 0);
    };
    const pairParams pw = pairWith(wallPairRule::wall);
    EXPECT_EQ(pw.e, 0.9); EXPECT_EQ(pw.mu, 0.6); EXPECT_EQ(pw.muR, 0.3);
    const pairParams ps = pairWith(wallPairRule::species);
    EXPECT_EQ(ps.e, 0.5); EXPECT_EQ(ps.mu, 0.2); EXPECT_EQ(ps.muR, 0.1);
    const pairParams pm = pairWith(wallPairRule::mean);
    EXPECT_DOUBLE_EQ(pm.e, 0.7); EXPECT_DOUBLE_EQ(pm.mu, 0.4); EXPECT_DOUBLE_EQ(pm.muR, 0.2);
    EXPECT_DOUBLE_EQ(pm.kRollFactor, 2.25*0.2*0.2);
}

TEST(DemSpecies, WallOverrideIsWhatTheWallPairTakes)
{
    demSpeciesTable t;
    speciesParams other = glass();
    other.name = "other";
    t.addSpecies(glass());
    t.addSpecies(other);
    t.addWallMaterial(steel());
    pairOverride o;
    o.kn = 3e4;
    o.restitution = 0.5;
    t.setWallOverride(0, 1, o);
    // the accessor gives what was set, for that pair only
    ASSERT_NE(t.wallOverride(0, 1), nullptr);
    EXPECT_EQ(*t.wallOverride(0, 1)->kn, 3e4);
    EXPECT_EQ(*t.wallOverride(0, 1)->restitution, 0.5);
    EXPECT_FALSE(t.wallOverride(0, 1)->friction);
    EXPECT_EQ(t.wallOverride(0, 0), nullptr);
    t.build();
    EXPECT_EQ(t.wallPair(0, 1).kn, 3e4);
    EXPECT_EQ(t.wallPair(0, 1).e, 0.5);
    EXPECT_NE(t.wallPair(0, 0).e, 0.5);
}


TEST(DemSpecies, TangentialDashpotOffAndCriticalDamping)
{
    speciesParams s = glass();
    s.restitution = 0;
    demSpeciesTable t;
    contactOptions o;
    o.tangentialDamping = false;
    t.setContactOptions(o);
    t.addSpecies(s);
    t.build();
    EXPECT_EQ(t.pair(0, 0).beta, 1.0);          // e = 0: critical damping
    EXPECT_GT(t.pair(0, 0).etaNFactor, 0.0);
    EXPECT_EQ(t.pair(0, 0).etaTFactor, 0.0);
    EXPECT_EQ(t.pair(0, 0).hertzDampT, 0.0);
}

TEST(DemSpecies, MessageNamesContext)
{
    speciesParams s = glass();
    s.name = "sand";
    s.density = -3;
    demSpeciesTable t;
    try
    {
        t.addSpecies(s);
        FAIL();
    }
    catch (const parameterError& e)
    {
        EXPECT_NE(std::string(e.what()).find("species sand"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("-3"), std::string::npos) << e.what();
    }
}

TEST(DemSpecies, UnknownContactModel)
{
    expectParamError([]() { contactModelFromName("hooke"); }, "contactModel",
        "linearSpringDashpot | hertzMindlin");
    EXPECT_EQ(contactModelFromName("hertzMindlin"), contactModelType::hertzMindlin);
    EXPECT_EQ(contactModelName(contactModelType::linearSpringDashpot), "linearSpringDashpot");
    demSpeciesTable t;
    t.addSpecies(glass());
    demSettings set;
    set.contactModel = "nonsense";
    EXPECT_THROW(demSystem(t, set), parameterError);
}

TEST(DemSpecies, DampingFromRestitutionIsExact)
{
    for (double e : {0.05, 0.3, 0.7, 0.99})
    {
        speciesParams s = glass();
        s.restitution = e;
        s.kn = 1e4;
        demSpeciesTable t;
        t.addSpecies(s);
        t.build();
        const pairParams& p = t.pair(0, 0);
        const double m = 0.5*2500*M_PI*1e-6/6;
        const double eta = p.etaNFactor*std::sqrt(m);
        // linear spring-dashpot: e = exp(-gamma t_c), gamma = eta/(2m)
        const double tc = linearContactDuration(p.kn, eta, m);
        EXPECT_NEAR(std::exp(-eta/(2*m)*tc), e, 1e-12);
    }
    EXPECT_EQ(demSpeciesTable::betaFromRestitution(1.0), 0.0);
}

TEST(DemSpecies, MixingRulesAndOverrides)
{
    demSpeciesTable t;
    speciesParams a = glass(0.01), b = glass(0.004);
    b.name = "small";
    b.youngsModulus = 1e8;
    b.restitution = 0.5;
    b.friction = 0.1;
    const int ia = t.addSpecies(a), ib = t.addSpecies(b);
    EXPECT_THROW(t.addSpecies(a), parameterError);   // duplicate name
    const int w = t.addWallMaterial(steel());
    t.build();
    const pairParams& ab = t.pair(ia, ib);
    const pairParams& ba = t.pair(ib, ia);
    EXPECT_DOUBLE_EQ(ab.kn, ba.kn);
    EXPECT_DOUBLE_EQ(ab.e, 0.7);
    EXPECT_DOUBLE_EQ(ab.mu, 0.3);
    const double Es = 1/((1 - 0.09)/5e7 + (1 - 0.09)/1e8);
    EXPECT_NEAR(ab.Estar, Es, 1e-6*Es);
    // like materials: kt/kn = 2(1-nu)/(2-nu)
    EXPECT_NEAR(t.pair(ia, ia).ktOverKn, 2*(1 - 0.3)/(2 - 0.3), 1e-12);
    // wall pair takes the wall's own e and mu
    EXPECT_DOUBLE_EQ(t.wallPair(w, ib).e, 0.9);
    EXPECT_DOUBLE_EQ(t.wallPair(w, ib).mu, 0.5);
    // derived kn: same maximum overlap as Hertz at v = 1 m/s
    {
        const pairParams& p = t.pair(ia, ia);
        const double m = 2500*M_PI*1e-6/6, ms = 0.5*m, rs = 0.0025;
        const double dH = std::pow(15*ms/(16*p.Estar*std::sqrt(rs)), 0.4);
        EXPECT_NEAR(std::sqrt(ms/p.kn), dH, 1e-12*dH + 1e-15);
    }
    pairOverride o;
    o.restitution = 0.2;
    o.kn = 777;
    t.setOverride(ib, ia, o);
    t.build();
    EXPECT_DOUBLE_EQ(t.pair(ia, ib).e, 0.2);
    EXPECT_DOUBLE_EQ(t.pair(ib, ia).kn, 777);
    EXPECT_DOUBLE_EQ(t.pair(ia, ia).e, 0.9);
    pairOverride bad;
    bad.friction = -1;
    EXPECT_THROW(t.setOverride(0, 1, bad), parameterError);
    EXPECT_THROW(t.setOverride(0, 5, o), parameterError);
}
