// The statistics of demMixingAnalysis on synthetic counts: Lacey's index is 0
// for pure sampling cells and about 1 for a random mixture; the axial
// segregation index is 1 for pure axial bins; the cylindrical frame and the
// percentile bisection.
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
