// demSnapshotWriter: every call writes a .vtp with all particles and their
// fields and lists it, with its time, in the .pvd; a writer built for a
// restart keeps the older snapshots and continues their numbering. With
// pvpython and xvfb-run installed, ParaView reads the collection back.
#include "demPostTestSupport.H"
#include "demSnapshotWriter.H"
#include "OSspecific.H"

#include <cstdlib>
#include <string>

using namespace Foam;

namespace
{

demParticleColumns threeParticles(scalar shift)
{
    demParticleColumns p;
    p.append(vector(0.01, 0.02, 0.03 + shift), vector(1, 2, 3), Zero, 3.3e-3, 0, 0, 7);
    p.append(vector(0.02, 0.02, 0.03 + shift), vector(0, 0, -1), Zero, 6.4e-3, 1, 1, 8);
    p.append(vector(0.03, 0.02, 0.03 + shift), vector(0, 0, 0), Zero, 3.3e-3, 1, 0, 9);
    return p;
}


size_t count(const std::string& text, const std::string& what)
{
    size_t n = 0;
    for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
    return n;
}


bool haveParaView()
{
    return std::system("command -v pvpython >/dev/null 2>&1 && command -v xvfb-run >/dev/null 2>&1") == 0;
}

} // End anonymous namespace


TEST(demSnapshotWriter, writesVtpFilesAndACollection)
{
    demTest::temporaryCase tmp("demAnalysisBox");
    const fileName dir = fileName(tmp.dir())/"VTK"/"demSnapshots";
    {
        demSnapshotWriter w(dir, "demCloud");
        EXPECT_EQ(w.write(threeParticles(0), 0.001), fileName("demCloud_000000.vtp"));
        EXPECT_EQ(w.write(threeParticles(0.01), 0.002), fileName("demCloud_000001.vtp"));
        EXPECT_EQ(w.size(), 2);
        EXPECT_EQ(w.collectionFile(), dir/"demCloud.pvd");
    }
    const std::string vtp = demTest::readFile(dir/"demCloud_000001.vtp");
    EXPECT_NE(vtp.find("NumberOfPoints=\"3\""), std::string::npos) << vtp;
    EXPECT_NE(vtp.find("NumberOfVerts=\"3\""), std::string::npos);
    for (const char* f : {"\"d\"", "\"U\"", "\"speciesId\"", "\"origId\"", "\"origProcId\""})
    {
        EXPECT_NE(vtp.find(std::string("Name=") + f), std::string::npos) << f;
    }
    EXPECT_NE(vtp.find("0.03 0.02 0.04"), std::string::npos) << "the shifted position";
    EXPECT_NE(vtp.find("\n7 8 9"), std::string::npos) << "origId";

    const std::string pvd = demTest::readFile(dir/"demCloud.pvd");
    EXPECT_EQ(count(pvd, "<DataSet"), 2u) << pvd;
    EXPECT_NE(pvd.find("timestep=\"0.002\""), std::string::npos) << pvd;

    // Restart at t = 0.0015: the first snapshot stays, the second is replaced
    {
        demSnapshotWriter w(dir, "demCloud", 0.0015);
        EXPECT_EQ(w.size(), 1);
        EXPECT_EQ(w.write(threeParticles(0.02), 0.0016), fileName("demCloud_000001.vtp"));
        EXPECT_EQ(w.write(threeParticles(0.03), 0.0017), fileName("demCloud_000002.vtp"));
    }
    const std::string pvd2 = demTest::readFile(dir/"demCloud.pvd");
    EXPECT_EQ(count(pvd2, "<DataSet"), 3u) << pvd2;
    EXPECT_EQ(pvd2.find("timestep=\"0.002\""), std::string::npos) << pvd2;
    EXPECT_NE(pvd2.find("timestep=\"0.0017\""), std::string::npos) << pvd2;

    // An empty processor writes a valid empty piece
    {
        demSnapshotWriter w(dir, "empty");
        w.write(demParticleColumns(), 0);
    }
    EXPECT_NE(demTest::readFile(dir/"empty_000000.vtp").find("NumberOfPoints=\"0\""), std::string::npos);

    if (!haveParaView())
    {
        // a failure, not a skip (CTest counts a skipped GoogleTest as passed); a
        // machine without ParaView may ask for the skip
        const char* allow = std::getenv("DEM_ALLOW_SKIP");
        if (allow && std::string(allow) == "1")
        {
            GTEST_SKIP() << "pvpython or xvfb-run missing: ParaView read-back not checked";
        }
        FAIL() << "pvpython or xvfb-run missing (apt-get install python3-paraview xvfb; "
                  "etc/scripts/installPrerequisites installs them): ParaView read-back "
                  "not checked (DEM_ALLOW_SKIP=1 skips it instead)";
    }
    std::ofstream(dir/"check.py")
        << "from paraview.simple import *\n"
        << "r = PVDReader(FileName='" << (dir/"demCloud.pvd").c_str() << "')\n"
        << "print('times', list(r.TimestepValues))\n"
        << "r.UpdatePipeline(0.0017)\n"
        << "from paraview import servermanager as sm\n"
        << "d = sm.Fetch(r)\n"
        << "d = d.GetBlock(0) if d.IsA('vtkMultiBlockDataSet') else d\n"
        << "pd = d.GetPointData()\n"
        << "print('points', d.GetNumberOfPoints())\n"
        << "print('arrays', sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())))\n"
        << "print('z0', d.GetPoint(0)[2])\n";
    ASSERT_EQ(demTest::runIn(dir, "xvfb-run -a pvpython check.py", "log.pvpython"), 0)
        << demTest::readFile(dir/"log.pvpython");
    const std::string log = demTest::readFile(dir/"log.pvpython");
    EXPECT_NE(log.find("times [0.001, 0.0016, 0.0017]"), std::string::npos) << log;
    EXPECT_NE(log.find("points 3"), std::string::npos) << log;
    EXPECT_NE(log.find("arrays ['U', 'd', 'origId', 'origProcId', 'speciesId']"), std::string::npos) << log;
    EXPECT_NE(log.find("z0 0.06"), std::string::npos) << log;
}
