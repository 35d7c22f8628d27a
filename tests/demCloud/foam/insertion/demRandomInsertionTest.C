// Random insertion: the asked numbers, no overlap, inside the region,
// repeatable from the seed; impossible requests stop with a clear error.
#include "../demFoamTestSupport.H"
#include "demRandomInsertion.H"
#include "demFileInsertion.H"
#include "demSpeciesDict.H"

using namespace Foam;

namespace
{

struct inserted
{
    std::unique_ptr<demTest::foamCase> c;
    demParticleColumns p;
};

inserted insertInDemBox(const std::string& insertionText)
{
    inserted r{demTest::meshedDemBox(), {}};
    IOdictionary props
    (
        IOobject("demCloudProperties", r.c->runTime().constant(), r.c->mesh(),
                 IOobject::MUST_READ)
    );
    const auto species = readDemSpeciesList(props);
    const dictionary insertion = insertionText.empty()
        ? props.subDict("insertion")
        : demTest::dictFromString(insertionText);
    r.p = insertDemParticlesRandomly(r.c->mesh(), insertion, species);
    return r;
}

} // End anonymous namespace


TEST(demRandomInsertion, placesTheRequestedParticlesWithoutOverlap)
{
    const inserted r = insertInDemBox("");
    const demParticleColumns& p = r.p;
    ASSERT_EQ(p.size(), 300);

    label n0 = 0, n1 = 0;
    for (label i = 0; i < p.size(); ++i)
    {
        (p.speciesId[i] == 0 ? n0 : n1)++;
        EXPECT_DOUBLE_EQ(p.d[i], 3.3e-3);
        const scalar rad = 0.5*p.d[i];
        // inside the fixture's box region, sphere included
        EXPECT_GE(p.position[i].x() - rad, 0.002 - 1e-15);
        EXPECT_LE(p.position[i].y() + rad, 0.030 + 1e-15);
        EXPECT_GE(p.position[i].z() - rad, 0.002 - 1e-15);
        for (label j = 0; j < i; ++j)
        {
            EXPECT_GE(mag(p.position[i] - p.position[j]), rad + 0.5*p.d[j])
                << "particles " << i << " and " << j << " overlap";
        }
    }
    EXPECT_EQ(n0, 150);
    EXPECT_EQ(n1, 150);
    // origId is the insertion index: unique and dense
    labelList ids(p.origId);
    Foam::sort(ids);
    forAll(ids, i) EXPECT_EQ(ids[i], i);
}


TEST(demRandomInsertion, sameSeedSameParticlesOtherSeedOthers)
{
    const std::string base =
        "region { type box; min (0.002 0.002 0.002); max (0.048 0.030 0.088); }"
        " particles { N3 50; A3 50; }";
    const inserted a = insertInDemBox("seed 7; " + base);
    const inserted b = insertInDemBox("seed 7; " + base);
    const inserted c = insertInDemBox("seed 8; " + base);
    ASSERT_EQ(a.p.size(), b.p.size());
    scalar maxDiffSame = 0, maxDiffOther = 0;
    for (label i = 0; i < a.p.size(); ++i)
    {
        maxDiffSame = max(maxDiffSame, mag(a.p.position[i] - b.p.position[i]));
        maxDiffOther = max(maxDiffOther, mag(a.p.position[i] - c.p.position[i]));
    }
    EXPECT_EQ(maxDiffSame, 0);
    EXPECT_GT(maxDiffOther, 1e-3);
}


TEST(demRandomInsertion, cylinderRegionKeepsSpheresInside)
{
    const inserted r = insertInDemBox
    (
        "seed 3; region { type cylinder; p1 (0.025 0.025 0.001);"
        " p2 (0.025 0.025 0.089); radius 0.024; } particles { N3 100; A3 100; }"
    );
    ASSERT_EQ(r.p.size(), 200);
    for (label i = 0; i < r.p.size(); ++i)
    {
        const vector& x = r.p.position[i];
        const scalar rho = std::hypot(x.x() - 0.025, x.y() - 0.025);
        EXPECT_LE(rho + 0.5*r.p.d[i], 0.024 + 1e-15);
    }
}


TEST(demRandomInsertion, regionOutsideTheMeshIsRefused)
{
    std::string msg = demTest::fatalMessage([] {
        insertInDemBox
        (
            "region { type box; min (0.002 0.002 0.002); max (0.06 0.03 0.05); }"
            " particles { N3 100; }"
        );
    });
    EXPECT_NE(msg.find("not inside the mesh"), std::string::npos) << msg;
}


TEST(demRandomInsertion, impossibleRequestsAreRefused)
{
    // far more particles than a random packing can hold
    std::string msg = demTest::fatalMessage([] {
        insertInDemBox
        (
            "maxAttemptsPerParticle 200; region { type box; min (0.002 0.002 0.002);"
            " max (0.012 0.012 0.012); } particles { N3 200; }"
        );
    });
    EXPECT_NE(msg.find("without overlap"), std::string::npos) << msg;

    msg = demTest::fatalMessage([] {
        insertInDemBox("region { type sphere; } particles { N3 1; }");
    });
    EXPECT_NE(msg.find("allowed: box cylinder"), std::string::npos) << msg;

    msg = demTest::fatalMessage([] {
        insertInDemBox
        (
            "region { type box; min (0.002 0.002 0.002); max (0.048 0.030 0.088); }"
            " particles { N9 10; }"
        );
    });
    EXPECT_NE(msg.find("Unknown species 'N9'"), std::string::npos) << msg;
}


TEST(demRandomInsertion, misspeltKeywordsAreRefused)
{
    // the insertion and its region: a misspelt seed or bound would silently
    // take a default or fail as a missing keyword
    struct badCase { std::string text, expect; };
    for (const badCase& b :
    {
        badCase{"seeed 3; region { type box; min (0.002 0.002 0.002); max (0.048 0.030 0.088); }"
                " particles { N3 1; }",
                "insertion type random: unknown keyword 'seeed' (did you mean 'seed'?); valid "
                "keywords: type region particles seed U UFluctuation maxAttemptsPerParticle"},
        badCase{"region { type box; min (0.002 0.002 0.002); mx (0.048 0.030 0.088); }"
                " particles { N3 1; }",
                "insertion region box: unknown keyword 'mx' (did you mean 'max'?)"},
        badCase{"region { type cylinder; p1 (0.025 0.025 0.01); p2 (0.025 0.025 0.08);"
                " raduis 0.01; } particles { N3 1; }",
                "insertion region cylinder: unknown keyword 'raduis' (did you mean 'radius'?)"},
        badCase{"type file; file \"x.csv\"; overlapTolerence 0.1;",
                "insertion type file: unknown keyword 'overlapTolerence' (did you mean "
                "'overlapTolerance'?)"},
        badCase{"type case; case \"..\"; translat (0 0 0);",
                "insertion type case: unknown keyword 'translat' (did you mean 'translate'?)"},
    })
    {
        auto c = demTest::meshedDemBox();
        IOdictionary props
        (
            IOobject("demCloudProperties", c->runTime().constant(), c->mesh(),
                     IOobject::MUST_READ)
        );
        const auto species = readDemSpeciesList(props);
        const dictionary insertion = demTest::dictFromString(b.text);
        const std::string msg = demTest::fatalMessage([&]
        {
            insertDemParticles(c->mesh(), insertion, species);
        });
        EXPECT_NE(msg.find(b.expect), std::string::npos) << b.text << ": " << msg;
    }
}
