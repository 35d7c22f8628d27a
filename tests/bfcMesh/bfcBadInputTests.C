/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Bad input is refused with an OpenFOAM error naming the block, the face
    and the keyword; a diverging elliptic iteration is reported with the
    block and the iteration.
\*---------------------------------------------------------------------------*/

#include "bfcMeshGenerator.H"
#include "bfcTestDicts.H"

#include <gtest/gtest.h>

#include <functional>

using namespace Foam;

namespace
{

//- The message of the Foam::error thrown by f ("" if none)
std::string errorOf(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const Foam::error& e)
    {
        return e.message();
    }
    return "";
}

std::string generate(const std::string& text)
{
    return errorOf([&]()
    {
        bfc::meshGenerator gen(bfcTest::toDict(text));
        gen.algebraic();
        gen.elliptic(false);
    });
}

#define EXPECT_HAS(msg, part) \
    EXPECT_NE((msg).find(part), std::string::npos) << "message: " << (msg)

const std::string allWalls =
    "walls { type wall; faces ((0 6 9 3) (4 5 11 10) (0 1 7 6) (1 4 10 7)"
    " (3 9 8 2) (2 8 11 5) (0 3 2 1) (1 2 5 4) (6 7 8 9) (7 10 11 8)); }\n";

} // End anonymous namespace


TEST(bfcBadInput, goodBoxesPass)
{
    EXPECT_EQ(generate(bfcTest::twoBoxes()), "");
}


TEST(bfcBadInput, invertedBlock)
{
    const std::string msg = generate(bfcTest::twoBoxes
    (
        "left  { vertices (1 0 3 2 7 6 9 8); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n"
    ));
    EXPECT_HAS(msg, "block left");
    EXPECT_HAS(msg, "inverted");
    EXPECT_HAS(msg, "'vertices'");
}


TEST(bfcBadInput, degenerateBlock)
{
    const std::string msg = generate(bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 8); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n"
    ));
    EXPECT_HAS(msg, "block left");
    EXPECT_HAS(msg, "degenerate");
    EXPECT_HAS(msg, "'vertices'");

    // flat: a corner on the plane of its neighbours
    std::string flat = bfcTest::twoBoxes();
    flat.replace(flat.find("(0 1 1) (2 0 1)"), 15, "(0.5 0.5 1) (2 0 1)");
    const std::string msg2 = generate(flat);
    EXPECT_HAS(msg2, "degenerate");
    EXPECT_HAS(msg2, "block left");
}


TEST(bfcBadInput, missingPatch)
{
    std::string patches = allWalls;
    patches.replace(patches.find("(4 5 11 10) "), 12, "");
    const std::string msg = generate(bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n",
        patches
    ));
    EXPECT_HAS(msg, "block right face xMax");
    EXPECT_HAS(msg, "in no patch");
    EXPECT_HAS(msg, "'patches'");
}


TEST(bfcBadInput, misspeltKeywordsAreRefused)
{
    // top level: a near-miss of a keyword is refused, a macro of the user's
    // (a word like no keyword) is not
    std::string msg = generate(bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n",
        allWalls, "convertToMeter 0.001;\nnCellsAlongTheAxis 36;\n"
    ));
    EXPECT_HAS(msg, "unknown keyword 'convertToMeter' (did you mean 'convertToMeters'?)");
    EXPECT_EQ(generate(bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n",
        allWalls, "nCellsAlongTheAxis 36;\n"
    )), "");
    // a block and the elliptic settings take only their own keywords
    msg = generate(bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); gradng (1 1 1); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n",
        allWalls
    ));
    EXPECT_HAS(msg, "block left: unknown keyword 'gradng' (did you mean 'grading'?)");
    msg = generate(bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n",
        allWalls, "elliptic { maxIters 10; }\n"
    ));
    EXPECT_HAS(msg, "elliptic: unknown keyword 'maxIters' (did you mean 'maxIter'?)");

    // a patch, an edge and a surface take only what their type reads: a
    // misspelt 'project' would leave the patch unprojected without a word
    const std::string blocks =
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n";
    std::string patches = allWalls;
    patches.replace(patches.find("type wall;"), 10, "type wall; projct drum;");
    msg = generate(bfcTest::twoBoxes
    (
        blocks, patches,
        "surfaces { drum { type cylinder; point1 (0 0 0); point2 (0 0 1); radius 2; } }\n"
    ));
    EXPECT_HAS(msg, "patch walls: unknown keyword 'projct' (did you mean 'project'?)");
    EXPECT_HAS(msg, "faces");
    patches = allWalls;
    patches.replace(patches.find("type wall;"), 10, "type wall; neighbourPatch walls;");
    msg = generate(bfcTest::twoBoxes(blocks, patches));
    EXPECT_HAS(msg, "patch walls: unknown keyword 'neighbourPatch'");
    msg = generate(bfcTest::twoBoxes
    (
        blocks, allWalls,
        "edges { e0 { type arc; vertices (0 1); piont (0.5 -0.2 0); } }\n"
    ));
    EXPECT_HAS(msg, "edge e0: unknown keyword 'piont' (did you mean 'point'?)");
    msg = generate(bfcTest::twoBoxes
    (
        blocks, allWalls,
        "edges { e0 { type spline; vertices (0 1); points ((0.5 -0.1 0)); point (0 0 0); } }\n"
    ));
    EXPECT_HAS(msg, "edge e0: unknown keyword 'point' (did you mean 'points'?)");
    msg = generate(bfcTest::twoBoxes
    (
        blocks, allWalls,
        "surfaces { drum { type cylinder; point1 (0 0 0); point2 (0 0 1); raduis 2; } }\n"
    ));
    EXPECT_HAS(msg, "surface drum: unknown keyword 'raduis' (did you mean 'radius'?)");
    msg = generate(bfcTest::twoBoxes
    (
        blocks, allWalls,
        "surfaces { top { type plane; point (0 0 1); normal (0 0 1); slid no; } }\n"
    ));
    EXPECT_HAS(msg, "surface top: unknown keyword 'slid' (did you mean 'slide'?)");
}


TEST(bfcBadInput, nonMatchingSharedFace)
{
    // 'right' uses its own copies (12..15) of the shared vertices
    std::string text = bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); }\n"
        "right { vertices (12 4 5 13 14 10 11 15); cells (4 4 4); }\n",
        "walls { type wall; faces ((0 6 9 3) (4 5 11 10) (0 1 7 6) (12 4 10 14)"
        " (3 9 8 2) (13 15 11 5) (0 3 2 1) (12 13 5 4) (6 7 8 9) (14 10 11 15)); }\n"
    );
    text.replace(text.find("(2 1 1));"), 9, "(2 1 1) (1 0 0) (1 1 0) (1 0 1) (1 1 1));");
    const std::string msg = generate(text);
    EXPECT_HAS(msg, "non-matching shared face");
    EXPECT_HAS(msg, "block left face xMax");
    EXPECT_HAS(msg, "block right face xMin");
    EXPECT_HAS(msg, "'vertices'");
}


TEST(bfcBadInput, sharedFaceWithDisagreeingGrading)
{
    const std::string msg = generate(bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); grading (1 3 1); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n"
    ));
    EXPECT_HAS(msg, "non-matching shared face");
    EXPECT_HAS(msg, "block left face xMax");
    EXPECT_HAS(msg, "'grading'");
}


TEST(bfcBadInput, cellCountsDisagreeAcrossInterface)
{
    const std::string msg = generate(bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 5 4); }\n"
    ));
    EXPECT_HAS(msg, "cell counts disagree");
    EXPECT_HAS(msg, "block left face xMax");
    EXPECT_HAS(msg, "block right face xMin");
    EXPECT_HAS(msg, "'cells'");
}


TEST(bfcBadInput, unknownSurfaceType)
{
    const std::string msg = generate(bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n",
        allWalls,
        "surfaces { ball { type sphere; centre (0 0 0); radius 1; } }\n"
    ));
    EXPECT_HAS(msg, "surface ball");
    EXPECT_HAS(msg, "'type'");
    EXPECT_HAS(msg, "sphere");
    EXPECT_HAS(msg, "cylinder");
    EXPECT_HAS(msg, "plane");
}


TEST(bfcBadInput, unknownEdgeAndPatchTypes)
{
    const std::string blocks =
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n";
    const std::string e = generate(bfcTest::twoBoxes
    (
        blocks, allWalls,
        "edges { e0 { type bezier; vertices (0 1); } }\n"
    ));
    EXPECT_HAS(e, "edge e0");
    EXPECT_HAS(e, "bezier");
    EXPECT_HAS(e, "arc");

    std::string patches = allWalls;
    patches.replace(patches.find("type wall"), 9, "type wal");
    const std::string p = generate(bfcTest::twoBoxes(blocks, patches));
    EXPECT_HAS(p, "patch walls");
    EXPECT_HAS(p, "'type'");
    EXPECT_HAS(p, "cyclic");
}


TEST(bfcBadInput, missingProjectionSurfaceAndCyclicNeighbour)
{
    const std::string blocks =
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n";
    std::string patches = allWalls;
    patches.replace(patches.find("type wall;"), 10, "type wall; project drum;");
    const std::string s = generate(bfcTest::twoBoxes(blocks, patches));
    EXPECT_HAS(s, "patch walls");
    EXPECT_HAS(s, "'project'");
    EXPECT_HAS(s, "drum");

    patches = allWalls;
    patches.replace(patches.find("type wall;"), 10, "type cyclic; neighbourPatch other;");
    const std::string c = generate(bfcTest::twoBoxes(blocks, patches));
    EXPECT_HAS(c, "'neighbourPatch'");
    EXPECT_HAS(c, "other");
}


TEST(bfcBadInput, unknownAttractionFace)
{
    const std::string msg = generate(bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4);"
        " attraction { a { face top; amplitude 0.1; } } }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n"
    ));
    EXPECT_HAS(msg, "block left");
    EXPECT_HAS(msg, "'face'");
    EXPECT_HAS(msg, "xMin");
}


TEST(bfcBadInput, misspeltAttractionKeywordIsRefused)
{
    // a misspelt 'decay' would silently take the default 5
    const std::string msg = generate(bfcTest::twoBoxes
    (
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4);"
        " attraction { a { face xMin; amplitude 0.1; decya 2; } } }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n"
    ));
    EXPECT_HAS(msg, "block left attraction a: unknown keyword 'decya' (did you mean 'decay'?)");
    EXPECT_HAS(msg, "valid keywords: face amplitude decay");
}


TEST(bfcBadInput, divergenceIsReportedNotWritten)
{
    std::string t = bfcTest::oGrid(6, 4, 4);
    t.replace(t.find("relaxation       1.2;"), 21, "relaxation 3;");
    const std::string msg = generate(t);
    EXPECT_HAS(msg, "diverged in block");
    EXPECT_HAS(msg, "at iteration");
    EXPECT_HAS(msg, "'relaxation'");
}


TEST(bfcBadInput, tangledEllipticResultIsRefused)
{
    // far coarser radial cells than the square's: the fixed square corners
    // make the elliptic solution fold; it must be refused, not written
    const std::string t = bfcTest::oGrid(24, 8, 2);
    const std::string msg = generate(t);
    EXPECT_HAS(msg, "tangled block centre");
    EXPECT_HAS(msg, "at iteration");
    EXPECT_HAS(msg, "not written");

    // moving the block edges where two interfaces meet unfolds it
    std::string moved = t;
    moved.replace(moved.find("reportInterval"), 14, "moveBlockEdges true; reportInterval");
    bfc::meshGenerator gen(bfcTest::toDict(moved));
    gen.algebraic();
    EXPECT_NO_THROW(gen.elliptic(false));
    for (const bfc::block& b : gen.blocks())
    {
        EXPECT_GT(bfc::minJacobian(b), 0.8) << "block " << b.name();
    }
}
