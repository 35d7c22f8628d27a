// demMixingAnalysis on synthetic clouds in the demAnalysisBox fixture
// (50 x 50 x 90 mm, axis z, grid sampling 2 x 2 x 6, 6 axial bins):
//   time 0: N3 in z < L/2, A3 above (stratified): Lacey 0, segregation
//           index 1, axial centre-of-mass offsets -1/4 and +1/4;
//   time 1: a random mixture: Lacey close to 1, small segregation index;
//   time 2: a layered bed (A3 on top, up = +y): exact top-layer height and
//           shares, mean heights, surface heights;
// histograms sum to the species counts; decomposed on 4 processors the
// utility writes the same numbers; bad dictionaries are refused by name;
// a crafted cloud with known end-zone shares, cross-section angles and a
// cosine bed surface (endZones, crossSection, bedform).
#include "demPostTestSupport.H"
#include "demCloudIO.H"
#include "Random.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <cmath>

using namespace Foam;

namespace
{

const scalar L = 0.09;
const scalar dN3 = 3.3e-3, dA3 = 3.3e-3;

struct analysisCase
{
    std::unique_ptr<demTest::foamCase> c;
    std::vector<double> bedY[2], bedZ[2];   // time-2 positions per species

    analysisCase()
    :
        c(new demTest::foamCase("demAnalysisBox"))
    {
        if (c->run("blockMesh") != 0) ADD_FAILURE() << "blockMesh failed in " << c->dir();
        fvMesh& mesh = c->mesh();
        Time& runTime = c->runTime();
        Random rnd(2021);
        auto inBox = [&](scalar lo, scalar hi) { return lo + (hi - lo)*rnd.sample01<scalar>(); };

        // time 0: segregated along the axis
        demParticleColumns seg;
        for (label i = 0; i < 150; ++i)
        {
            const scalar z = (i + 0.5)/150*L/2;
            seg.append(vector(inBox(2e-3, 48e-3), inBox(2e-3, 48e-3), z), vector(0, 0, 0.1),
                       Zero, dN3, 0, 0, i);
            seg.append(vector(inBox(2e-3, 48e-3), inBox(2e-3, 48e-3), L/2 + z), vector(0, 0, -0.1),
                       Zero, dA3, 1, 0, 150 + i);
        }
        writeDemCloud(mesh, "demCloud", seg);

        // time 1: random mixture
        runTime.setTime(scalar(1), 1);
        demParticleColumns mix;
        for (label i = 0; i < 300; ++i)
        {
            const label k = rnd.sample01<scalar>() < 0.5 ? 0 : 1;
            mix.append(vector(inBox(1e-3, 49e-3), inBox(1e-3, 49e-3), inBox(1e-3, 89e-3)),
                       Zero, Zero, k ? dA3 : dN3, k, 0, i);
        }
        writeDemCloud(mesh, "demCloud", mix);

        // time 2: a layered bed, N3 in y in (5, 25) mm, A3 in (30, 40) mm
        runTime.setTime(scalar(2), 2);
        demParticleColumns bed;
        for (label i = 0; i < 150; ++i)
        {
            const scalar yN = 5e-3 + (i + 0.5)/150*20e-3;
            const scalar yA = 30e-3 + (i + 0.5)/150*10e-3;
            const scalar zN = ((i*7) % 150 + 0.5)/150*L;
            const scalar zA = ((i*11) % 150 + 0.5)/150*L;
            bed.append(vector(inBox(2e-3, 48e-3), yN, zN), Zero, Zero, dN3, 0, 0, i);
            bed.append(vector(inBox(2e-3, 48e-3), yA, zA), Zero, Zero, dA3, 1, 0, 150 + i);
            bedY[0].push_back(yN); bedZ[0].push_back(zN);
            bedY[1].push_back(yA); bedZ[1].push_back(zA);
        }
        writeDemCloud(mesh, "demCloud", bed);
    }

    std::string out(const std::string& f) const
    {
        return c->dir() + "/postProcessing/demMixingAnalysis/" + f;
    }
};


std::vector<size_t> rowsAt(const demTest::table& t, double time)
{
    std::vector<size_t> r;
    for (size_t i = 0; i < t.rows.size(); ++i) if (t.rows[i][0] == time) r.push_back(i);
    return r;
}


void expectTablesEqual(const std::string& a, const std::string& b, double relTol)
{
    const demTest::table ta = demTest::readTable(a), tb = demTest::readTable(b);
    ASSERT_EQ(ta.rows.size(), tb.rows.size()) << a << " vs " << b;
    ASSERT_EQ(ta.names, tb.names);
    for (size_t i = 0; i < ta.rows.size(); ++i)
    {
        ASSERT_EQ(ta.rows[i].size(), tb.rows[i].size());
        for (size_t j = 0; j < ta.rows[i].size(); ++j)
        {
            const double x = ta.rows[i][j], y = tb.rows[i][j];
            if (std::isnan(x) || std::isnan(y))
            {
                EXPECT_TRUE(std::isnan(x) && std::isnan(y)) << a << " row " << i << " " << ta.names[j];
                continue;
            }
            EXPECT_NEAR(x, y, relTol*std::max(1.0, std::abs(x)))
                << a << " row " << i << " column " << ta.names[j];
        }
    }
}

} // End anonymous namespace


TEST(demMixingAnalysis, segregatedRandomAndLayeredClouds)
{
    analysisCase ac;
    ASSERT_EQ(ac.c->run("demMixingAnalysis"), 0) << "see " << ac.c->dir() << "/log.demMixingAnalysis";

    const demTest::table mix = demTest::readTable(ac.out("mixing.dat"));
    ASSERT_EQ(mix.rows.size(), 3u);
    // time 0: segregated
    EXPECT_EQ(mix.at(0, "nParticles"), 300);
    EXPECT_EQ(mix.at(0, "nOutside"), 0);
    EXPECT_NEAR(mix.at(0, "Lacey_N3"), 0, 1e-12);
    EXPECT_NEAR(mix.at(0, "Lacey_A3"), 0, 1e-12);
    EXPECT_NEAR(mix.at(0, "segIndex_N3"), 1, 1e-12);
    EXPECT_NEAR(mix.at(0, "dAxialCoM_N3"), -0.25, 1e-9);
    EXPECT_NEAR(mix.at(0, "dAxialCoM_A3"), 0.25, 1e-9);
    // time 1: random (24 cells of 12.5 particles: M = 1 +- about 0.1)
    EXPECT_GT(mix.at(1, "Lacey_N3"), 0.8);
    EXPECT_LT(mix.at(1, "Lacey_N3"), 1.25);
    EXPECT_LT(mix.at(1, "segIndex_A3"), 0.35);
    EXPECT_LT(std::abs(mix.at(1, "dAxialCoM_A3")), 0.08);

    // centres of mass at time 0: z = L/4 and 3L/4 (stratified)
    const demTest::table com = demTest::readTable(ac.out("centreOfMass.dat"));
    EXPECT_NEAR(com.at(0, "z_N3"), L/4, 1e-12);
    EXPECT_NEAR(com.at(0, "s_A3"), 3*L/4, 1e-12);
    EXPECT_EQ(com.at(0, "n_A3"), 150);

    // histograms sum to the species counts at every time
    for (const char* f : {"axialDistribution.dat", "radialDistribution.dat"})
    {
        const demTest::table h = demTest::readTable(ac.out(f));
        for (double t : {0.0, 1.0, 2.0})
        {
            double nN3 = 0, nA3 = 0;
            for (size_t r : rowsAt(h, t)) { nN3 += h.at(r, "n_N3"); nA3 += h.at(r, "n_A3"); }
            const double nTotal = mix.at(size_t(t), "nParticles");
            EXPECT_EQ(nN3 + nA3, nTotal) << f << " t = " << t;
            if (t != 1.0)
            {
                EXPECT_EQ(nN3, 150) << f << " t = " << t;
            }
        }
    }
    // time 0: N3 fills the 3 lower axial bins, 50 each
    const demTest::table ax = demTest::readTable(ac.out("axialDistribution.dat"));
    const auto r0 = rowsAt(ax, 0);
    ASSERT_EQ(r0.size(), 6u);
    for (size_t b = 0; b < 6; ++b)
    {
        EXPECT_EQ(ax.at(r0[b], "n_N3"), b < 3 ? 50 : 0);
        EXPECT_EQ(ax.at(r0[b], "n_A3"), b < 3 ? 0 : 50);
    }

    // time 2: the layered bed, heights from the axis origin (y = 25 mm)
    const demTest::table bed = demTest::readTable(ac.out("bed.dat"));
    ASSERT_EQ(bed.rows.size(), 3u);
    // 80 % below: all 150 N3 and the 90 lowest A3; the 90th A3 height
    EXPECT_NEAR(bed.at(2, "hTopLayer"), 30e-3 + 89.5/150*10e-3 - 25e-3, 1e-10);
    EXPECT_EQ(bed.at(2, "nTopLayer"), 60);
    EXPECT_NEAR(bed.at(2, "topShare_A3"), 1, 1e-12);
    EXPECT_NEAR(bed.at(2, "largeTopShare"), 1, 1e-12);
    EXPECT_NEAR(bed.at(2, "largeShareAll"), 0.5, 1e-12);
    EXPECT_NEAR(bed.at(2, "meanHeight_N3"), 15e-3 - 25e-3, 1e-12);
    EXPECT_NEAR(bed.at(2, "meanHeight_A3"), 35e-3 - 25e-3, 1e-12);

    const demTest::table surf = demTest::readTable(ac.out("bedSurface.dat"));
    const auto rs = rowsAt(surf, 2);
    ASSERT_EQ(rs.size(), 6u);
    for (size_t b = 0; b < 6; ++b)
    {
        double top = -1;
        for (int k = 0; k < 2; ++k)
        {
            for (size_t i = 0; i < ac.bedY[k].size(); ++i)
            {
                if (size_t(ac.bedZ[k][i]/(L/6)) == b) top = std::max(top, ac.bedY[k][i]);
            }
        }
        EXPECT_NEAR(surf.at(rs[b], "height"), top + dA3/2 - 25e-3, 1e-11) << "bin " << b;
    }

    // Surface as the median of the particle tops per bin (time 2 only)
    ASSERT_EQ(ac.c->run("cp -r postProcessing/demMixingAnalysis maxSurface && sed -i "
                        "'s/surface             max;/surface percentile; surfacePercentile 50;/' "
                        "system/demMixingAnalysisDict"), 0);
    ASSERT_EQ(ac.c->run("demMixingAnalysis -time 2"), 0);
    const demTest::table med = demTest::readTable(ac.out("bedSurface.dat"));
    ASSERT_EQ(med.rows.size(), 6u);
    for (size_t b = 0; b < 6; ++b)
    {
        std::vector<double> tops;
        for (int k = 0; k < 2; ++k)
        {
            for (size_t i = 0; i < ac.bedY[k].size(); ++i)
            {
                if (size_t(ac.bedZ[k][i]/(L/6)) == b) tops.push_back(ac.bedY[k][i] + dA3/2 - 25e-3);
            }
        }
        std::sort(tops.begin(), tops.end());
        const size_t rank = size_t(std::ceil(0.5*tops.size()));     // smallest with >= 50 % at or below
        EXPECT_NEAR(med.at(b, "height"), tops[rank - 1], 1e-11) << "bin " << b;
        EXPECT_EQ(med.at(b, "nParticles"), double(tops.size()));
    }
    ASSERT_EQ(ac.c->run("rm -rf postProcessing/demMixingAnalysis && mv maxSurface postProcessing/demMixingAnalysis"
                        " && sed -i 's/surface percentile; surfacePercentile 50;/surface             max;/' "
                        "system/demMixingAnalysisDict"), 0);

    // The plots
    const std::string plot = demTest::projectDir()
        + "/applications/utilities/postProcessing/demMixingAnalysis/plotMixing.py";
    const char* py = std::getenv("DEM_PYTHON");
    ASSERT_EQ(ac.c->run(std::string(py ? py : "/usr/bin/python3") + " " + plot), 0)
        << "see " << ac.c->dir() << "/log.python3";
    for (const char* png : {"lacey.png", "segregation.png", "axialDistribution.png",
                            "radialDistribution.png", "bedSegregation.png", "bedSurface.png"})
    {
        EXPECT_GT(fileSize(ac.out(png)), 1000) << png;
    }

    // Decomposed on 4 processors: the same tables
    ASSERT_EQ(ac.c->run("mv postProcessing/demMixingAnalysis serial"), 0);
    ASSERT_EQ(ac.c->run("decomposePar -time 0:10"), 0) << "see " << ac.c->dir() << "/log.decomposePar";
    ASSERT_EQ(ac.c->run("mpirun -np 4 --oversubscribe demMixingAnalysis -parallel"), 0)
        << "see " << ac.c->dir() << "/log.mpirun";
    for (const char* f : {"mixing.dat", "centreOfMass.dat", "axialDistribution.dat",
                          "radialDistribution.dat", "bed.dat", "bedSurface.dat"})
    {
        expectTablesEqual(ac.c->dir() + "/serial/" + f, ac.out(f), 1e-9);
    }
}


TEST(demMixingAnalysis, badDictionariesAreRefusedByKeyword)
{
    demTest::foamCase c("demAnalysisBox");
    ASSERT_EQ(c.run("blockMesh"), 0);
    const std::string dict = "system/demMixingAnalysisDict";
    const struct { const char* sed; const char* message; } bad[] =
    {
        {"s/direction   (0 0 1)/direction (0 0 0)/", "'direction' must be a non-zero vector"},
        {"s/length      0.09/length -1/", "length"},
        {"s/nAxialBins      6/nAxialBins 0/", "'nAxialBins' must be a positive integer"},
        {"s/type        grid/type sphere/", "Unknown sampling 'type' sphere"},
        {"s/max         (0.05 0.05 0.09)/max (0.05 0 0.09)/", "grid sampling needs max > min"},
        {"s/topLayerPercentile  80/topLayerPercentile 120/", "'topLayerPercentile' must be a percentage"},
        {"s/largeSpecies        A3/largeSpecies XX/", "'largeSpecies' XX is not a species"},
        {"$a endZones { width 0.05; }", "'width' must be in (0, L/2]"},
        {"$a endZones { width 0; }", "'width' must be in (0, L/2]"},
        {"$a crossSection { up (0 1 0); rising (0 -2 0); }", "'rising' (0 -2 0) must have a part normal"},
        {"$a crossSection { up (0 0 1); rising (1 0 0); }", "'up' (0 0 1) is along the axis"},
        {"$a crossSection { rising (1 0 0); nSectors 1; }", "'nSectors' must be an integer >= 2"},
        // misspelt keywords are refused with the closest valid one, not defaulted
        {"s/nRadialBins/nRadialBin/", "unknown keyword 'nRadialBin' (did you mean 'nRadialBins'?)"},
        {"$a endZone { width 0.005; }", "unknown keyword 'endZone' (did you mean 'endZones'?)"},
        {"$a crossSection { rising (1 0 0); nSector 8; }", "unknown keyword 'nSector' (did you mean 'nSectors'?)"},
        {"s/topLayerPercentile  80/topLayerPercentil 80/", "unknown keyword 'topLayerPercentil'"},
    };
    for (const auto& b : bad)
    {
        ASSERT_EQ(c.run("cp " + dict + ".orig " + dict + " 2>/dev/null || cp " + dict + " " + dict + ".orig"), 0);
        ASSERT_EQ(c.run("cp " + dict + ".orig " + dict + " && sed -i '" + b.sed + "' " + dict), 0);
        EXPECT_NE(c.run("demMixingAnalysis"), 0) << b.sed;
        const std::string log = demTest::readFile(c.dir() + "/log.demMixingAnalysis");
        EXPECT_NE(log.find(b.message), std::string::npos) << b.sed << "\n" << log;
        EXPECT_NE(log.find("demMixingAnalysisDict"), std::string::npos) << log;
    }
}


TEST(demMixingAnalysis, cylindricalSamplingOfTheSegregatedCloud)
{
    analysisCase ac;
    // sampling: 6 axial x 2 equal-area rings x 4 sectors about the box axis
    ASSERT_EQ(ac.c->run("sed -i '/^sampling/,/^}/c sampling { type cylindrical; nAxial 6; nRadial 2; "
                        "nAzimuthal 4; minParticlesPerSample 3; }' system/demMixingAnalysisDict"), 0);
    ASSERT_EQ(ac.c->run("demMixingAnalysis -time 0:1"), 0) << "see " << ac.c->dir() << "/log.demMixingAnalysis";
    const demTest::table mix = demTest::readTable(ac.out("mixing.dat"));
    ASSERT_EQ(mix.rows.size(), 2u);
    EXPECT_GE(mix.at(0, "nSamples"), 20);          // of 48: the outer ring (the box corners) is sparse
    EXPECT_LE(mix.at(0, "nSamples"), 48);
    EXPECT_NEAR(mix.at(0, "Lacey_N3"), 0, 1e-12);
    EXPECT_NEAR(mix.at(0, "segIndex_A3"), 1, 1e-12);
    // the random mixture: about 6 particles per cell, so M = 1 within its (larger) noise
    EXPECT_GT(mix.at(1, "Lacey_N3"), 0.6);
    EXPECT_LT(mix.at(1, "Lacey_N3"), 1.4);
}


TEST(demMixingAnalysis, endZonesCrossSectionAndBedformOfACraftedCloud)
{
    demTest::foamCase c("demAnalysisBox");
    ASSERT_EQ(c.run("blockMesh"), 0);
    // A3 made large (6.4 mm) so that the uniform expectation differs by species
    ASSERT_EQ(c.run("sed -i '/^    A3/,/}/s/diameter    3.3e-3/diameter    6.4e-3/' constant/demCloudProperties"
                    " && grep -q 'diameter    6.4e-3' constant/demCloudProperties"), 0);
    ASSERT_EQ(c.run("printf 'endZones { width 0.0064; }\\ncrossSection { up (0 1 0); rising (1 0 0); "
                    "nSectors 4; }\\n' >> system/demMixingAnalysisDict"), 0);
    const scalar d[2] = {3.3e-3, 6.4e-3};
    const scalar deg = constant::mathematical::pi/180;
    fvMesh& mesh = c.mesh();

    // time 0: N3 (k = 0) 10 + 10 at the ends, 80 in the middle, all at 30 deg
    // toward the rising wall; A3 (k = 1) 3 + 2 at the ends, 45 in the middle, at -45 deg
    demParticleColumns p;
    label id = 0;
    auto add = [&](label k, scalar z, scalar psi, label count)
    {
        for (label i = 0; i < count; ++i)
        {
            const scalar r = 0.01 + 1e-4*i;     // the angle does not depend on r
            p.append(vector(0.025 + r*std::sin(psi*deg), 0.025 - r*std::cos(psi*deg), z),
                     Zero, Zero, d[k], k, 0, id++);
        }
    };
    add(0, 3e-3, 30, 10); add(0, 87e-3, 30, 10); add(0, 45e-3, 30, 80);
    add(1, 5e-3, -45, 3); add(1, 85e-3, -45, 2); add(1, 45e-3, -45, 45);
    writeDemCloud(mesh, "demCloud", p);

    // time 1: one N3 per axial bin, the surface a cosine of amplitude 2 mm
    c.runTime().setTime(scalar(1), 1);
    demParticleColumns w;
    const scalar twoPi = constant::mathematical::twoPi;
    for (label b = 0; b < 6; ++b)
    {
        w.append(vector(0.025, 0.025 + 2e-3*std::cos(twoPi*b/6), (b + 0.5)*0.015),
                 Zero, Zero, d[0], 0, 0, b);
    }
    writeDemCloud(mesh, "demCloud", w);

    ASSERT_EQ(c.run("demMixingAnalysis"), 0) << "see " << c.dir() << "/log.demMixingAnalysis";
    const std::string out = c.dir() + "/postProcessing/demMixingAnalysis/";

    const demTest::table ez = demTest::readTable(out + "endZones.dat");
    ASSERT_EQ(ez.rows.size(), 2u);
    EXPECT_EQ(ez.at(0, "nEnd"), 25);
    EXPECT_EQ(ez.at(0, "nMiddle"), 125);
    EXPECT_NEAR(ez.at(0, "endShare_N3"), 20.0/25, 1e-12);
    EXPECT_NEAR(ez.at(0, "endShare_A3"), 5.0/25, 1e-12);
    EXPECT_NEAR(ez.at(0, "middleShare_N3"), 80.0/125, 1e-12);
    EXPECT_NEAR(ez.at(0, "middleShare_A3"), 45.0/125, 1e-12);
    EXPECT_NEAR(ez.at(0, "endFraction_N3"), 0.2, 1e-12);
    EXPECT_NEAR(ez.at(0, "endFraction_A3"), 0.1, 1e-12);
    // uniform centres: 2 (w - d/2)/(L - d)
    EXPECT_NEAR(ez.at(0, "endExcess_N3"), 0.2/(2*(6.4e-3 - 1.65e-3)/(0.09 - 3.3e-3)), 1e-9);
    EXPECT_NEAR(ez.at(0, "endExcess_A3"), 0.1/(2*(6.4e-3 - 3.2e-3)/(0.09 - 6.4e-3)), 1e-9);

    const demTest::table cs = demTest::readTable(out + "crossSection.dat");
    ASSERT_EQ(cs.rows.size(), 2u);
    EXPECT_NEAR(cs.at(0, "meanAngle_N3"), 30, 1e-9);
    EXPECT_NEAR(cs.at(0, "meanAngle_A3"), -45, 1e-9);
    // mean of all: (100*30 - 50*45)/150 = 5 deg
    EXPECT_NEAR(cs.at(0, "dAngle_N3"), 25, 1e-9);
    EXPECT_NEAR(cs.at(0, "dAngle_A3"), -50, 1e-9);
    const demTest::table cd = demTest::readTable(out + "crossSectionDistribution.dat");
    ASSERT_EQ(cd.rows.size(), 8u);
    const double angle[4] = {-135, -45, 45, 135}, nN3[4] = {0, 0, 100, 0}, nA3[4] = {0, 50, 0, 0};
    for (size_t b = 0; b < 4; ++b)
    {
        EXPECT_NEAR(cd.at(b, "angle"), angle[b], 1e-9);
        EXPECT_EQ(cd.at(b, "n_N3"), nN3[b]) << "sector " << b;
        EXPECT_EQ(cd.at(b, "n_A3"), nA3[b]) << "sector " << b;
    }

    // bedform: the time-0 surface has empty bins (nan); time 1 is the cosine
    const demTest::table bf = demTest::readTable(out + "bedform.dat");
    ASSERT_EQ(bf.rows.size(), 2u);
    EXPECT_TRUE(std::isnan(bf.at(0, "rmsSurface")));
    EXPECT_NEAR(bf.at(1, "meanSurface"), d[0]/2, 1e-12);
    EXPECT_NEAR(bf.at(1, "rmsSurface"), 2e-3/std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(bf.at(1, "halfRange"), 2e-3, 1e-12);
    EXPECT_EQ(bf.at(1, "dominantMode"), 1);
    EXPECT_NEAR(bf.at(1, "dominantAmplitude"), 2e-3, 1e-12);
    EXPECT_NEAR(bf.at(1, "dominantWavelength"), 0.09, 1e-12);
    EXPECT_NEAR(bf.at(1, "a_2"), 0, 1e-12);
    EXPECT_NEAR(bf.at(1, "a_3"), 0, 1e-12);

    // the plots of the new tables
    const std::string plot = demTest::projectDir()
        + "/applications/utilities/postProcessing/demMixingAnalysis/plotMixing.py";
    const char* py = std::getenv("DEM_PYTHON");
    ASSERT_EQ(c.run(std::string(py ? py : "/usr/bin/python3") + " " + plot), 0)
        << "see " << c.dir() << "/log.python3";
    for (const char* png : {"endZones.png", "crossSection.png", "bedform.png"})
    {
        EXPECT_GT(fileSize(out + png), 1000) << png;
    }
}
