/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The contact-law benchmark set (docs/verification/contactLaws.md): friction
    in sliding and spinning impacts, the normal force's attractive tail,
    damped Hertz restitution, rolling resistance, the dashpot stability
    limit, per-contact records, rolling springs across a restart.
\*---------------------------------------------------------------------------*/
#include "demContactLawCases.H"
#include "demTestScenes.H"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

using namespace demTest;
using namespace Foam::dem::verification;

namespace
{
const auto lin = contactModelType::linearSpringDashpot;
const auto hz = contactModelType::hertzMindlin;
} // namespace

TEST(DemContactLaws, FrictionOpposesTheSlipAtEveryStepOfSlidingAndSpinningImpacts)
{
    for (const auto m : {lin, hz})
    {
        for (const double e : {0.25, 0.5, 0.9})
        {
            for (const double spin : {0.0, 3.0, -2.0})
            {
                const auto r = slidingImpact(m, e, 0.3, spin, false, 20);
                const std::string at = contactModelName(m) + " e " + std::to_string(e)
                    + " spin " + std::to_string(spin);
                EXPECT_EQ(r[3].measured, 0.0) << at << ": steps with friction along the slip";
                EXPECT_LT(r[2].measured, -0.999) << at;
                // sliding throughout: the friction impulse is mu times the repulsive one
                EXPECT_NEAR(r[0].measured, 0.3, 1e-9) << at;
            }
        }
    }
}

TEST(DemContactLaws, UnequalSpheresSlideWithFrictionAgainstTheSlipAndConserveMomentum)
{
    for (const auto m : {lin, hz})
    {
        for (const double e : {0.25, 0.5})
        {
            const auto r = unequalSpheresImpact(m, e, 0.3, 20);
            const std::string at = contactModelName(m) + " e " + std::to_string(e);
            EXPECT_EQ(r[2].measured, 0.0) << at;
            EXPECT_LT(r[1].measured, -0.999) << at;
            EXPECT_NEAR(r[0].measured, 0.3, 1e-9) << at;
            EXPECT_LT(r[3].measured, 1e-12) << at;
            // the lever arm is the radius, not r - delta/2: L changes by about
            // delta/(r1 + r2) of the friction's moment (docs/dem-kernel.md)
            EXPECT_LT(r[4].measured, 2e-3) << at;
        }
    }
}

TEST(DemContactLaws, ClippedNormalForceGivesAnImpulseRatioOfMu)
{
    for (const auto m : {lin, hz})
    {
        for (const double e : {0.25, 0.5})
        {
            const auto c = slidingImpact(m, e, 0.3, 0, true, 20);
            EXPECT_NEAR(c[1].measured, 0.3, 1e-9) << contactModelName(m) << " e " << e;
            // without the clip the attractive tail lowers the net normal
            // impulse (friction stops there: the ratio stays below the old +18 %)
            const auto u = slidingImpact(m, e, 0.3, 0, false, 20);
            EXPECT_GT(u[1].measured, 0.3);
            EXPECT_LT(u[1].measured, 0.3*1.12);
        }
    }
}

TEST(DemContactLaws, ClippingRaisesTheRestitutionAndAllowsCriticalDamping)
{
    for (const double e : {0.3, 0.6})
    {
        const auto c = dampedRestitution(lin, e, 50, true);
        const auto u = dampedRestitution(lin, e, 50, false);
        EXPECT_NEAR(u[0].measured, e, 0.02*e);
        EXPECT_GT(c[0].measured, u[0].measured + 0.02);
    }
    // e = 0 (critical damping) with the clip: the sphere leaves slowly
    const auto z = dampedRestitution(lin, 0.0, 50, true);
    EXPECT_GE(z[0].measured, 0.0);
    EXPECT_LT(z[0].measured, 0.2);
}

TEST(DemContactLaws, DampedHertzRestitutionConvergesToTheModelsValue)
{
    for (const double e : {0.1, 0.3, 0.5, 0.7, 0.9})
    {
        const auto coarse = dampedRestitution(hz, e, 10);
        const auto fine = dampedRestitution(hz, e, 50);
        EXPECT_LT(fine[0].error, 1e-2) << "e " << e;
        EXPECT_LT(fine[0].error, coarse[0].error) << "e " << e;
        // Tsuji's damping from e reproduces e closely
        EXPECT_LT(fine[1].error, 1e-3) << "e " << e;
    }
}

TEST(DemContactLaws, SphereRollsToRestAtTheAnalyticDistanceAndTime)
{
    for (const auto rm : {rollingModelType::constantTorque, rollingModelType::epsd})
    {
        for (const double muR : {0.05, 0.2})
        {
            const auto r = rollingToRest(rm, muR, 10);
            EXPECT_LT(r[0].error, 1e-3) << rollingModelName(rm) << " muR " << muR;
            EXPECT_LT(r[1].error, 2e-3) << rollingModelName(rm) << " muR " << muR;
        }
    }
    // without a model the sphere rolls on
    const auto none = rollingToRest(rollingModelType::none, 0.1, 10);
    EXPECT_GT(none[0].measured, 1.4*none[0].analytic);
}

TEST(DemContactLaws, InclineRollsAboveTheLimitAndHoldsBelowIt)
{
    for (const auto rm : {rollingModelType::constantTorque, rollingModelType::epsd})
    {
        const auto r = rollingIncline(rm, 20, 0.1, 20);
        EXPECT_LT(r[0].error, 2e-3) << rollingModelName(rm);
    }
    // tan(5 deg) = 0.087 < 0.15: the elastic-plastic spring holds the sphere
    const auto s = rollingIncline(rollingModelType::epsd, 5, 0.15, 20);
    EXPECT_LT(s[0].measured, 1e-4);
    // the constant torque creeps at a speed of order g dt (documented)
    const auto c = rollingIncline(rollingModelType::constantTorque, 5, 0.15, 20);
    EXPECT_LT(c[0].measured, 5e-3);
}

TEST(DemContactLaws, DashpotStabilityLimitOfTheTangentialMode)
{
    // undamped single contact: w dt < 2
    EXPECT_NEAR(dashpotStabilityLimit(4.0, 1.0, 0.0, 1), 1.0, 1e-15);
    // C contacts at once: sqrt(C) times the frequency
    EXPECT_NEAR(dashpotStabilityLimit(4.0, 1.0, 0.0, 4), 0.5, 1e-15);
    // damping lowers it: 2 (sqrt(1 + z^2) - z)/w
    const double z = 0.7, w = 3.0;
    EXPECT_NEAR(dashpotStabilityLimit(w*w, 1.0, 2*z*w, 1), 2*(std::sqrt(1 + z*z) - z)/w, 1e-14);

    // e = 0: the tangential mode (2/7 m*, eta_t) limits the step
    speciesParams s = glass();
    s.restitution = 0.0;
    s.kn = 1e4;
    demSpeciesTable t;
    t.addSpecies(s);
    demSettings set;
    demSystem sys(t, set);
    sys.addParticle(1, 0, 0.01, vec3::Zero());
    const auto& rep = sys.initialise(1e-7);
    EXPECT_EQ(rep.stabModeMin, "tangential");
    EXPECT_LT(rep.dtMax, rep.tcMin/rep.ratio);
    EXPECT_NE(rep.summary().find("tangential"), std::string::npos);
    demSystem sys2(t, set);
    sys2.addParticle(1, 0, 0.01, vec3::Zero());
    try
    {
        sys2.initialise(1.5*rep.dtMax);
        FAIL() << "no stabilityError";
    }
    catch (const stabilityError& e)
    {
        EXPECT_NE(std::string(e.what()).find("tangential dashpot"), std::string::npos) << e.what();
    }
}

TEST(DemContactLaws, PackedBedWithLowRestitutionComesToRestAtTheAllowedStep)
{
    // 864 spheres (d 2 mm +- 10 %), e = 0.3, mu = 0.3, in a box; with the old
    // cap (dashpot folded into the spring) the bed kept 2.7e-8 J (1.5e-4 m g d per sphere) at t_c/10; now 1.2e-6
    speciesParams s;
    s.name = "g";
    s.diameter = 2e-3;
    s.diameterMin = 1.8e-3;
    s.diameterMax = 2.2e-3;
    s.density = 2500;
    s.youngsModulus = 1e7;
    s.restitution = 0.3;
    s.friction = 0.3;
    s.kn = 1e3;
    wallMaterial w;
    w.name = "box";
    w.rigid = true;
    w.restitution = 0.3;
    w.friction = 0.3;
    w.kn = 1e3;
    demSpeciesTable t;
    t.addSpecies(s);
    t.addWallMaterial(w);
    demSettings set;
    demSystem sys(t, set);
    const double L = 0.03;
    sys.walls().addPlane(vec3(0, 0, 0), vec3(0, 0, 1), 0);
    sys.walls().addPlane(vec3(0, 0, 0), vec3(1, 0, 0), 0);
    sys.walls().addPlane(vec3(L, 0, 0), vec3(-1, 0, 0), 0);
    sys.walls().addPlane(vec3(0, 0, 0), vec3(0, 1, 0), 0);
    sys.walls().addPlane(vec3(0, L, 0), vec3(0, -1, 0), 0);
    rng r;
    int id = 0;
    const double h = 2.4e-3;
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 12; ++j)
            for (int i = 0; i < 12; ++i)
                sys.addParticle(id++, 0, 1.8e-3 + 0.4e-3*r(),
                    vec3(1.3e-3 + i*h + 0.2e-3*r(), 1.3e-3 + j*h + 0.2e-3*r(), 1.3e-3 + k*h),
                    vec3(0.05*(r() - 0.5), 0, 0));
    // the step the check allows (its own report, no sub-steps)
    demSystem probe(t, set);
    probe.addParticle(0, 0, 2e-3, vec3(0.01, 0.01, 0.01));
    const double dt = probe.initialise(1e-9).dtMax;
    sys.initialise(dt);
    const long n = long(1.0/dt);
    for (long k = 0; k < n; ++k) sys.step();
    const double mgd = 2500*pi*8e-9/6*9.81*2e-3;
    // the figure of docs/verification/contactLaws.md
    std::printf("packed bed after 1 s at dt = %.4g s: kinetic energy %.3e J (%.2e m g d per sphere)\n",
        dt, sys.kineticEnergy(), sys.kineticEnergy()/(double(id)*mgd));
    EXPECT_LT(sys.kineticEnergy()/(double(id)*mgd), 1e-5);
}

TEST(DemContactLaws, ContactRecordsMatchTheForces)
{
    speciesParams s = glass();
    s.kn = 1e4;
    demSpeciesTable t;
    t.addSpecies(s);
    t.addWallMaterial(steel());
    demSettings set;
    demSystem sys(t, set);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    sys.addParticle(makeParticleId(0, 7), 0, 0.01, vec3(0, 0, 0.00499));
    sys.addParticle(makeParticleId(0, 8), 0, 0.01, vec3(0, 0, 0.01498));
    sys.addParticle(makeParticleId(0, 9), 0, 0.01, vec3(0.05, 0, 0.00499));
    sys.initialise(1e-5);
    sys.setContactRecording(true);
    sys.step();
    const auto& rec = sys.contactRecords();
    ASSERT_EQ(rec.size(), sys.nContacts() + sys.nWallContacts());
    ASSERT_EQ(rec.size(), 3u);
    for (const contactRecord& c : rec)
    {
        EXPECT_GT(c.overlap, 0.0);
        const double kn = sys.species().pair(0, 0).kn;
        EXPECT_NEAR(c.Fn, kn*c.overlap, 0.05*kn*c.overlap);
        EXPECT_FALSE(c.slip);
    }
    EXPECT_EQ(rec[0].kind, 0);
    EXPECT_EQ(rec[0].a, makeParticleId(0, 7));
    EXPECT_EQ(rec[0].b, makeParticleId(0, 8));
    // limited to chosen particles
    sys.setContactRecording(true, {makeParticleId(0, 9)});
    sys.step();
    ASSERT_EQ(sys.contactRecords().size(), 1u);
    EXPECT_EQ(sys.contactRecords()[0].kind, 1);
    sys.setContactRecording(false);
    sys.step();
    EXPECT_TRUE(sys.contactRecords().empty());
}

TEST(DemContactLaws, RollingSpringsTravelWithTheHistoryBitForBit)
{
    // a sphere held on an incline by its EPSD spring, and a pair on top of it;
    // a copy built from the particles and their history records continues
    // exactly as the original (what migration and restart rely on)
    speciesParams s = glass();
    s.kn = 1e4;
    s.restitution = 0.3;
    s.rollingFriction = 0.3;
    wallMaterial w = steel();
    w.restitution = 0.3;
    w.rollingFriction = 0.3;
    demSpeciesTable t;
    contactOptions o;
    o.rolling = rollingModelType::epsd;
    t.setContactOptions(o);
    t.addSpecies(s);
    t.addWallMaterial(w);
    demSettings set;
    set.gravity = vec3(1.5, 0, -9.7);
    auto make = [&]()
    {
        auto sys = std::make_unique<demSystem>(t, set);
        sys->walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
        return sys;
    };
    auto a = make();
    a->addParticle(1, 0, 0.01, vec3(0, 0, 0.00499));
    a->addParticle(2, 0, 0.01, vec3(0.001, 0, 0.01493));
    a->initialise(1e-5);
    for (int k = 0; k < 3000; ++k) a->step();
    std::vector<std::vector<historyRecord>> hist;
    a->historyByParticle(hist);
    bool rolling = false;
    for (const auto& h : hist)
        for (const auto& rec : h) rolling = rolling || rec.kind >= historyRecord::rollingKind;
    EXPECT_TRUE(rolling);
    auto b = make();
    const auto& P = a->particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const std::size_t k = b->addParticle(P.id[i], 0, 2*P.radius[i], P.x[i], P.v[i], P.omega[i]);
        b->particles().f[k] = P.f[i];
        b->particles().torque[k] = P.torque[i];
        b->importHistory(P.id[i], hist[i]);
    }
    b->initialise(1e-5, true);
    for (int k = 0; k < 3000; ++k)
    {
        a->step();
        b->step();
    }
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        EXPECT_EQ(a->particles().x[i], b->particles().x[i]);
        EXPECT_EQ(a->particles().omega[i], b->particles().omega[i]);
    }
}

TEST(DemKernelLong, HeapAngleRisesWithRollingFriction)
{
    const double a0 = heapAngle(0.0)[0].measured;
    const double a2 = heapAngle(0.2)[0].measured;
    const double a5 = heapAngle(0.5)[0].measured;
    EXPECT_GT(a2, a0 + 5);
    EXPECT_GT(a5, a2 + 5);
}
