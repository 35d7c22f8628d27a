// demPathlines on a synthetic solid-body rotation about the box axis: one
// particle of each species at every averaging-grid cell centre, written at two
// times with U and 3U (so the time average is 2U); N3 turns one way, A3 the
// other. The trilinear interpolation of a linear field is exact, so RK4
// pathlines are circles: the radius stays constant along every line, and the
// velocity written at the seed is the time average. Serial and 2 processors
// give the same lines.
#include "demPostTestSupport.H"
#include "demCloudIO.H"
#include "OSspecific.H"

#include <cmath>
#include <cstdlib>

using namespace Foam;

namespace
{

const scalar omega = 2.0;               // [rad/s]
const vector centre(0.025, 0.025, 0);

vector rotation(const vector& x, scalar sign)
{
    return sign*omega*vector(-(x.y() - centre.y()), x.x() - centre.x(), 0);
}


struct lines
{
    std::vector<vector> x, U;
    long nLines = 0;
};


lines readLines(const std::string& file)
{
    const std::string text = demTest::readFile(file);
    lines l;
    const long n = demTest::vtkCount(text, "POINTS");
    l.nLines = demTest::vtkCount(text, "LINES");
    EXPECT_GT(n, 0) << file;
    const auto xs = demTest::vtkSection(text, "POINTS", size_t(3*n));
    const auto us = demTest::vtkSection(text, "VECTORS U", size_t(3*n));
    for (long i = 0; i + 2 < long(xs.size()) && i + 2 < long(us.size()); i += 3)
    {
        l.x.push_back(vector(xs[i], xs[i + 1], xs[i + 2]));
        l.U.push_back(vector(us[i], us[i + 1], us[i + 2]));
    }
    EXPECT_EQ(long(l.x.size()), n) << file;
    return l;
}

} // End anonymous namespace


TEST(demPathlines, solidBodyRotationGivesCircles)
{
    demTest::foamCase c("demAnalysisBox");
    ASSERT_EQ(c.run("blockMesh"), 0);
    fvMesh& mesh = c.mesh();
    // grid of the dictionary below: (0.005 0.005 0.005) to (0.045 0.045 0.085), 8 x 8 x 8
    for (label t = 0; t < 2; ++t)
    {
        c.runTime().setTime(scalar(t), t);
        demParticleColumns p;
        label id = 0;
        for (label k = 0; k < 8; ++k)
        for (label j = 0; j < 8; ++j)
        for (label i = 0; i < 8; ++i)
        {
            const vector x(0.005 + (i + 0.5)*0.005, 0.005 + (j + 0.5)*0.005, 0.005 + (k + 0.5)*0.01);
            const scalar f = t == 0 ? 1 : 3;
            p.append(x, f*rotation(x, 1), Zero, 3.3e-3, 0, 0, id++);
            p.append(x, f*rotation(x, -1), Zero, 3.3e-3, 1, 0, id++);
        }
        writeDemCloud(mesh, "demCloud", p);
    }
    std::ofstream(c.dir() + "/system/demPathlinesDict")
        << "FoamFile { version 2.0; format ascii; class dictionary; object demPathlinesDict; }\n"
        << "grid { min (0.005 0.005 0.005); max (0.045 0.045 0.085); n (8 8 8); }\n"
        << "minSamples 1;\n"
        << "seeding { type points; points ((0.035 0.025 0.04) (0.025 0.040 0.06)); }\n"
        << "scheme RK4;\nstepFraction 0.2;\nmaxSteps 300;\n";

    ASSERT_EQ(c.run("demPathlines"), 0) << "see " << c.dir() << "/log.demPathlines";
    const std::string dir = c.dir() + "/postProcessing/demPathlines/";
    EXPECT_TRUE(isFile(dir + "averagedVelocity_N3.vtk"));

    for (int k = 0; k < 2; ++k)
    {
        const lines l = readLines(dir + (k == 0 ? "pathlines_N3.vtk" : "pathlines_A3.vtk"));
        ASSERT_EQ(l.nLines, 2);
        ASSERT_EQ(l.x.size(), 2*301u);       // maxSteps + 1 points per line
        // seed velocity: the time average 2 x rotation
        const vector seed0(0.035, 0.025, 0.04);
        EXPECT_LT(mag(l.U[0] - 2*rotation(seed0, k == 0 ? 1 : -1)), 1e-9);
        for (size_t line = 0; line < 2; ++line)
        {
            const vector s = l.x[line*301];
            const scalar r0 = std::hypot(s.x() - centre.x(), s.y() - centre.y());
            scalar maxDev = 0, turned = 0;
            for (size_t i = 0; i < 301; ++i)
            {
                const vector& x = l.x[line*301 + i];
                maxDev = std::max(maxDev, std::abs(std::hypot(x.x() - centre.x(), x.y() - centre.y()) - r0));
                EXPECT_NEAR(x.z(), s.z(), 1e-12);
                turned = std::max(turned, mag(x - s));
            }
            EXPECT_LT(maxDev/r0, 1e-4) << "species " << k << " line " << line;
            EXPECT_GT(turned, 1.9*r0) << "the line goes round the axis";
        }
    }

    // ParaView reads the polylines (when pvpython and xvfb-run are installed)
    if (std::system("command -v pvpython >/dev/null 2>&1 && command -v xvfb-run >/dev/null 2>&1") == 0)
    {
        std::ofstream(dir + "check.py")
            << "from paraview.simple import LegacyVTKReader\n"
            << "from paraview import servermanager as sm\n"
            << "d = sm.Fetch(LegacyVTKReader(FileNames=['" << dir << "pathlines_A3.vtk']))\n"
            << "print('lines', d.GetNumberOfLines(), 'points', d.GetNumberOfPoints(),"
            << " 'U', d.GetPointData().GetArray('U') is not None)\n";
        ASSERT_EQ(demTest::runIn(dir, "xvfb-run -a pvpython check.py", "log.pvpython"), 0);
        const std::string log = demTest::readFile(dir + "log.pvpython");
        EXPECT_NE(log.find("lines 2 points 602 U True"), std::string::npos) << log;
    }

    // 2 processors: the same lines
    ASSERT_EQ(c.run("mv postProcessing/demPathlines serial"), 0);
    ASSERT_EQ(c.run("sed -i 's/^numberOfSubdomains .*/numberOfSubdomains 2;/; "
                    "s/n           (2 2 1);/n           (2 1 1);/' system/decomposeParDict"), 0);
    ASSERT_EQ(c.run("decomposePar -time 0:10"), 0);
    ASSERT_EQ(c.run("mpirun -np 2 --oversubscribe demPathlines -parallel"), 0)
        << "see " << c.dir() << "/log.mpirun";
    for (const char* f : {"pathlines_N3.vtk", "pathlines_A3.vtk"})
    {
        const lines s = readLines(c.dir() + "/serial/" + f);
        const lines p = readLines(dir + f);
        ASSERT_EQ(s.x.size(), p.x.size()) << f;
        for (size_t i = 0; i < s.x.size(); ++i)
        {
            EXPECT_LT(mag(s.x[i] - p.x[i]), 1e-12) << f << " point " << i;
            EXPECT_LT(mag(s.U[i] - p.U[i]), 1e-12) << f << " point " << i;
        }
    }
}


TEST(demPathlines, unknownSchemeIsRefused)
{
    demTest::foamCase c("demAnalysisBox");
    ASSERT_EQ(c.run("blockMesh"), 0);
    std::ofstream(c.dir() + "/system/demPathlinesDict")
        << "FoamFile { version 2.0; format ascii; class dictionary; object demPathlinesDict; }\n"
        << "grid { n (4 4 4); }\nseeding { type cells; }\nscheme Euler;\n";
    EXPECT_NE(c.run("demPathlines"), 0);
    const std::string log = demTest::readFile(c.dir() + "/log.demPathlines");
    EXPECT_NE(log.find("Unknown 'scheme' Euler"), std::string::npos) << log;
}


TEST(demPathlines, misspeltKeywordsAreRefused)
{
    demTest::foamCase c("demAnalysisBox");
    ASSERT_EQ(c.run("blockMesh"), 0);
    const struct { const char* body; const char* message; } bad[] =
    {
        {"grid { n (4 4 4); }\nseeding { type cells; }\nmaxStep 100;\n",
         "unknown keyword 'maxStep' (did you mean 'maxSteps'?)"},
        {"grid { n (4 4 4); mx (1 1 1); }\nseeding { type cells; }\n",
         "demPathlines grid: unknown keyword 'mx' (did you mean 'max'?)"},
        {"grid { n (4 4 4); }\nseeding { type cells; strid 2; }\n",
         "demPathlines seeding: unknown keyword 'strid' (did you mean 'stride'?)"},
    };
    for (const auto& b : bad)
    {
        std::ofstream(c.dir() + "/system/demPathlinesDict")
            << "FoamFile { version 2.0; format ascii; class dictionary; object demPathlinesDict; }\n"
            << b.body;
        EXPECT_NE(c.run("demPathlines"), 0) << b.body;
        const std::string log = demTest::readFile(c.dir() + "/log.demPathlines");
        EXPECT_NE(log.find(b.message), std::string::npos) << log;
    }
}
