// Analysis and plots of the species present only (issue 16): the demAnalysisBox
// fixture with a third species N6 (the largest) defined between N3 and A3 but
// never inserted, as in the H-N3A3 drum whose demCloudProperties define N3, N6
// and A3. demMixingAnalysis writes no N6 column and maps N3 and A3 (speciesId 0
// and 2) to the right columns; the default large species of the bed is the
// largest present (A3), not N6; plotMixing draws two distribution panels;
// demPathlines writes no N6 files.
#include "demPostTestSupport.H"
#include "demCloudIO.H"
#include "Random.H"
#include "OSspecific.H"

#include <cstdlib>
#include <fstream>

using namespace Foam;

namespace
{

//- Width in pixels of a PNG (the IHDR chunk, big-endian at byte 16)
long pngWidth(const std::string& path)
{
    std::ifstream is(path, std::ios::binary);
    unsigned char h[24] = {0};
    is.read(reinterpret_cast<char*>(h), 24);
    if (!is || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return -1;
    return (long(h[16]) << 24) | (long(h[17]) << 16) | (long(h[18]) << 8) | long(h[19]);
}

} // End anonymous namespace


TEST(demSpeciesPresent, absentSpeciesGetNoColumnsPanelsOrPathlines)
{
    demTest::foamCase c("demAnalysisBox");
    // N6 between N3 and A3 (speciesId 0 N3, 1 N6, 2 A3); A3 larger than N3
    ASSERT_EQ(c.run("sed -i '/^    A3$/,/}/s/diameter    3.3e-3/diameter    4.0e-3/' "
                    "constant/demCloudProperties && sed -i 's/^    A3$/    N6 { diameter 6.4e-3; "
                    "density 1140; E 5.0e4; nu 0.46; e 0.78; mu 0.4; }\\n    A3/' "
                    "constant/demCloudProperties"), 0);
    ASSERT_EQ(c.run("sed -i '/largeSpecies/d' system/demMixingAnalysisDict"), 0);
    ASSERT_EQ(c.run("blockMesh"), 0);
    ASSERT_NE(demTest::readFile(c.dir() + "/constant/demCloudProperties").find("N6 { diameter 6.4e-3"),
              std::string::npos);

    fvMesh& mesh = c.mesh();
    Random rnd(16);
    auto in = [&](scalar lo, scalar hi) { return lo + (hi - lo)*rnd.sample01<scalar>(); };
    for (label t = 0; t < 2; ++t)
    {
        c.runTime().setTime(scalar(t), t);
        demParticleColumns p;
        label id = 0;
        for (label i = 0; i < 200; ++i)     // N3 in the lower half
        {
            p.append(vector(in(5e-3, 45e-3), in(5e-3, 45e-3), in(2e-3, 44e-3)),
                     vector(0, 0, t ? 0.1 : 0.2), Zero, 3.3e-3, 0, 0, id++);
        }
        for (label i = 0; i < 100; ++i)     // A3 in the upper half
        {
            p.append(vector(in(5e-3, 45e-3), in(5e-3, 45e-3), in(46e-3, 88e-3)),
                     vector(0, 0, t ? -0.1 : -0.2), Zero, 4.0e-3, 2, 0, id++);
        }
        writeDemCloud(mesh, "demCloud", p);
    }

    ASSERT_EQ(c.run("demMixingAnalysis"), 0) << "see " << c.dir() << "/log.demMixingAnalysis";
    const std::string out = c.dir() + "/postProcessing/demMixingAnalysis/";
    for (const char* f : {"mixing.dat", "centreOfMass.dat", "axialDistribution.dat",
                          "radialDistribution.dat", "bed.dat"})
    {
        const demTest::table t = demTest::readTable(out + f);
        bool n3 = false, a3 = false;
        for (const std::string& n : t.names)
        {
            EXPECT_EQ(n.find("N6"), std::string::npos) << f << " has column " << n;
            n3 = n3 || n.find("N3") != std::string::npos;
            a3 = a3 || n.find("A3") != std::string::npos;
        }
        EXPECT_TRUE(n3 && a3) << f;
        for (const auto& r : t.rows) EXPECT_EQ(r.size(), t.names.size()) << f;
    }
    const demTest::table com = demTest::readTable(out + "centreOfMass.dat");
    ASSERT_EQ(com.rows.size(), 2u);
    EXPECT_EQ(com.at(0, "n_N3"), 200);
    EXPECT_EQ(com.at(0, "n_A3"), 100);
    EXPECT_LT(com.at(0, "z_N3"), 0.045);
    EXPECT_GT(com.at(0, "z_A3"), 0.045);
    const demTest::table mix = demTest::readTable(out + "mixing.dat");
    EXPECT_EQ(mix.at(1, "nParticles"), 300);
    EXPECT_NEAR(mix.at(1, "segIndex_N3"), 1, 1e-12);    // fully separated halves
    const demTest::table ax = demTest::readTable(out + "axialDistribution.dat");
    double nA3 = 0;
    for (size_t r = 0; r < ax.rows.size(); ++r)
    {
        if (ax.rows[r][0] == 0) nA3 += ax.at(r, "n_A3");
    }
    EXPECT_EQ(nA3, 100);
    // the default large species: A3, the largest present (N6 would give 0)
    const demTest::table bed = demTest::readTable(out + "bed.dat");
    EXPECT_NEAR(bed.at(0, "largeShareAll"), 100.0/300.0, 1e-12);

    // plots: one distribution panel per species present (figure 4.5 in x 110 dpi each)
    const std::string plot = demTest::projectDir()
        + "/applications/utilities/postProcessing/demMixingAnalysis/plotMixing.py";
    const char* py = std::getenv("DEM_PYTHON");
    ASSERT_EQ(c.run(std::string(py ? py : "/usr/bin/python3") + " " + plot), 0)
        << "see " << c.dir() << "/log.python3";
    EXPECT_NE(demTest::readFile(c.dir() + "/log.python3").find("species present: N3 A3\n"),
              std::string::npos);
    EXPECT_EQ(pngWidth(out + "axialDistribution.png"), 990);
    EXPECT_EQ(pngWidth(out + "radialDistribution.png"), 990);

    // plotMixing on tables that still carry an empty N6 column (written before this change)
    const std::string addN6 =
        " | awk '/^# time/ {sub(/ n_A3/, \" n_A3 n_N6\"); print; next} /^#/ {print; next} "
        "{print $0 \" 0\"}' > old/";
    ASSERT_EQ(c.run("mkdir -p old && cat " + out + "axialDistribution.dat" + addN6
                    + "axialDistribution.dat && cat " + out + "radialDistribution.dat" + addN6
                    + "radialDistribution.dat && cp " + out + "mixing.dat old/"), 0);
    ASSERT_NE(demTest::readFile(c.dir() + "/old/axialDistribution.dat").find("n_A3 n_N6"),
              std::string::npos);
    ASSERT_EQ(c.run(std::string(py ? py : "/usr/bin/python3") + " " + plot + " old"), 0);
    EXPECT_EQ(pngWidth(c.dir() + "/old/axialDistribution.png"), 990);

    // pathlines: N3 and A3, nothing for N6
    std::ofstream(c.dir() + "/system/demPathlinesDict")
        << "FoamFile { version 2.0; format ascii; class dictionary; object demPathlinesDict; }\n"
        << "grid { min (0.005 0.005 0.005); max (0.045 0.045 0.085); n (4 4 8); }\n"
        << "minSamples 1;\nseeding { type cells; stride 2; }\nmaxSteps 20;\n";
    ASSERT_EQ(c.run("demPathlines"), 0) << "see " << c.dir() << "/log.demPathlines";
    const std::string pl = c.dir() + "/postProcessing/demPathlines/";
    EXPECT_TRUE(isFile(pl + "pathlines_N3.vtk"));
    EXPECT_TRUE(isFile(pl + "pathlines_A3.vtk"));
    EXPECT_FALSE(isFile(pl + "pathlines_N6.vtk"));
    EXPECT_FALSE(isFile(pl + "averagedVelocity_N6.vtk"));
    EXPECT_NE(demTest::readFile(c.dir() + "/log.demPathlines").find("Species N6: no particles"),
              std::string::npos);
}
