// The statistics of demMixingAnalysis on synthetic counts: Lacey's index is 0
// for pure sampling cells and about 1 for a random mixture; the axial
// segregation index is 1 for pure axial bins; the cylindrical frame and the
// percentile bisection; the end-zone expectation of uniform centres, the
// cross-section angle and the spectrum of a bed-surface profile.
#include "demMixingStatistics.H"
#include "Random.H"

#include <gtest/gtest.h>

using namespace Foam;
using namespace Foam::demAnalysis;

TEST(demMixingStatistics, pureCellsGiveLaceyZeroAndSegregationOne)
{
    // 6 cells of 2 species, each cell one species only, unequal sizes
    scalarField counts(12, 0);
    const scalar n[6] = {10, 20, 7, 13, 30, 5};
    for (label c = 0; c < 6; ++c) counts[2*c + (c < 3 ? 0 : 1)] = n[c];

    const indexResult l = laceyIndex(counts, 2, 0, 5);
    EXPECT_EQ(l.nCells, 6);
    EXPECT_NEAR(l.value, 0, 1e-12);
    EXPECT_NEAR(l.p, 37.0/85.0, 1e-14);
    EXPECT_NEAR(segregationIndex(counts, 2, 1, 5).value, 1, 1e-12);

    // A cell below the minimum count is left out
    EXPECT_EQ(laceyIndex(counts, 2, 0, 8).nCells, 4);
}


TEST(demMixingStatistics, randomMixtureGivesLaceyNearOne)
{
    Random rnd(12345);
    const label nCells = 400, perCell = 25;
    scalarField counts(2*nCells, 0);
    for (label c = 0; c < nCells; ++c)
    {
        for (label i = 0; i < perCell; ++i)
        {
            counts[2*c + (rnd.sample01<scalar>() < 0.3 ? 1 : 0)] += 1;
        }
    }
    const indexResult l = laceyIndex(counts, 2, 1, 10);
    EXPECT_NEAR(l.SR2, l.S02/perCell, 1e-14);
    // the variance estimate's relative error is about sqrt(2/nCells) = 7 %
    EXPECT_NEAR(l.value, 1, 0.03);
    EXPECT_LT(segregationIndex(counts, 2, 1, 10).value, 0.35);
}


TEST(demMixingStatistics, undefinedIndexIsNaN)
{
    scalarField counts(4, 0);
    counts[0] = 10; counts[2] = 10;     // species 1 absent
    EXPECT_TRUE(std::isnan(laceyIndex(counts, 2, 1, 1).value));
    scalarField one(2, 0);
    one[0] = 4; one[1] = 6;             // a single cell
    EXPECT_TRUE(std::isnan(laceyIndex(one, 2, 0, 1).value));
}


TEST(demMixingStatistics, axisFrameAndBins)
{
    axisFrame f;
    f.origin = vector(1, 2, 3);
    f.setAxis(vector(0, 0, 2));
    f.length = 10;
    f.radius = 2;
    const vector x(1 + 1, 2 + 1, 3 + 4);
    EXPECT_DOUBLE_EQ(f.axial(x), 4);
    EXPECT_DOUBLE_EQ(f.radial(x), std::sqrt(2.0));
    EXPECT_NEAR(f.azimuth(x), constant::mathematical::pi/4, 1e-14);
    EXPECT_NEAR(mag((f.e1 ^ f.e2) - f.axis), 0, 1e-14);

    EXPECT_EQ(binIndex(0, 0, 10, 5), 0);
    EXPECT_EQ(binIndex(10, 0, 10, 5), 4);
    EXPECT_EQ(binIndex(10.0001, 0, 10, 5), -1);
    EXPECT_EQ(binIndex(-1e-12, 0, 10, 5), -1);
    // equal-area rings: boundaries at R sqrt(j/n)
    EXPECT_EQ(equalAreaRing(2*std::sqrt(0.5) - 1e-9, 2, 2), 0);
    EXPECT_EQ(equalAreaRing(2*std::sqrt(0.5) + 1e-9, 2, 2), 1);
}


TEST(demMixingStatistics, percentileBisection)
{
    const List<scalar> h({0.1, 0.5, 0.2, 0.9, 0.3, 0.7, 0.4, 0.8, 0.6, 1.0});
    auto below = [&](scalar t)
    {
        scalar c = 0;
        for (const scalar x : h) if (x <= t) c += 1;
        return c;
    };
    // 80 %: the height below which 8 of the 10 values lie is 0.8
    EXPECT_NEAR(bisectPercentile(below, 0, 1, 0.8, 10, 1e-12), 0.8, 1e-11);
    EXPECT_NEAR(bisectPercentile(below, 0, 1, 1.0, 10, 1e-12), 1.0, 1e-11);
}


TEST(demMixingStatistics, endZonesOfUniformCentres)
{
    // centres of d = 2 reach [1, 99] of L = 100: zones of width 10 hold 9 + 9 of 98
    EXPECT_NEAR(uniformEndFraction(10, 2, 100), 18.0/98.0, 1e-14);
    // a zone narrower than the radius cannot hold a centre
    EXPECT_EQ(uniformEndFraction(0.5, 2, 100), 0);
    // half-length zones hold everything
    EXPECT_NEAR(uniformEndFraction(50, 2, 100), 1, 1e-14);
    EXPECT_TRUE(std::isnan(uniformEndFraction(10, 100, 100)));

    // sampled: the fraction of uniform centres in the zones matches
    Random rnd(7);
    const label n = 200000;
    label in = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar s = 1 + 98*rnd.sample01<scalar>();
        if (inEndZone(s, 10, 100)) ++in;
    }
    EXPECT_NEAR(scalar(in)/n, 18.0/98.0, 4*std::sqrt(0.18*0.82/n));
    EXPECT_TRUE(inEndZone(0, 10, 100));
    EXPECT_TRUE(inEndZone(100, 10, 100));
    EXPECT_FALSE(inEndZone(50, 10, 100));
    EXPECT_FALSE(inEndZone(-1, 10, 100));
}


TEST(demMixingStatistics, crossSectionAngleFromTheBottomTowardTheRisingWall)
{
    axisFrame f;
    f.origin = vector(1, 1, 0);
    f.setAxis(vector(0, 0, 1));
    const vector up(0, 2, 0.5), rising(3, 0, 0);   // parts along the axis are dropped
    const scalar pi = constant::mathematical::pi;
    EXPECT_NEAR(bedAngle(f, vector(1, 0, 7), up, rising), 0, 1e-14);
    EXPECT_NEAR(bedAngle(f, vector(2, 1, 7), up, rising), pi/2, 1e-14);
    EXPECT_NEAR(bedAngle(f, vector(0, 1, 7), up, rising), -pi/2, 1e-14);
    EXPECT_NEAR(bedAngle(f, vector(1 + 0.5, 1 - std::sqrt(3.0)/2, 0), up, rising), pi/6, 1e-14);
    EXPECT_NEAR(std::abs(bedAngle(f, vector(1, 2, 7), up, rising)), pi, 1e-14);
    // the other rising side mirrors the angle
    EXPECT_NEAR(bedAngle(f, vector(2, 1, 7), up, -rising), -pi/2, 1e-14);
}


TEST(demMixingStatistics, surfaceSpectrumOfKnownProfiles)
{
    const label N = 18;
    const scalar twoPi = constant::mathematical::twoPi;
    scalarField h(N);
    for (label j = 0; j < N; ++j)
    {
        h[j] = 3 + 0.5*std::cos(twoPi*2*j/N + 0.3) + 0.1*std::sin(twoPi*5*j/N)
          + 0.2*(j % 2 ? -1 : 1);
    }
    const scalarField a = profileSpectrum(h);
    ASSERT_EQ(a.size(), N/2 + 1);
    for (label m = 0; m <= N/2; ++m)
    {
        const scalar expected = m == 0 ? 3 : m == 2 ? 0.5 : m == 5 ? 0.1 : m == 9 ? 0.2 : 0;
        EXPECT_NEAR(a[m], expected, 1e-12) << "mode " << m;
    }
    // odd length: no Nyquist mode
    scalarField g(7);
    for (label j = 0; j < 7; ++j) g[j] = std::cos(twoPi*3*j/7);
    const scalarField b = profileSpectrum(g);
    ASSERT_EQ(b.size(), 4);
    EXPECT_NEAR(b[3], 1, 1e-12);
    EXPECT_NEAR(b[1], 0, 1e-12);
}
