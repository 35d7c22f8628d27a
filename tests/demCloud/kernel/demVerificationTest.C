/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Analytic verification at dt = t_c/50 (the verification script sweeps
    dt and plots error against run time: docs/verification/).
\*---------------------------------------------------------------------------*/
#include "demVerificationCases.H"

#include <gtest/gtest.h>

using namespace Foam::dem;
using namespace Foam::dem::verification;


TEST(DemVerification, NormalImpactWallLinear)
{
    for (double e : {0.1, 0.5, 0.9, 1.0})
    {
        const auto r = normalImpactWall(contactModelType::linearSpringDashpot, e, 50);
        EXPECT_LT(r[0].error, 2e-3) << "e = " << e;   // restitution
        EXPECT_LT(r[1].error, 3e-3) << "e = " << e;   // contact duration
    }
}

TEST(DemVerification, NormalImpactPairLinear)
{
    for (double e : {0.1, 0.5, 0.9, 1.0})
    {
        const auto r = normalImpactPair(contactModelType::linearSpringDashpot, e, 50);
        EXPECT_LT(r[0].error, 2e-3) << "e = " << e;
        EXPECT_LT(r[1].error, 3e-3) << "e = " << e;
    }
}

TEST(DemVerification, NormalImpactHertzElastic)
{
    const auto r = normalImpactWall(contactModelType::hertzMindlin, 1.0, 50);
    EXPECT_LT(r[0].error, 1e-3);
    EXPECT_LT(r[1].error, 2e-3);      // vs 2.868 (m*^2/(R* E*^2 v))^(1/5)
    const auto p = normalImpactPair(contactModelType::hertzMindlin, 1.0, 50);
    EXPECT_LT(p[1].error, 2e-3);
}

TEST(DemVerification, ConvergesWithSecondOrder)
{
    const auto a = normalImpactWall(contactModelType::linearSpringDashpot, 0.5, 20);
    const auto b = normalImpactWall(contactModelType::linearSpringDashpot, 0.5, 40);
    EXPECT_GT(a[0].error/b[0].error, 3.0);   // ~4 for second order
}

TEST(DemVerification, ObliqueImpactStickingAndSliding)
{
    for (double ratio : {0.2, 0.5, 1.0})        // sticking: ratio <= 3.5 mu
    {
        const auto r = obliqueImpactWall(ratio, 0.5, 50);
        EXPECT_LT(r[0].error, 1e-3) << ratio;
        EXPECT_LT(r[1].error, 1e-3) << ratio;
    }
    for (double ratio : {1.0, 3.0, 10.0})       // sliding: ratio >= 7 mu
    {
        const auto r = obliqueImpactWall(ratio, 0.1, 50);
        EXPECT_LT(r[0].error, 1e-3) << ratio;
        EXPECT_LT(r[1].error, 1e-3) << ratio;
    }
}

TEST(DemVerification, RestingParticleAndColumnForceBalance)
{
    EXPECT_LT(restingColumn(1, 20)[0].error, 1e-6);
    EXPECT_LT(restingColumn(5, 20)[0].error, 1e-6);
}

TEST(DemVerification, FreeFallExact)
{
    EXPECT_LT(freeFall(10)[0].error, 1e-13);
}

TEST(DemVerification, InclineRollingAndSliding)
{
    const auto roll = incline(20, 0.5, 20);
    EXPECT_LT(roll[0].error, 1e-4);
    EXPECT_LT(roll[1].error, 1e-6);     // no slip
    const auto slide = incline(30, 0.05, 20);
    EXPECT_LT(slide[0].error, 1e-3);
    EXPECT_LT(slide[1].error, 1e-3);
}
