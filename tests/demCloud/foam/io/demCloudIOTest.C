// Lagrangian I/O of DEM particles: a written cloud reads back unchanged, in
// the standard layout; a particle outside the mesh is refused, never dropped.
#include "../demFoamTestSupport.H"
#include "demCloudIO.H"
#include "OSspecific.H"

using namespace Foam;

TEST(demCloudIO, roundTripKeepsEveryQuantity)
{
    auto c = demTest::meshedDemBox();
    fvMesh& mesh = c->mesh();

    demParticleColumns out;
    out.append(vector(0.01, 0.02, 0.03), vector(1, 2, 3), vector(-4, 5, 6), 3.3e-3, 0, 0, 7);
    out.append(vector(0.04, 0.04, 0.08), vector(0, 0, -1), vector(0, 0, 0), 6.4e-3, 1, 3, 2);
    out.append(vector(0.025, 0.001, 0.045), vector(0, 0, 0), vector(10, 0, 0), 3.3e-3, 1, 0, 11);

    writeDemCloud(mesh, "demCloud", out);

    const fileName dir = c->dir() + "/0/lagrangian/demCloud";
    for (const char* f : {"positions", "origId", "origProcId", "d", "U", "omega", "speciesId"})
    {
        EXPECT_TRUE(isFile(dir/f)) << "missing " << dir/f;
    }

    const demParticleColumns in = readDemCloud(mesh, "demCloud");
    ASSERT_EQ(in.size(), out.size());
    for (label i = 0; i < out.size(); ++i)
    {
        EXPECT_LT(mag(in.position[i] - out.position[i]), 1e-15) << i;
        EXPECT_EQ(in.U[i], out.U[i]);
        EXPECT_EQ(in.omega[i], out.omega[i]);
        EXPECT_EQ(in.d[i], out.d[i]);
        EXPECT_EQ(in.speciesId[i], out.speciesId[i]);
        EXPECT_EQ(in.origProcId[i], out.origProcId[i]);
        EXPECT_EQ(in.origId[i], out.origId[i]);
    }
}


TEST(demCloudIO, absentCloudReadsAsEmpty)
{
    auto c = demTest::meshedDemBox();
    EXPECT_EQ(readDemCloud(c->mesh(), "noSuchCloud").size(), 0);
}


TEST(demCloudIO, particleOutsideTheMeshIsAFatalError)
{
    auto c = demTest::meshedDemBox();
    demParticleColumns out;
    out.append(vector(0.01, 0.01, 0.01), Zero, Zero, 1e-3, 0, 0, 0);
    out.append(vector(0.2, 0.01, 0.01), Zero, Zero, 1e-3, 0, 0, 42);

    const std::string msg =
        demTest::fatalMessage([&] { writeDemCloud(c->mesh(), "demCloud", out); });
    EXPECT_NE(msg.find("outside the mesh"), std::string::npos) << msg;
    EXPECT_NE(msg.find("origId 42"), std::string::npos) << msg;
}
