// The empty bins of a mesh never hold a point that the mesh's point location
// (findCell, CELL_TETS) finds: the void fraction skips the tree search for
// points there, so the shortcut must not change a single cell. Checked on the
// curved body-fitted pipe of bfcMesh, where points outside the wall lie inside
// the mesh's bounding box, and at the ends.
#include "demTestCase.H"
#include "demCellBins.H"
#include "Random.H"
#include "fvMesh.H"
#include "volMesh.H"

#include <sstream>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace Foam;

TEST(demCellBins, neverRejectsAPointInACellAndRejectsMostOutside)
{
    demTest::foamCase c("bfcPipeLaminar");
    ASSERT_EQ(c.run("bfcMesh"), 0);
    const fvMesh& mesh = c.mesh();
    demCellBins bins;
    EXPECT_TRUE(bins.mayContain(point::zero)) << "an unbuilt grid must not reject";
    bins.build(mesh);
    ASSERT_TRUE(bins.built());

    // random points in a box 30 % wider than the mesh's, and points near
    // the cells' faces (within a fraction of a cell of a face centre), where
    // a bin boundary error would show
    const boundBox bb(mesh.points(), false);
    const vector span = bb.span();
    Random rnd(2026);
    label inside = 0, outside = 0, rejected = 0;
    auto check = [&](const point& p)
    {
        const label cell = mesh.findCell(p, polyMesh::CELL_TETS);
        if (cell >= 0)
        {
            ++inside;
            EXPECT_TRUE(bins.mayContain(p))
                << "point (" << p.x() << " " << p.y() << " " << p.z() << ") of cell " << cell
                << " rejected";
        }
        else
        {
            ++outside;
            rejected += !bins.mayContain(p);
        }
    };
    for (label k = 0; k < 20000; ++k)
    {
        const vector u = rnd.sample01<vector>();
        check(bb.min() - 0.15*span + cmptMultiply(u, 1.3*span));
    }
    const scalar h = std::cbrt(gAverage(mesh.V()));
    forAll(mesh.faceCentres(), f)
    {
        const vector u = rnd.sample01<vector>() - 0.5*vector::one;
        check(mesh.faceCentres()[f] + 0.2*h*u);
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 1000);
    // what the shortcut is for: most points outside the cells never reach
    // the tree (the box corners beyond the round wall, beyond the ends)
    EXPECT_GT(rejected, outside/2) << rejected << " of " << outside << " outside points rejected";

    // far away: rejected; not a number: searched as before
    EXPECT_FALSE(bins.mayContain(bb.max() + span));
    const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
    EXPECT_TRUE(bins.mayContain(point(nan, 0, 0)));
}
