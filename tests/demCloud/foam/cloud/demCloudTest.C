// The DEM cloud on an OpenFOAM mesh: a particle comes to rest on the mesh's
// wall patch with the contact carrying its weight; bad case input stops
// before the run with the file, the keyword and the allowed values.
#include "../demFoamTestSupport.H"
#include "demCloud.H"
#include "demCloudIO.H"
#include "mathematicalConstants.H"
#include "IFstream.H"
#include "OSspecific.H"

#include <fstream>
#include <sstream>

using namespace Foam;

namespace
{

//- Replace the line starting with 'key' in constant/demCloudProperties
void setEntry(demTest::foamCase& c, const std::string& key, const std::string& value)
{
    const std::string cmd =
        "sed -i 's|^" + key + " .*|" + key + " " + value + ";|' constant/demCloudProperties";
    ASSERT_EQ(c.run(cmd), 0);
}

} // End anonymous namespace


TEST(demCloud, particleRestsOnTheWallPatchWithItsWeightCarried)
{
    auto c = demTest::meshedDemBox();
    // one N3 particle (species 0) 1 mm above the floor y = 0
    const scalar d = 3.3e-3, rho = 1140, kn = 5.0e4;
    demParticleColumns p;
    p.append(vector(0.025, 0.5*d + 1e-3, 0.045), Zero, Zero, d, 0, 0, 0);
    writeDemCloud(c->mesh(), "demCloud", p);

    Time& runTime = c->runTime();
    demCloud cloud(c->mesh());
    ASSERT_EQ(cloud.nParticlesGlobal(), 1);
    runTime.setDeltaT(1e-3);
    for (int k = 0; k < 300; ++k)       // 0.3 s: the bounces die out
    {
        ++runTime;
        cloud.evolve();
    }
    const auto& P = cloud.system().particles();
    const scalar m = rho*constant::mathematical::pi/6*pow3(d);
    // static overlap of the linear spring: delta = m g / kn (wall kn 5e4 and
    // particle kn 5e4 in series-free mixing: the pair uses the harmonic mean)
    const scalar delta = m*9.81/kn;
    EXPECT_NEAR(P.x[0][1], 0.5*d - delta, 1e-3*delta);
    EXPECT_LT(P.v[0].norm(), 1e-6);
    // the wall force balances the weight: the total force vanishes
    EXPECT_LT(P.f[0].norm(), 1e-6*m*9.81);
}


TEST(demCloud, badCaseInputNamesFileKeywordAndAllowedValues)
{
    struct badCase { std::string key, value, expect; };
    for (const badCase& b :
    {
        badCase{"contactModel", "springy", "allowed: linearSpringDashpot hertzMindlin"},
        badCase{"timeStep", "-1", "Keyword 'timeStep'"},
        badCase{"timeStep", "1e-3", "Largest allowed timeStep"},
    })
    {
        auto c = demTest::meshedDemBox();
        ASSERT_EQ(c->run("demInsertParticles"), 0);
        setEntry(*c, "autoSubStep", "no");
        setEntry(*c, b.key, b.value);
        const std::string msg = demTest::fatalMessage([&] { demCloud cloud(c->mesh()); });
        EXPECT_NE(msg.find(b.expect), std::string::npos) << b.key << ": " << msg;
        EXPECT_NE(msg.find("demCloudProperties"), std::string::npos) << msg;
    }
}


// What a cloud's construction writes to Info (the start-up report)
std::string startUpLog(demTest::foamCase& c)
{
    std::ostringstream os;
    std::streambuf* old = std::cout.rdbuf(os.rdbuf());
    {
        demCloud cloud(c.mesh());
    }
    std::cout.rdbuf(old);
    return os.str();
}


TEST(demCloud, unusedEntriesAreReportedAtStartUp)
{
    auto c = demTest::meshedDemBox();
    ASSERT_EQ(c->run("demInsertParticles"), 0);
    // the fixture gives E beside kn (linear law); muR without a rolling model
    ASSERT_EQ(c->run("sed -i 's|^\\( *mu  *0.4;\\)|\\1 muR 0.1;|' constant/demCloudProperties"), 0);
    const std::string out = startUpLog(*c);
    for (const char* line :
    {
        "species N3: 'E' is not used (contactModel linearSpringDashpot",
        "wallMaterials acrylic: 'E' is not used (contactModel linearSpringDashpot",
        "species A3: 'muR' is not used (rollingModel none",
        "wallMaterials acrylic: 'muR' is not used (rollingModel none",
    })
    {
        EXPECT_NE(out.find(line), std::string::npos) << line << " missing in:\n" << out;
    }
    EXPECT_NE(out.find("constant/demCloudProperties"), std::string::npos) << out;
}


TEST(demCloud, knUnderHertzMindlinIsReportedAtStartUp)
{
    auto c = demTest::meshedDemBox();
    ASSERT_EQ(c->run("demInsertParticles"), 0);
    setEntry(*c, "contactModel", "hertzMindlin");
    const std::string out = startUpLog(*c);
    for (const char* line :
    {
        "species N3: 'kn' is not used (contactModel hertzMindlin",
        "wallMaterials acrylic: 'kn' is not used (contactModel hertzMindlin",
    })
    {
        EXPECT_NE(out.find(line), std::string::npos) << line << " missing in:\n" << out;
    }
    EXPECT_EQ(out.find("'E' is not used"), std::string::npos) << out;
}


TEST(demCloud, wallKeysOfAnotherMotionAreReportedAtStartUp)
{
    auto c = demTest::meshedDemBox();
    ASSERT_EQ(c->run("demInsertParticles"), 0);
    // a rotation speed and a cylinder radius on the fixed patch wall
    ASSERT_EQ(c->run("sed -i 's|^\\( *motion  *fixed;\\)|\\1 omega 5; radius 0.1;|' "
        "constant/demCloudProperties"), 0);
    const std::string out = startUpLog(*c);
    for (const char* line :
    {
        "walls walls: 'omega' is not used (motion fixed: only a rotating wall has an angular speed)",
        "walls walls: 'radius' is not used (geometry patch: only a cylinder has a radius)",
    })
    {
        EXPECT_NE(out.find(line), std::string::npos) << line << " missing in:\n" << out;
    }
}


TEST(demCloud, misspeltSubDictionaryKeywordsAreRefused)
{
    // each sub-dictionary the cloud reads takes only its own keywords: a
    // misspelt optional one would silently keep its default
    struct badCase { std::string cmd, expect; };
    for (const badCase& b :
    {
        badCase{"sed -i 's|^\\( *\\)motion \\( *fixed;\\)|\\1motoin \\2|' constant/demCloudProperties",
                "Wall walls: unknown keyword 'motoin' (did you mean 'motion'?); valid keywords: "
                "material motion U axis origin omega"},
        badCase{"echo 'snapshots { intervall 0.002; }' >> constant/demCloudProperties",
                "snapshots: unknown keyword 'intervall' (did you mean 'interval'?); valid "
                "keywords: interval"},
        badCase{"echo 'contactOutput { particle all; }' >> constant/demCloudProperties",
                "contactOutput: unknown keyword 'particle' (did you mean 'particles'?)"},
        badCase{"echo 'periodic { direction (x); }' >> constant/demCloudProperties",
                "periodic: unknown keyword 'direction' (did you mean 'directions'?)"},
        badCase{"echo 'wallPairs { acrylic-N3 { ee 0.5; } }' >> constant/demCloudProperties",
                "Wall pair acrylic-N3: unknown keyword 'ee' (did you mean 'e'?)"},
    })
    {
        auto c = demTest::meshedDemBox();
        ASSERT_EQ(c->run("demInsertParticles"), 0);
        ASSERT_EQ(c->run(b.cmd), 0) << b.cmd;
        const std::string msg = demTest::fatalMessage([&] { demCloud cloud(c->mesh()); });
        EXPECT_NE(msg.find(b.expect), std::string::npos) << b.cmd << ": " << msg;
        EXPECT_NE(msg.find("demCloudProperties"), std::string::npos) << msg;
    }
}


TEST(demCloud, wallPatchTheMeshLacksIsRefused)
{
    auto c = demTest::meshedDemBox();
    ASSERT_EQ(c->run("demInsertParticles"), 0);
    ASSERT_EQ(c->run("sed -i 's|^    walls$|    drumWall|' constant/demCloudProperties"), 0);
    const std::string msg = demTest::fatalMessage([&] { demCloud cloud(c->mesh()); });
    EXPECT_NE(msg.find("Wall 'drumWall' is not a patch of the mesh"), std::string::npos) << msg;
}


TEST(demCloud, snapshotsAreWrittenWhileTheRunGoes)
{
    auto c = demTest::meshedDemBox();
    ASSERT_EQ(c->run("demInsertParticles"), 0);
    ASSERT_EQ(c->run("echo 'snapshots { interval 0.002; }' >> constant/demCloudProperties"), 0);
    Time& runTime = c->runTime();
    demCloud cloud(c->mesh());
    runTime.setDeltaT(1e-3);
    for (int k = 0; k < 10; ++k)
    {
        ++runTime;
        cloud.evolve();
    }
    // the initial state, then every 2 ms: 0, 0.002, ..., 0.01
    const fileName pvd = c->dir() + "/VTK/demCloudSnapshots/demCloud.pvd";
    ASSERT_TRUE(isFile(pvd)) << pvd;
    IFstream is(pvd);
    label n = 0;
    string line;
    while (is.getLine(line)) if (line.find("<DataSet") != string::npos) ++n;
    EXPECT_EQ(n, 6);
    EXPECT_TRUE(isFile(c->dir() + "/VTK/demCloudSnapshots/demCloud_000005.vtp"));
}


TEST(demCloud, cyclicFacesOffThePeriodicEndsAreRefused)
{
    // The box wraps z at the mesh's extent, 0 .. 100 mm here, but the cyclic
    // ends of the main block lie at 0 and 90 mm (a walled block reaches to
    // 100 mm beside it): a particle would cross the cyclic at 90 mm while the
    // box wraps at 100 mm
    demTest::foamCase c("demPeriodicBox");
    {
        std::ofstream f(c.dir() + "/system/blockMeshDict");
        f << "FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\n"
             "scale 0.001;\n"
             "vertices ((0 0 0) (50 0 0) (50 50 0) (0 50 0) (0 0 90) (50 0 90) (50 50 90)\n"
             "    (0 50 90) (60 0 0) (60 50 0) (60 0 90) (60 50 90) (50 0 100) (60 0 100)\n"
             "    (60 50 100) (50 50 100));\n"
             "blocks (hex (0 1 2 3 4 5 6 7) (5 5 9) simpleGrading (1 1 1)\n"
             "    hex (1 8 9 2 5 10 11 6) (1 5 9) simpleGrading (1 1 1)\n"
             "    hex (5 10 11 6 12 13 14 15) (1 5 1) simpleGrading (1 1 1));\n"
             "boundary (\n"
             "    zMin { type cyclic; neighbourPatch zMax; faces ((0 3 2 1)); }\n"
             "    zMax { type cyclic; neighbourPatch zMin; faces ((4 5 6 7)); }\n"
             ");\n"
             "defaultPatch { name walls; type wall; }\n";
    }
    ASSERT_EQ(c.run("blockMesh"), 0);
    demParticleColumns p;
    p.append(vector(0.02, 0.03, 0.045), Zero, Zero, 3.3e-3, 0, 0, 0);
    writeDemCloud(c.mesh(), "demCloud", p);
    const std::string msg = demTest::fatalMessage([&] { demCloud cloud(c.mesh()); });
    EXPECT_NE(msg.find("The periodic direction z joins the planes 0 and 0.1 m (the mesh's extent), "
                       "but cyclic faces normal to it lie elsewhere"), std::string::npos) << msg;
    EXPECT_NE(msg.find("patch zMax"), std::string::npos) << msg;
    EXPECT_NE(msg.find("demCloudProperties"), std::string::npos) << msg;
}


TEST(demCloud, periodicEndsKeepTheParticleAndItsVelocity)
{
    demTest::foamCase c("demPeriodicBox");
    ASSERT_EQ(c.run("blockMesh"), 0);
    // one particle near the upper end, moving +z at 1 m/s (no gravity)
    demParticleColumns p;
    p.append(vector(0.02, 0.03, 0.085), vector(0, 0, 1), Zero, 3.3e-3, 0, 0, 0);
    writeDemCloud(c.mesh(), "demCloud", p);

    Time& runTime = c.runTime();
    demCloud cloud(c.mesh());
    runTime.setDeltaT(1e-3);
    for (int k = 0; k < 20; ++k)        // 20 mm: through the end at 90 mm
    {
        ++runTime;
        cloud.evolve();
    }
    const auto& P = cloud.system().particles();
    ASSERT_EQ(P.size(), 1u);
    // it re-entered at z = 0 with the same velocity and cross-section position
    EXPECT_NEAR(P.x[0][2], 0.085 + 0.020 - 0.090, 1e-12);
    EXPECT_EQ(P.x[0][0], 0.02);
    EXPECT_EQ(P.x[0][1], 0.03);
    EXPECT_EQ(P.v[0][2], 1.0);
    // and it is written inside the mesh
    writeDemCloud(c.mesh(), "demCloud", cloud.columns());
}
