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
    vec3 hist = vec3::Zero(), Ft;
    const double m = 1e-3;
    const vec3 F = linearSpringDashpot::evaluate(p, 1e-4, n, vrel, vrel, m, 0.0025, 1e-6, hist, Ft);
    const double eta = 2*p.beta*std::sqrt(m*p.kn);
    EXPECT_NEAR(F[2], p.kn*1e-4 + eta*0.2, 1e-12);
    EXPECT_EQ(Ft.norm(), 0.0);
    EXPECT_EQ(F[0], 0.0);
}

TEST(DemContact, CoulombTruncationConsistentWithSpring)
{
    const pairParams p = linearPair(0.5, 0.3);
    const vec3 n(0, 0, 1);
    const vec3 vrel(0.5, 0.2, -0.01);
    vec3 hist(1e-3, 0, 0), Ft;      // large stored displacement: sliding
    const double m = 1e-3, dt = 1e-6;
    const vec3 F = linearSpringDashpot::evaluate(p, 1e-4, n, vrel, vrel, m, 0.0025, dt, hist, Ft);
    const double Fn = F.dot(n);
    EXPECT_NEAR(Ft.norm(), p.mu*std::abs(Fn), 1e-12);
    EXPECT_NEAR(Ft.dot(n), 0.0, 1e-15);
    // Eq. 7 with the truncated spring reproduces the friction force
    const vec3 vt = vrel - vrel.dot(n)*n;
    const vec3 eq7 = -p.kt*hist - p.etaTFactor*std::sqrt(m)*vt;
    EXPECT_LT((eq7 - Ft).norm(), 1e-12*Ft.norm());
    // sticking below the limit: pure spring-dashpot
    vec3 h2(1e-8, 0, 0), Ft2;
    const vec3 vz(0, 0, -0.01);
    linearSpringDashpot::evaluate(p, 1e-4, n, vz, vz, m, 0.0025, dt, h2, Ft2);
    EXPECT_NEAR(Ft2[0], -p.kt*1e-8, 1e-15);
}

TEST(DemContact, HistoryRotatedIntoTangentPlane)
{
    const pairParams p = linearPair(1.0, 10.0);
    const double a = 0.1;
    const vec3 n(std::sin(a), 0, std::cos(a));   // tilted normal
    vec3 hist(1e-6, 0, 0), Ft;                   // from the old plane z = const
    const vec3 zero = vec3::Zero();
    linearSpringDashpot::evaluate(p, 1e-4, n, zero, zero, 1e-3, 0.0025, 1e-6, hist, Ft);
    EXPECT_NEAR(hist.dot(n), 0.0, 1e-20);
    EXPECT_NEAR(hist.norm(), 1e-6, 1e-18);
    EXPECT_NEAR(Ft.norm(), p.kt*1e-6, 1e-12);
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
    vec3 hist = vec3::Zero(), Ft;
    const vec3 v(-0.1, 0, 0);
    const double d = 2e-5, R = 0.0025;
    const vec3 F = hertzMindlin::evaluate(p, d, n, v, v, 1e-3, R, 1e-6, hist, Ft);
    EXPECT_NEAR(F[0], 4.0/3.0*p.Estar*std::sqrt(R)*std::pow(d, 1.5), 1e-12);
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
