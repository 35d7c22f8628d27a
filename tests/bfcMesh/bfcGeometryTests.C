/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Unit tests of the geometry, grading, spline and TFI building blocks.
\*---------------------------------------------------------------------------*/

#include "bfcCurvedEdge.H"
#include "bfcSurface.H"
#include "bfcCubicSpline.H"
#include "bfcTransfinite.H"
#include "bfcTestDicts.H"
#include "mathematicalConstants.H"

#include <gtest/gtest.h>

using namespace Foam;

TEST(bfcCubicSpline, differentiatesCubicsExactly)
{
    const label n = 9;
    scalarList x(n), d(n);
    forAll(x, i)
    {
        const scalar t = i;
        x[i] = 2*t*t*t - 3*t*t + t - 5;
    }
    bfc::splineDerivative(x, d);
    forAll(d, i)
    {
        const scalar t = i;
        EXPECT_NEAR(d[i], 6*t*t - 6*t + 1, 1e-9) << "node " << i;
    }
}

TEST(bfcCubicSpline, fourthOrderOnSine)
{
    // the interior error of the spline slope falls ~16x per halving
    scalar err[2];
    for (label r = 0; r < 2; ++r)
    {
        const label n = 16*(r + 1) + 1;
        const scalar h = 1.0/(n - 1);
        scalarList x(n), d(n);
        forAll(x, i) x[i] = std::sin(2*i*h);
        bfc::splineDerivative(x, d);
        err[r] = 0;
        for (label i = n/4; i < 3*n/4; ++i)
        {
            err[r] = max(err[r], mag(d[i]/h - 2*std::cos(2*i*h)));
        }
    }
    EXPECT_GT(err[0]/err[1], 12);
}

TEST(bfcGrading, expansionRatioAndEnds)
{
    const scalarList s = bfc::gradedDistribution(10, 4);
    EXPECT_DOUBLE_EQ(s[0], 0);
    EXPECT_DOUBLE_EQ(s[10], 1);
    EXPECT_NEAR((s[10] - s[9])/(s[1] - s[0]), 4, 1e-10);
    const scalarList u = bfc::gradedDistribution(5, 1);
    EXPECT_NEAR(u[2], 0.4, 1e-14);
}

TEST(bfcCurvedEdge, arcLiesOnItsCircle)
{
    const pointField v({point(25, 0, 0), point(0, 25, 0)});
    const dictionary d = bfcTest::toDict
    (
        "type arc; vertices (0 1); point (17.67766953 17.67766953 0);"
    );
    autoPtr<bfc::curvedEdge> e = bfc::curvedEdge::New("a", v, d);
    for (label i = 0; i <= 10; ++i)
    {
        const point p = e->position(0.1*i);
        EXPECT_NEAR(mag(p), 25, 1e-7);
    }
    // uniform in angle
    const point q = e->position(1.0/3.0);
    EXPECT_NEAR(std::atan2(q.y(), q.x()), constant::mathematical::pi/6, 1e-8);
    // run from the other end
    EXPECT_NEAR(mag(e->position(1, 0.25) - e->position(0.75)), 0, 1e-12);
}

TEST(bfcCurvedEdge, splineThroughItsPoints)
{
    const pointField v({point(0, 0, 0), point(3, 0, 0)});
    const dictionary d = bfcTest::toDict
    (
        "type spline; vertices (0 1); points ((1 1 0) (2 1 0));"
    );
    autoPtr<bfc::curvedEdge> e = bfc::curvedEdge::New("s", v, d);
    EXPECT_NEAR(mag(e->position(0) - v[0]), 0, 1e-14);
    EXPECT_NEAR(mag(e->position(1) - v[1]), 0, 1e-14);
    // the knots are at their chord-length parameters
    const scalar l1 = std::sqrt(2.0), l = 2*std::sqrt(2.0) + 1;
    EXPECT_NEAR(mag(e->position(l1/l) - point(1, 1, 0)), 0, 1e-12);
    EXPECT_NEAR(mag(e->position((l1 + 1)/l) - point(2, 1, 0)), 0, 1e-12);
}

TEST(bfcSurface, projections)
{
    autoPtr<bfc::surface> c = bfc::surface::New
    (
        "c", bfcTest::toDict("type cylinder; point1 (0 0 0); point2 (0 0 1); radius 2;")
    );
    EXPECT_NEAR(mag(c->project(point(1, 1, 5)) - point(std::sqrt(2.0), std::sqrt(2.0), 5)), 0, 1e-12);
    EXPECT_FALSE(c->slide());

    autoPtr<bfc::surface> p = bfc::surface::New
    (
        "p", bfcTest::toDict("type plane; point (0 0 1); normal (0 0 2);")
    );
    EXPECT_NEAR(mag(p->project(point(1, 2, 3)) - point(1, 2, 1)), 0, 1e-14);
    EXPECT_NEAR(mag(p->mirror(point(1, 2, 3)) - point(1, 2, -1)), 0, 1e-14);
    EXPECT_TRUE(p->slide());
}

TEST(bfcTransfinite, boxWithGradingIsExact)
{
    const dictionary d = bfcTest::toDict
    (
        "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0) (0 0 3) (2 0 3) (2 1 3) (0 1 3));"
        "blocks { b { vertices (0 1 2 3 4 5 6 7); cells (4 3 5); grading (2 1 0.5); } }"
        "patches { all { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4)"
        " (3 7 6 2) (0 3 2 1) (4 5 6 7)); } }"
    );
    bfc::meshDescription desc(d);
    bfc::block& blk = desc.blocks()[0];
    bfc::transfinite(desc, 0, blk);
    const scalarList sx = bfc::gradedDistribution(4, 2);
    const scalarList sz = bfc::gradedDistribution(5, 0.5);
    for (label k = 0; k <= 5; ++k)
    for (label j = 0; j <= 3; ++j)
    for (label i = 0; i <= 4; ++i)
    {
        const point expected(2*sx[i], j/3.0, 3*sz[k]);
        EXPECT_NEAR(mag(blk.x(i, j, k) - expected), 0, 1e-12);
    }
}
