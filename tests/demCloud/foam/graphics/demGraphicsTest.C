// The solver's side of the graphic process: frames round-trip through their
// file format; a stalled writer makes the solver coalesce frames (counted)
// and never wait; bad 'graphics' entries name the file, the keyword and the
// allowed values (a colour must name a species); a run hands over a frame
// every interval with the solver's particle count and ends with its end marker.
#include "../demFoamTestSupport.H"
#include "demGraphicsFrame.H"
#include "demGraphicsSpool.H"
#include "demGraphicsSettings.H"
#include "demCloud.H"
#include "OSspecific.H"

#include <chrono>
#include <cstdlib>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

using namespace Foam;

namespace
{

demGraphicsFrame sampleFrame(std::int64_t index)
{
    demGraphicsFrame f;
    f.rank = 1;
    f.nRanks = 2;
    f.index = index;
    f.step = 100*index;
    f.time = 1e-3*index;
    f.nGlobal = 5;
    for (int i = 0; i < 3; ++i)
    {
        for (int k = 0; k < 3; ++k)
        {
            f.position.push_back(0.01*i + k);
            f.U.push_back(-0.5*i + k);
            f.omega.push_back(2.0*i - k);
        }
        f.d.push_back(3.3e-3);
        f.speciesId.push_back(i % 2);
        f.origProcId.push_back(1);
        f.origId.push_back(10 + i);
    }
    f.sliceCentre = {0, 0.1, 0.2};
    f.sliceU = {1, 2, 3};
    f.sliceAlpha = {0.6};
    return f;
}

} // End anonymous namespace


TEST(demGraphicsFrame, roundTripsThroughItsFileAndLeavesNoTemporaryFile)
{
    char tmpl[] = "/tmp/demGraphicsFrame-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    const std::string dir(tmpl);
    const demGraphicsFrame f = sampleFrame(42);
    ASSERT_TRUE(writeDemGraphicsFrame(dir, f));
    const std::string name = demGraphicsFrameName(42, 1);
    EXPECT_EQ(name, "frame_00000042.p1.bin");
    demGraphicsFrame g;
    ASSERT_TRUE(readDemGraphicsFrame(dir + "/" + name, g));
    EXPECT_EQ(g.rank, 1);
    EXPECT_EQ(g.nRanks, 2);
    EXPECT_EQ(g.index, 42);
    EXPECT_EQ(g.step, 4200);
    EXPECT_EQ(g.time, f.time);
    EXPECT_EQ(g.nGlobal, 5);
    EXPECT_EQ(g.position, f.position);
    EXPECT_EQ(g.d, f.d);
    EXPECT_EQ(g.U, f.U);
    EXPECT_EQ(g.omega, f.omega);
    EXPECT_EQ(g.speciesId, f.speciesId);
    EXPECT_EQ(g.origId, f.origId);
    EXPECT_EQ(g.sliceU, f.sliceU);
    EXPECT_EQ(g.sliceAlpha, f.sliceAlpha);
    // only the frame: the temporary file was renamed onto it
    EXPECT_EQ(readDir(dir, fileName::FILE).size(), 1) << dir;
    EXPECT_FALSE(readDemGraphicsFrame(dir + "/missing.bin", g));
    rmDir(dir);
}


TEST(demGraphicsSpool, stalledWriterCoalescesFramesAndTheSolverNeverWaits)
{
    // the sink stands for a disk or consumer that stalls until released
    std::mutex m;
    std::condition_variable cv;
    bool entered = false, release = false;
    std::vector<std::int64_t> written;
    demGraphicsSpool spool
    (
        [&](const demGraphicsFrame& f)
        {
            std::unique_lock<std::mutex> lock(m);
            entered = true;
            cv.notify_all();
            cv.wait(lock, [&] { return release; });
            written.push_back(f.index);
            return true;
        }
    );

    double slowest = 0;
    for (std::int64_t k = 0; k < 6; ++k)
    {
        spool.fill() = sampleFrame(k);
        const auto t0 = std::chrono::steady_clock::now();
        spool.submit();
        slowest = std::max
        (
            slowest,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
        );
        if (k == 0)
        {
            // the writer has taken frame 0 and blocks in the sink
            std::unique_lock<std::mutex> lock(m);
            cv.wait(lock, [&] { return entered; });
        }
    }
    // a submit is a swap under a mutex: microseconds, even with the writer
    // stalled; one that waited for the writer would never return (the sink
    // is held until the release below), so the bound only has to exceed a
    // descheduling on a loaded machine
    EXPECT_LT(slowest, 0.5);
    EXPECT_EQ(spool.count().submitted, 6);
    EXPECT_EQ(spool.count().coalesced, 4);     // frames 1..4 were replaced
    EXPECT_EQ(spool.count().written, 0);
    {
        std::lock_guard<std::mutex> lock(m);
        release = true;
    }
    cv.notify_all();
    spool.flush();
    EXPECT_EQ(spool.count().written, 2);
    EXPECT_EQ(written, (std::vector<std::int64_t>{0, 5}));   // the newest won
}


TEST(demGraphicsSettings, badEntriesNameTheKeywordAndTheAllowedValues)
{
    const wordList species({"N3", "A3"});
    struct badCase { std::string entries, expect; };
    for (const badCase& b :
    {
        badCase{"interval 2.5;", "Keyword 'interval' = 2.5 is out of range: allowed a whole number"},
        badCase{"interval 0;", "Keyword 'interval' = 0 is out of range"},
        badCase{"interval 100; timeInterval 0.01;", "not both"},
        badCase{"timeInterval -1;", "Keyword 'timeInterval' = -1 is out of range"},
        badCase{"axis w;", "Keyword 'axis' = w is not allowed; allowed: 3(x y z)"},
        badCase{"outline sphere;", "allowed: 2(cylinder box)"},
        badCase{"sliceNormal (0 0 0);", "Keyword 'sliceNormal'"},
        badCase{"colours { A3 (2 0 0); }", "Keyword 'A3' = (2 0 0) is out of range"},
        badCase{"intreval 100;", "unknown keyword 'intreval' (did you mean 'interval'?)"},
        // a colour of no species would never be drawn
        badCase{"colours { N3 (1 0 0); A33 (0 0 1); }",
                "graphics colours: 'A33' is not a species (did you mean 'A3'?); species: N3 A3"},
        badCase{"colours { glass (0 0 1); }", "graphics colours: 'glass' is not a species; species: N3 A3"},
    })
    {
        const dictionary d = demTest::dictFromString(b.entries);
        const std::string msg = demTest::fatalMessage([&] { readDemGraphicsSettings(d, species); });
        EXPECT_NE(msg.find(b.expect), std::string::npos) << b.entries << ": " << msg;
    }
    const demGraphicsSettings s = readDemGraphicsSettings(demTest::dictFromString(""), species);
    EXPECT_EQ(s.interval, 100);
    EXPECT_EQ(s.timeInterval, 0);
    EXPECT_EQ(s.axis, "z");
    const demGraphicsSettings c = readDemGraphicsSettings
    (
        demTest::dictFromString("colours { A3 (0 0 1); N3 (1 0 0); }"), species
    );
    EXPECT_EQ(c.colours.size(), 2);
    EXPECT_EQ(c.colours["A3"], vector(0, 0, 1));
}


TEST(demCloud, graphicsColourOfNoSpeciesIsRefused)
{
    auto c = demTest::meshedDemBox();
    ASSERT_EQ(c->run("demInsertParticles"), 0);
    ASSERT_EQ
    (
        c->run("echo 'graphics { colours { N4 (1 0 0); } }' >> constant/demCloudProperties"),
        0
    );
    const std::string msg = demTest::fatalMessage([&] { demCloud cloud(c->mesh()); });
    EXPECT_NE(msg.find("graphics colours: 'N4' is not a species (did you mean 'N3'?); "
        "species: N3 A3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("demCloudProperties"), std::string::npos) << msg;
}


TEST(demCloud, graphicsFramesEveryIntervalWithTheSolversCount)
{
    auto c = demTest::meshedDemBox();
    ASSERT_EQ(c->run("demInsertParticles"), 0);
    ASSERT_EQ
    (
        c->run("echo 'graphics { interval 200; outline box; }' >> constant/demCloudProperties"),
        0
    );
    const std::string spool = c->dir() + "/postProcessing/demGraphics/frames";
    Time& runTime = c->runTime();
    {
        demCloud cloud(c->mesh());
        runTime.setDeltaT(1e-3);        // 100 DEM steps per case step
        for (int k = 0; k < 10; ++k)
        {
            ++runTime;
            cloud.evolve();
        }
    }
    // the start, then every 200 steps: indices 0..5
    std::set<std::int64_t> indices;
    for (const fileName& f : readDir(spool, fileName::FILE))
    {
        if (f.ext() != "bin") continue;
        demGraphicsFrame g;
        ASSERT_TRUE(readDemGraphicsFrame(spool + "/" + f, g)) << f;
        EXPECT_EQ(g.nParticles(), 300) << f;
        EXPECT_EQ(g.nGlobal, 300) << f;
        EXPECT_EQ(g.step, 200*g.index) << f;
        EXPECT_EQ(g.nSlice(), 0) << "no liquid in a DEM-only run";
        indices.insert(g.index);
    }
    EXPECT_TRUE(isFile(spool + "/demGraphics.json"));
    std::ifstream end(spool + "/end.p0");
    std::stringstream text;
    text << end.rdbuf();
    // the solver submits a frame at the start and every 200 steps; a frame
    // the writer has not reached when the next arrives is replaced by it
    // (the solver never waits), so on a loaded machine some are coalesced:
    // every frame is written or coalesced, the last one always written
    const auto count = [&](const std::string& key) -> long
    {
        const std::string t = text.str();
        const std::size_t at = t.find("\"" + key + "\": ");
        return at == std::string::npos ? -1 : std::stol(t.substr(at + key.size() + 4));
    };
    EXPECT_EQ(count("submitted"), 6) << text.str();
    EXPECT_EQ(count("written") + count("coalesced"), 6) << text.str();
    EXPECT_EQ(count("written"), long(indices.size())) << text.str();
    EXPECT_EQ(count("failed"), 0) << text.str();
    EXPECT_EQ(count("lastIndex"), 5) << text.str();
    EXPECT_EQ(indices.count(5), 1u) << "the last frame is always written";
    for (const std::int64_t k : indices)
    {
        EXPECT_TRUE(k >= 0 && k <= 5) << "frame index " << k;
    }
}
