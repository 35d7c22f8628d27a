/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Stability analysis and the extreme cases of issue 3: dt refused / sub-
    stepped, very stiff springs at the limit, bad initial overlaps, moving
    more than a skin (and more than a radius) per step, density ratio 1:1000,
    friction 0 and 1, restitution 1 and ~0, NaN/Inf detection.
\*---------------------------------------------------------------------------*/
#include "demTestScenes.H"
#include "demVerificationCases.H"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>

using namespace demTest;

namespace
{
demSpeciesTable linearTable(double kn, double e = 0.5, double mu = 0.5)
{
    demSpeciesTable t;
    speciesParams s = glass();
    s.kn = kn;
    s.restitution = e;
    s.friction = mu;
    t.addSpecies(s);
    wallMaterial w = steel();
    w.kn = kn;
    w.restitution = e;
    w.friction = mu;
    t.addWallMaterial(w);
    return t;
}
} // namespace

TEST(DemStability, ReportsShortestContactAndRefusesLargeStep)
{
    demSpeciesTable t;
    speciesParams a = glass(0.01), b = glass(0.002);
    b.name = "fines";
    t.addSpecies(a);
    t.addSpecies(b);
    t.addWallMaterial(steel());
    demSettings set;
    demSystem sys(t, set);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    try
    {
        sys.initialise(1e-3);
        FAIL() << "dt not refused";
    }
    catch (const stabilityError& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(e.pair()), std::string::npos);
        EXPECT_NE(msg.find(toString(e.dtMax())), std::string::npos) << msg;
        EXPECT_NE(msg.find("largest allowed time step"), std::string::npos);
        const stabilityReport r = analyseStability(sys.species(), sys.model(), 10);
        EXPECT_EQ(e.pair(), r.pairMin);
        EXPECT_DOUBLE_EQ(e.dtMax(), r.tcMin/10);
        // the fines (smallest mass) give the shortest contact
        EXPECT_NE(r.pairMin.find("fines"), std::string::npos);
        for (const auto& en : r.entries) EXPECT_GE(en.tc, r.tcMin);
        EXPECT_EQ(r.entries.size(), 3u + 2u);
        EXPECT_NE(r.summary().find("shortest t_c"), std::string::npos);
    }
}

TEST(DemStability, ConfigurableRatioAndAutoSubStep)
{
    demSpeciesTable t = linearTable(1e5);
    t.build();
    const stabilityReport r0 = analyseStability(t, contactModelType::linearSpringDashpot, 20);
    EXPECT_DOUBLE_EQ(r0.dtMax, r0.tcMin/20);
    const double tc = r0.tcMin;
    demSettings set;
    set.timeStepRatio = 20;
    {
        demSystem sys(t, set);
        sys.addParticle(1, 0, 0.01, vec3(0, 0, 1));
        sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
        EXPECT_THROW(sys.initialise(tc/15), stabilityError);
        EXPECT_NO_THROW(sys.initialise(tc/25));
        EXPECT_THROW(sys.setTimeStep(tc/19), stabilityError);
    }
    set.autoSubStep = true;
    demSystem sys(t, set);
    sys.addParticle(1, 0, 0.01, vec3(0, 0, 0.0051), vec3(0, 0, -1));
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    const stabilityReport& r = sys.initialise(tc/3);
    EXPECT_EQ(r.nSubSteps, 7);
    for (int k = 0; k < 200; ++k) sys.step();
    EXPECT_EQ(sys.stepIndex(), 1400);
    EXPECT_GT(sys.particles().v[0][2], 0.0);    // bounced
    EXPECT_LT(sys.particles().v[0][2], 1.0);
}

TEST(DemStability, VeryStiffSpringAtTheLimitStaysBounded)
{
    // kn = 1e9 N/m for a 1 cm glass bead, dt = t_c/10 exactly
    demSpeciesTable t = linearTable(1e9, 0.9);
    demSettings set;
    set.gravity = vec3::Zero();
    demSystem sys(t, set);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    sys.addParticle(1, 0, 0.01, vec3(0, 0, 0.005 + 1e-7), vec3(0.3, 0, -2));
    sys.addParticle(2, 0, 0.01, vec3(0.0, 0, 0.015 + 2e-7), vec3(0, 0, -2));
    demSpeciesTable tb = t;
    tb.build();
    const stabilityReport r0 = analyseStability(tb, contactModelType::linearSpringDashpot, 10);
    sys.initialise(r0.dtMax);
    const double E0 = sys.kineticEnergy();
    for (int k = 0; k < 2000; ++k) sys.step();
    EXPECT_LE(sys.kineticEnergy(), E0*1.0001);
    EXPECT_GT(sys.particles().v[0][2], 0.0);
}

TEST(DemStability, BadInitialOverlapIsRefusedSmallOneIsBounded)
{
    demSpeciesTable t = linearTable(1e5, 0.5);
    demSettings set;
    set.gravity = vec3::Zero();
    {
        demSystem sys(t, set);
        sys.addParticle(7, 0, 0.01, vec3(0, 0, 0));
        sys.addParticle(8, 0, 0.01, vec3(0.008, 0, 0));   // 40% of r overlap
        try
        {
            sys.initialise(1e-6);
            FAIL();
        }
        catch (const numericalError& e)
        {
            const std::string msg = e.what();
            EXPECT_NE(msg.find("7"), std::string::npos);
            EXPECT_NE(msg.find("8"), std::string::npos);
            EXPECT_NE(msg.find("maxInitialOverlap"), std::string::npos);
        }
    }
    {
        demSystem sys(t, set);
        sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
        sys.addParticle(1, 0, 0.01, vec3(0, 0, 0.0049));   // 2% into the wall
        EXPECT_NO_THROW(sys.initialise(1e-6));
        for (int k = 0; k < 2000; ++k) sys.step();
        // released elastic energy bounds the speed: v <= delta sqrt(k/m)
        const double m = 2500*M_PI*1e-6/6;
        const double vMax = 1e-4*std::sqrt(1e5/m);
        EXPECT_LE(sys.particles().v[0].norm(), vMax*1.001);
        // and the wall did push it out: off the wall, moving away along the normal
        // with a good part of that speed (e = 0.5 damps the release)
        EXPECT_GT(sys.particles().x[0][2], 0.005);
        EXPECT_GT(sys.particles().v[0][2], 0.3*vMax);
        EXPECT_NEAR(sys.particles().v[0][0], 0.0, 1e-12*vMax);
    }
}

TEST(DemStability, MovingMoreThanASkinPerStepKeepsContacts)
{
    auto run = [](double skin, double v)
    {
        demSpeciesTable t = linearTable(1e5, 0.8);
        demSettings set;
        set.gravity = vec3::Zero();
        set.skin = skin;
        demSystem sys(t, set);
        sys.addParticle(1, 0, 0.01, vec3(0, 0, 0), vec3(v, 0, 0));
        sys.addParticle(2, 0, 0.01, vec3(0.05, 0, 0));
        sys.initialise(2e-5);
        for (int k = 0; k < 400; ++k) sys.step();
        return sys.particles().v[1][0];
    };
    // v dt = 2e-4 m = 20 skins of 1e-5 m, but < radius
    const double a = run(1e-5, 10.0), b = run(1e-3, 10.0);
    EXPECT_GT(a, 1.0);
    EXPECT_EQ(a, b);
    // more than a radius per step: refused with particle id and step
    try
    {
        run(1e-5, 400.0);
        FAIL();
    }
    catch (const numericalError& e)
    {
        EXPECT_EQ(e.particle(), 1u);
        EXPECT_EQ(e.step(), 0);
        EXPECT_NE(std::string(e.what()).find("more than its radius"), std::string::npos);
    }
}

TEST(DemStability, DensityRatio1To1000)
{
    demSpeciesTable t;
    speciesParams light = glass(), heavy = glass();
    light.name = "light";
    light.density = 10;
    heavy.name = "heavy";
    heavy.density = 10000;
    light.kn = heavy.kn = 1e4;
    t.addSpecies(light);
    t.addSpecies(heavy);
    wallMaterial w = steel();
    w.kn = 1e4;
    t.addWallMaterial(w);
    t.build();
    const stabilityReport r0 = analyseStability(t, contactModelType::linearSpringDashpot, 10);
    EXPECT_EQ(r0.pairMin, "light-light");
    demSettings set;
    demSystem sys(t, set);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    // heavy resting on light resting on the floor
    sys.addParticle(1, 0, 0.01, vec3(0, 0, 0.005));
    sys.addParticle(2, 1, 0.01, vec3(0, 0, 0.015));
    sys.initialise(r0.dtMax);
    // the heavy-on-light contact is damped with m* ~ m_light (weakly): it
    // must stay bounded by the undamped release from zero overlap (2x static)
    const double mh = 10000*M_PI*1e-6/6, ml = 10*M_PI*1e-6/6;
    const double sWall = (mh + ml)*9.81/1e4, sPair = mh*9.81/1e4;
    double maxWall = 0, maxPair = 0;
    const auto& P = sys.particles();
    for (int k = 0; k < 30000; ++k)
    {
        sys.step();
        maxWall = std::max(maxWall, 0.005 - P.x[0][2]);
        maxPair = std::max(maxPair, 0.01 - (P.x[1][2] - P.x[0][2]));
    }
    EXPECT_LT(maxWall, 2.02*sWall);
    EXPECT_GT(maxWall, 1.5*sWall);
    EXPECT_LT(maxPair, 2.02*sPair);
    EXPECT_GT(P.x[1][2], P.x[0][2]);
    // Not merely bounded: the stack oscillates about its static equilibrium.
    // The heavy-on-light contact is damped through m* ~ m_light, so it decays
    // over seconds; over whole periods of the heavy particle's oscillation
    // (T = 2 pi sqrt(m_h/k), both springs in series) the mean overlaps are the
    // static ones, (m_h + m_l) g/k at the floor and m_h g/k between the two.
    const double T = 2*M_PI*std::sqrt(mh*(1/1e4 + 1/1e4));
    const int nT = int(std::lround(10*T/sys.timeStep()));
    double meanWall = 0, meanPair = 0;
    for (int k = 0; k < nT; ++k)
    {
        sys.step();
        meanWall += (0.005 - P.x[0][2])/nT;
        meanPair += (0.01 - (P.x[1][2] - P.x[0][2]))/nT;
    }
    EXPECT_NEAR(meanWall, sWall, 0.02*sWall);
    EXPECT_NEAR(meanPair, sPair, 0.02*sPair);
}

TEST(DemStability, ZeroFrictionAndFrictionOne)
{
    using namespace Foam::dem::verification;
    // mu = 0: no spin from an oblique impact, tangential velocity unchanged
    const auto r0 = obliqueImpactWall(2.0, 0.0, 50);
    EXPECT_EQ(r0[1].measured, 0.0);
    EXPECT_NEAR(r0[0].measured, -1.0, 1e-12);
    // mu = 1: the sticking regime (v_t/v_n <= 3.5)
    const auto r1 = obliqueImpactWall(2.0, 1.0, 50);
    EXPECT_LT(r1[0].error, 1e-3);
    EXPECT_LT(r1[1].error, 1e-3);
}

TEST(DemStability, RestitutionOneConservesEnergyAndNearZeroIsBounded)
{
    using namespace Foam::dem::verification;
    // documented tolerance: 1e-3 relative over 0.2 s of a 27-particle gas
    const auto g = elasticGasEnergy(contactModelType::linearSpringDashpot, 20, 3);
    EXPECT_LT(g[0].error, 1e-3);
    const auto h = elasticGasEnergy(contactModelType::hertzMindlin, 20, 3);
    EXPECT_LT(h[0].error, 1e-3);
    const auto z = normalImpactWall(contactModelType::linearSpringDashpot, 0.01, 50);
    EXPECT_GE(z[0].measured, 0.0);
    EXPECT_NEAR(z[0].measured, 0.01, 2e-3);
}

TEST(DemStability, NaNDetectedWithinTheStepWithParticleId)
{
    demSpeciesTable t = linearTable(1e5);
    demSettings set;
    demSystem sys(t, set);
    sys.addParticle(41, 0, 0.01, vec3(0, 0, 0));
    sys.addParticle(makeParticleId(3, 42), 0, 0.01, vec3(0.1, 0, 0));
    sys.initialise(1e-5);
    for (int k = 0; k < 5; ++k) sys.step();
    sys.particles().fExt[1] = vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    try
    {
        sys.step();
        FAIL();
    }
    catch (const numericalError& e)
    {
        EXPECT_EQ(e.particle(), makeParticleId(3, 42));
        EXPECT_EQ(e.step(), 5);
        const std::string msg = e.what();
        EXPECT_NE(msg.find("origProc 3"), std::string::npos) << msg;
        EXPECT_NE(msg.find("origId 42"), std::string::npos) << msg;
        EXPECT_NE(msg.find("step 5"), std::string::npos) << msg;
    }
    demSystem s2(t, set);
    s2.addParticle(1, 0, 0.01, vec3(0, std::numeric_limits<double>::infinity(), 0));
    EXPECT_THROW(s2.initialise(1e-5), numericalError);
}

TEST(DemStability, NegativeSkinIsRefused)
{
    demSettings set;
    set.skin = -1e-3;
    try
    {
        set.validate();
        FAIL() << "skin -1e-3 accepted";
    }
    catch (const parameterError& e)
    {
        EXPECT_EQ(e.keyword(), "skin");
        EXPECT_NE(e.allowed().find("[0, inf)"), std::string::npos);
    }
}

// The skin is skinFactor times the largest diameter in use (sizeDiameter, set by
// the cloud from the species with particles or an injection), not of every
// species listed: a 6.4 mm species beside 0.7 mm beads would widen every list
// ninefold. Unset, the largest of the table and the particles, as before; the
// results do not depend on it (the pair sums' order is the partner ids')
TEST(DemStability, SkinFollowsTheSizeDiameterInUse)
{
    demSpeciesTable t = linearTable(1e5);
    speciesParams big = glass();
    big.name = "big";
    big.diameter = 0.064;
    big.kn = 1e5;
    t.addSpecies(big);
    t.build();
    const auto run = [&t](double sizeDiameter, double& skin)
    {
        demSettings set;
        set.skinFactor = 0.1;
        demSystem sys(t, set);
        sys.setSizeDiameter(sizeDiameter);
        sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
        // a small column of the listed species 0 only (glass(): d 0.01 m)
        for (int k = 0; k < 6; ++k)
        {
            sys.addParticle(k + 1, 0, 0.005, vec3(1e-3*k, 0, 0.006 + 0.0105*k));
        }
        sys.initialise(1e-5);
        for (int k = 0; k < 10000; ++k) sys.step();
        skin = sys.skin();
        return sys.particles().x;
    };
    double skinAll = 0, skinInUse = 0;
    const auto xAll = run(0, skinAll);
    const auto xInUse = run(0.01, skinInUse);
    EXPECT_DOUBLE_EQ(skinAll, 0.1*0.064);
    EXPECT_DOUBLE_EQ(skinInUse, 0.1*0.01);
    ASSERT_EQ(xAll.size(), xInUse.size());
    for (std::size_t i = 0; i < xAll.size(); ++i)
    {
        EXPECT_EQ(xAll[i], xInUse[i]) << "particle " << i;
    }
    // the column has settled onto the floor: the contacts were there
    EXPECT_LT(xInUse[0][2], 0.005);
    demSystem sys(t, demSettings{});
    EXPECT_THROW(sys.setSizeDiameter(-1e-3), parameterError);
    EXPECT_THROW(sys.setSizeDiameter(std::nan("")), parameterError);
}

// A species listed but not in use (no particles, no injection: the cloud
// marks it) has no contacts to resolve: its pairs leave the time-step check,
// so 2 mm fines beside a bed of 10 mm beads do not set the beads' sub-steps.
TEST(DemStability, SubStepsFollowTheSpeciesInUse)
{
    demSpeciesTable t;
    speciesParams fines = glass(0.002);
    fines.name = "fines";
    t.addSpecies(glass(0.01));
    t.addSpecies(fines);
    t.addWallMaterial(steel());
    demSpeciesTable beadsOnly;
    beadsOnly.addSpecies(glass(0.01));
    beadsOnly.addWallMaterial(steel());
    t.build();
    beadsOnly.build();
    const double dtBeads = analyseStability(beadsOnly, contactModelType::hertzMindlin, 10).dtMax;
    const double dtAll = analyseStability(t, contactModelType::hertzMindlin, 10).dtMax;
    ASSERT_LT(dtAll, 0.5*dtBeads) << "the fines must be the stiffest pair for this test";
    const auto run = [](const demSpeciesTable& table, std::vector<bool> used, double dt,
                        int& nSub, std::vector<vec3>& x)
    {
        demSettings set;
        set.contactModel = "hertzMindlin";
        set.autoSubStep = true;
        demSystem sys(table, set);
        const bool finesLeftOut = used.size() == 2 && used[0] && !used[1];
        if (!used.empty()) sys.setSpeciesInUse(used);
        sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
        for (int k = 0; k < 6; ++k)
        {
            sys.addParticle(k + 1, 0, 0.005, vec3(1e-3*k, 0, 0.006 + 0.0105*k));
        }
        const stabilityReport& r = sys.initialise(dt);
        nSub = r.nSubSteps;
        for (const auto& e : r.entries)
        {
            if (finesLeftOut)
            {
                EXPECT_EQ(e.pair.find("fines"), std::string::npos)
                    << "pair " << e.pair << " of an unused species checked";
            }
        }
        for (int k = 0; k < 3000; ++k) sys.step();
        x = sys.particles().x;
    };
    // a step of 2.5 beads' limits: 3 sub-steps for the beads, more with the fines
    const double dt = 2.5*dtBeads;
    int nBeads = 0, nUsed = 0;
    std::vector<vec3> xBeads, xUsed;
    run(beadsOnly, {}, dt, nBeads, xBeads);
    run(t, {true, false}, dt, nUsed, xUsed);
    EXPECT_EQ(nBeads, 3);
    EXPECT_EQ(nUsed, nBeads);
    ASSERT_EQ(xBeads.size(), xUsed.size());
    for (std::size_t i = 0; i < xBeads.size(); ++i)
    {
        EXPECT_EQ(xBeads[i], xUsed[i]) << "particle " << i;
    }
    EXPECT_LT(xUsed[0][2], 0.006) << "the column fell onto the floor";
    // every species in use, or none marked: the fines count
    const int nFines = int(std::ceil(dt/dtAll*(1 - 1e-12)));
    for (const std::vector<bool>& used :
         {std::vector<bool>{true, true}, std::vector<bool>{false, false}})
    {
        int n = 0;
        std::vector<vec3> x;
        run(t, used, dt, n, x);
        EXPECT_EQ(n, nFines);
    }
    // without sub-steps: refused with the fines, accepted without them
    demSettings fixed;
    fixed.contactModel = "hertzMindlin";
    demSystem all(t, fixed), used(t, fixed);
    all.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    used.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    used.setSpeciesInUse({true, false});
    EXPECT_THROW(all.initialise(0.9*dtBeads), stabilityError);
    EXPECT_NO_THROW(used.initialise(0.9*dtBeads));
    EXPECT_THROW(used.setSpeciesInUse({true}), parameterError);
}

// A contact too soft for the impact: the centre would reach the wall (overlap
// = radius) and, a little later, leave the wall's candidates and the domain
// unseen. The step stops with the particle and the cure; an impact the
// spring holds passes and bounces.
TEST(DemStability, ParticleReachingAWallStopsTheRun)
{
    const demSpeciesTable t = linearTable(1e4, 1.0, 0.0);
    demSettings set;
    set.gravity = vec3::Zero();
    // glass, d = 0.01 m: m = 1.31e-3 kg; overlap at rest v sqrt(m/kn) = 0.36 mm
    // per m/s, the radius at 13.8 m/s
    const auto impact = [&](double speed, long& steps)
    {
        demSystem sys(t, set);
        sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
        sys.addParticle(makeParticleId(2, 7), 0, 0.01, vec3(0, 0, 0.0051), vec3(0, 0, -speed));
        sys.initialise(2e-6);
        for (steps = 0; steps < 2000; ++steps) sys.step();
        return sys.particles().v[0];
    };
    long steps = 0;
    const vec3 back = impact(5, steps);
    EXPECT_NEAR(back[2], 5, 1e-3*5) << "an elastic impact the spring holds bounces back";
    try
    {
        impact(30, steps);
        FAIL() << "a 30 m/s impact on kn = 1e4 N/m ran " << steps << " steps";
    }
    catch (const numericalError& e)
    {
        const std::string msg = e.what();
        EXPECT_EQ(e.particle(), makeParticleId(2, 7));
        EXPECT_LT(steps, 200) << "stopped within the contact, not after it";
        EXPECT_NE(msg.find("reached plane wall 0"), std::string::npos) << msg;
        EXPECT_NE(msg.find("origId 7"), std::string::npos) << msg;
        EXPECT_NE(msg.find("kn or E"), std::string::npos) << msg;
    }
}
