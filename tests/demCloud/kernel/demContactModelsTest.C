/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Per-pair contact laws: normal force, Coulomb truncation consistent with
    the spring, history rotation into the tangent plane, Hertz force.
\*---------------------------------------------------------------------------*/
#include "demTestScenes.H"

#include <gtest/gtest.h>
#include <cmath>

using namespace demTest;

namespace
{
pairParams linearPair(double e, double mu, double kn = 1e4)
{
    speciesParams s = glass();
    s.restitution = e;
    s.friction = mu;
    s.kn = kn;
    demSpeciesTable t;
    t.addSpecies(s);
    t.build();
    return t.pair(0, 0);
}
} // namespace

TEST(DemContact, LinearNormalForce)
{
    const pairParams p = linearPair(0.5, 0.3);
    const vec3 n(0, 0, 1);
    const vec3 vrel(0, 0, -0.2);
    vec3 hist = vec3::Zero();
    const double m = 1e-3;
    const contactForce c = linearSpringDashpot::evaluate(p, 1e-4, n, vrel, vrel, m, 0.0025, 1e-6, hist);
    const double eta = 2*p.beta*std::sqrt(m*p.kn);
    EXPECT_NEAR(c.F[2], p.kn*1e-4 + eta*0.2, 1e-12);
    EXPECT_EQ(c.Ft.norm(), 0.0);
    EXPECT_EQ(c.F[0], 0.0);
}

TEST(DemContact, CoulombTruncatesTheSpringAlone)
{
    const pairParams p = linearPair(0.5, 0.3);
    const vec3 n(0, 0, 1);
    const vec3 vrel(0.5, 0.2, -0.01);
    vec3 hist(1e-3, 0, 0);      // large stored displacement: sliding
    const double m = 1e-3, dt = 1e-6;
    const contactForce c = linearSpringDashpot::evaluate(p, 1e-4, n, vrel, vrel, m, 0.0025, dt, hist);
    EXPECT_TRUE(c.slip);
    EXPECT_NEAR(c.Ft.norm(), p.mu*c.Fn, 1e-12);
    EXPECT_NEAR(c.Ft.dot(n), 0.0, 1e-15);
    // the truncated spring alone is the friction force (no dashpot stored)
    EXPECT_LT((-p.kt*hist - c.Ft).norm(), 1e-12*c.Ft.norm());
    // sticking below the limit: pure spring-dashpot
    vec3 h2(1e-8, 0, 0);
    const vec3 vz(0, 0, -0.01);
    const contactForce c2 = linearSpringDashpot::evaluate(p, 1e-4, n, vz, vz, m, 0.0025, dt, h2);
    EXPECT_FALSE(c2.slip);
    EXPECT_NEAR(c2.Ft[0], -p.kt*1e-8, 1e-15);
}

TEST(DemContact, FrictionNeverAlongTheSlipWhenTheDashpotExceedsTheLimit)
{
    // the defect of the old cap: a fast slip early in a Hertz contact, where
    // the dashpot alone exceeds mu Fn; the spring then stiffens (sqrt(delta))
    speciesParams s = glass();
    s.restitution = 0.3;
    s.friction = 0.1;
    demSpeciesTable t;
    t.addSpecies(s);
    t.build();
    const pairParams& p = t.pair(0, 0);
    const vec3 n(0, 0, 1);
    const vec3 v(2.0, 0, -0.5);      // slip along +x, approaching
    vec3 hist = vec3::Zero();
    const double m = 1e-3, R = 0.0025, dt = 1e-7;
    for (int k = 1; k <= 200; ++k)
    {
        const double delta = 0.5*k*dt;
        const contactForce c = hertzMindlin::evaluate(p, delta, n, v, v, m, R, dt, hist);
        EXPECT_LE(c.Ft.dot(v), 0.0) << "step " << k;
        EXPECT_LE(c.Ft.norm(), p.mu*std::max(c.Fn, 0.0)*(1 + 1e-12)) << "step " << k;
    }
}

TEST(DemContact, CoulombCapUsesTheRepulsiveNormalForceOnly)
{
    // separating fast: the dashpot makes Fn attractive, and no friction may act
    const pairParams p = linearPair(0.2, 0.5);
    const vec3 n(0, 0, 1);
    const vec3 v(0.3, 0, 2.0);
    vec3 hist = vec3::Zero();
    const contactForce c = linearSpringDashpot::evaluate(p, 1e-6, n, v, v, 1e-3, 0.0025, 1e-6, hist);
    EXPECT_LT(c.Fn, 0.0);
    EXPECT_EQ(c.Ft.norm(), 0.0);
    EXPECT_EQ(hist.norm(), 0.0);
    // with the clip the normal force itself is zero
    speciesParams s = glass();
    s.restitution = 0.2;
    s.friction = 0.5;
    s.kn = 1e4;
    demSpeciesTable t;
    contactOptions o;
    o.clipNormalForce = true;
    t.setContactOptions(o);
    t.addSpecies(s);
    t.build();
    vec3 h2 = vec3::Zero();
    const contactForce c2 = linearSpringDashpot::evaluate(t.pair(0, 0), 1e-6, n, v, v, 1e-3, 0.0025, 1e-6, h2);
    EXPECT_EQ(c2.Fn, 0.0);
    EXPECT_EQ(c2.F.norm(), 0.0);
}

TEST(DemContact, HistoryRotatedIntoTangentPlane)
{
    const pairParams p = linearPair(1.0, 10.0);
    const double a = 0.1;
    const vec3 n(std::sin(a), 0, std::cos(a));   // tilted normal
    vec3 hist(1e-6, 0, 0);                       // from the old plane z = const
    const vec3 zero = vec3::Zero();
    const contactForce c = linearSpringDashpot::evaluate(p, 1e-4, n, zero, zero, 1e-3, 0.0025, 1e-6, hist);
    EXPECT_NEAR(hist.dot(n), 0.0, 1e-20);
    EXPECT_NEAR(hist.norm(), 1e-6, 1e-18);
    EXPECT_NEAR(c.Ft.norm(), p.kt*1e-6, 1e-12);
}

TEST(DemContact, HertzElasticForce)
{
    speciesParams s = glass();
    s.restitution = 1.0;
    demSpeciesTable t;
    t.addSpecies(s);
    t.build();
    const pairParams& p = t.pair(0, 0);
    const vec3 n(1, 0, 0);
    vec3 hist = vec3::Zero();
    const vec3 v(-0.1, 0, 0);
    const double d = 2e-5, R = 0.0025;
    const contactForce c = hertzMindlin::evaluate(p, d, n, v, v, 1e-3, R, 1e-6, hist);
    EXPECT_NEAR(c.F[0], 4.0/3.0*p.Estar*std::sqrt(R)*std::pow(d, 1.5), 1e-12);
    EXPECT_NEAR(c.kn, 2*p.Estar*std::sqrt(R*d), 1e-12);
}

TEST(DemContact, DispatchSelectsModel)
{
    std::string seen;
    dispatchContactModel(contactModelType::hertzMindlin, [&](auto m)
    {
        seen = decltype(m)::typeName;
    });
    EXPECT_EQ(seen, "hertzMindlin");
    EXPECT_EQ(contactModelNames().size(), 2u);
}
