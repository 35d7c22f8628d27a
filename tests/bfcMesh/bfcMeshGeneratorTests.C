/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Tests of the whole bfcMesh pipeline on the tutorials' cylinders: volume
    convergence, elliptic convergence, conformal interfaces, quality gain,
    decomposition and cyclic ends.
\*---------------------------------------------------------------------------*/

#include "bfcMeshGenerator.H"
#include "bfcDecomposition.H"
#include "bfcTestDicts.H"
#include "mathematicalConstants.H"
#include "cyclicPolyPatch.H"

#include <gtest/gtest.h>

using namespace Foam;

namespace
{

const scalar exactVolume =
    constant::mathematical::pi*sqr(0.05)*0.09/4;

IOobject memIO(Time& t)
{
    return IOobject
    (
        polyMesh::defaultRegion, t.constant(), t,
        IOobject::NO_READ, IOobject::NO_WRITE, false
    );
}

} // End anonymous namespace


TEST(bfcMeshGenerator, cylinderVolumeConvergesAtSecondOrder)
{
    demTest::foamCase c("bfcEmpty");
    const label ns[3] = {4, 8, 16};
    scalar errAlg[3], errEll[3];
    for (label r = 0; r < 3; ++r)
    {
        const dictionary d = bfcTest::toDict(bfcTest::oGrid(ns[r], ns[r]/2, 2));
        bfc::meshGenerator gen(d);
        gen.algebraic();
        errAlg[r] = mag(bfc::overall(gen.quality(memIO(c.runTime()))).volume - exactVolume)/exactVolume;
        gen.elliptic(false);
        errEll[r] = mag(bfc::overall(gen.quality(memIO(c.runTime()))).volume - exactVolume)/exactVolume;
    }
    for (label r = 1; r < 3; ++r)
    {
        const scalar pAlg = std::log2(errAlg[r - 1]/errAlg[r]);
        const scalar pEll = std::log2(errEll[r - 1]/errEll[r]);
        EXPECT_GT(pAlg, 1.8) << "algebraic, n = " << ns[r];
        EXPECT_GT(pEll, 1.8) << "elliptic, n = " << ns[r];
    }
    EXPECT_LT(errEll[2], 2e-3);
}


TEST(bfcEllipticSolver, residualFallsByThreeDecades)
{
    demTest::foamCase c("bfcEmpty");
    const dictionary d = bfcTest::toDict(bfcTest::oGrid(8, 4, 8));
    bfc::meshGenerator gen(d);
    gen.algebraic();
    gen.elliptic(false);
    const DynamicList<scalar>& h = gen.solver().history();
    ASSERT_GT(h.size(), 10);
    EXPECT_TRUE(gen.solver().converged());
    EXPECT_GT(h.first()/h.last(), 1e3);
    EXPECT_LT(h.last(), gen.solver().controls().tolerance);
    // mostly decreasing: every 10th residual below the one 10 earlier
    for (label i = 10; i < h.size(); i += 10)
    {
        EXPECT_LT(h[i], h[i - 10]) << "iteration " << i + 1;
    }
}


TEST(bfcInterfaces, oGridIsConformal)
{
    demTest::foamCase c("bfcEmpty");
    const label n = 6, nr = 4, nz = 5;
    const dictionary d = bfcTest::toDict(bfcTest::oGrid(n, nr, nz));
    bfc::meshGenerator gen(d);
    gen.algebraic();
    gen.elliptic(false);
    autoPtr<polyMesh> m = gen.mesh(memIO(c.runTime()));
    const polyMesh& mesh = m();

    EXPECT_EQ(gen.blockInterfaces().sharedFaces().size(), 8);
    EXPECT_EQ(mesh.nCells(), (n*n + 4*n*nr)*nz);
    EXPECT_EQ(mesh.nPoints(), ((n + 1)*(n + 1) + 4*nr*n)*(nz + 1));

    // every block face is an internal face or in a named patch
    const label nBoundary = 4*n*nz + 2*(n*n + 4*n*nr);
    EXPECT_EQ(mesh.nBoundaryFaces(), nBoundary);
    EXPECT_EQ(2*mesh.nInternalFaces() + nBoundary, 6*mesh.nCells());
    EXPECT_EQ(mesh.boundaryMesh().findPatchID("defaultFaces"), -1);
    EXPECT_EQ(mesh.boundaryMesh()["wall"].size(), 4*n*nz);
    EXPECT_EQ(mesh.cellZones().size(), 5);
    EXPECT_EQ(mesh.cellZones()["east"].size(), n*nr*nz);

    EXPECT_FALSE(mesh.checkMesh(false)) << "checkMesh reports errors";
}


TEST(bfcQuality, ellipticBeatsAlgebraicOnOGrid)
{
    demTest::foamCase c("bfcEmpty");
    const dictionary d = bfcTest::toDict(bfcTest::oGrid(12, 8, 4));
    bfc::meshGenerator gen(d);
    gen.algebraic();
    const bfc::blockQuality alg = bfc::overall(gen.quality(memIO(c.runTime())));
    gen.elliptic(false);
    const bfc::blockQuality ell = bfc::overall(gen.quality(memIO(c.runTime())));

    EXPECT_LT(ell.maxNonOrth, 0.5*alg.maxNonOrth);
    EXPECT_LT(ell.maxWallNonOrth, 0.5*alg.maxWallNonOrth);
    EXPECT_GT(ell.minJacobian, alg.minJacobian);
    EXPECT_GT(ell.minJacobian, 0.5);
}


TEST(bfcDecomposition, oneSubDomainPerProcessor)
{
    const dictionary d = bfcTest::toDict(bfcTest::oGrid(8, 4, 3));
    bfc::meshGenerator gen(d);
    const labelList proc = bfc::cellDecomposition(gen.blocks());
    EXPECT_EQ(gen.description().nSubDomains(), 4);

    labelList count(4, Zero);
    for (const label p : proc) ++count[p];
    for (label p = 0; p < 4; ++p)
    {
        EXPECT_EQ(count[p], proc.size()/4) << "processor " << p;
    }
    // outer block 'east' (block 1) entirely on processor 0
    const label start = 8*8*3;
    for (label c = start; c < start + 4*8*3; ++c)
    {
        ASSERT_EQ(proc[c], 0);
    }
}


TEST(bfcPolyMeshWriter, periodicPipeHasMatchingCyclics)
{
    demTest::foamCase c("bfcEmpty");
    std::string t = bfcTest::tutorialDict("periodicPipeOGrid");
    t = bfcTest::setEntry(t, "n", "6");
    t = bfcTest::setEntry(t, "nr", "3");
    t = bfcTest::setEntry(t, "nz", "4");
    bfc::meshGenerator gen(bfcTest::toDict(t));
    gen.algebraic();
    gen.elliptic(false);
    autoPtr<polyMesh> m = gen.mesh(memIO(c.runTime()));
    const polyBoundaryMesh& bm = m->boundaryMesh();
    const label front = bm.findPatchID("front");
    const label back = bm.findPatchID("back");
    ASSERT_GE(front, 0);
    ASSERT_GE(back, 0);
    ASSERT_TRUE(isA<cyclicPolyPatch>(bm[front]));
    const cyclicPolyPatch& cf = refCast<const cyclicPolyPatch>(bm[front]);
    EXPECT_EQ(cf.neighbPatchID(), back);
    EXPECT_EQ(bm[front].size(), bm[back].size());
    // matched face by face: translated by the pipe length
    const vectorField& Cf = m->faceCentres();
    forAll(bm[front], i)
    {
        const vector d = Cf[bm[back].start() + i] - Cf[bm[front].start() + i];
        ASSERT_NEAR(mag(d - vector(0, 0, 0.09)), 0, 1e-7) << "face " << i;
    }
    EXPECT_FALSE(m->checkMesh(false));
}


TEST(bfcControlFunctions, attractionDrawsLinesToTheFace)
{
    auto firstSpacing = [](const std::string& attraction)
    {
        const dictionary d = bfcTest::toDict
        (
            "vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));"
            "blocks { b { vertices (0 1 2 3 4 5 6 7); cells (10 4 4); " + attraction + " } }"
            "patches { all { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4)"
            " (3 7 6 2) (0 3 2 1) (4 5 6 7)); } }"
            "elliptic { maxIter 500; tolerance 1e-9; controlFunctions none; }"
        );
        bfc::meshGenerator gen(d);
        gen.algebraic();
        gen.elliptic(false);
        const bfc::block& blk = gen.blocks()[0];
        return blk.x(1, 2, 2).x() - blk.x(0, 2, 2).x();
    };
    const scalar plain = firstSpacing("");
    const scalar attracted = firstSpacing
    (
        "attraction { w { face xMin; amplitude 0.3; decay 5; } }"
    );
    EXPECT_NEAR(plain, 0.1, 1e-9);
    EXPECT_LT(attracted, 0.8*plain);
}


TEST(bfcEllipticSolver, convergesToTheConformalAnnulusMap)
{
    // Quarter annulus 1 < r < 2: with P_m = 0 the exact solution of Eq. (1)
    // is the conformal map r = 2^(xi_1/n), theta = pi/2 xi_2/n (ln r and theta
    // are harmonic). Starting from TFI, the elliptic grid must converge to it
    // at second order.
    auto maxError = [](const label n)
    {
        const scalar ratio = std::pow(2.0, (n - 1.0)/n);
        const std::string c = "0.7071067812", c2 = "1.414213562";
        const dictionary d = bfcTest::toDict
        (
            "vertices ((1 0 0) (2 0 0) (0 2 0) (0 1 0)"
            " (1 0 0.2) (2 0 0.2) (0 2 0.2) (0 1 0.2));"
            "blocks { b { vertices (0 1 2 3 4 5 6 7); cells ("
          + std::to_string(n) + " " + std::to_string(n) + " 1); grading ("
          + std::to_string(ratio) + " 1 1); } }"
            "edges {"
            " a0 { type arc; vertices (0 3); point (" + c + " " + c + " 0); }"
            " a1 { type arc; vertices (1 2); point (" + c2 + " " + c2 + " 0); }"
            " a2 { type arc; vertices (4 7); point (" + c + " " + c + " 0.2); }"
            " a3 { type arc; vertices (5 6); point (" + c2 + " " + c2 + " 0.2); } }"
            "surfaces { lo { type plane; point (0 0 0); normal (0 0 1); }"
            " hi { type plane; point (0 0 0.2); normal (0 0 1); } }"
            "patches { walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }"
            " lo { type patch; project lo; faces ((0 3 2 1)); }"
            " hi { type patch; project hi; faces ((4 5 6 7)); } }"
            "elliptic { maxIter 20000; tolerance 1e-11; relaxation 1.5;"
            " controlFunctions none; }"
        );
        bfc::meshGenerator gen(d);
        gen.algebraic();
        gen.elliptic(false);
        EXPECT_TRUE(gen.solver().converged()) << "n = " << n;
        const bfc::block& blk = gen.blocks()[0];
        scalar err = 0;
        for (label j = 0; j <= n; ++j)
        for (label i = 0; i <= n; ++i)
        {
            const scalar r = std::pow(2.0, scalar(i)/n);
            const scalar t = constant::mathematical::piByTwo*j/n;
            const point& p = blk.x(i, j, 0);
            err = max(err, mag(vector(p.x(), p.y(), 0) - r*vector(std::cos(t), std::sin(t), 0)));
        }
        return err;
    };
    const scalar e8 = maxError(8);
    const scalar e16 = maxError(16);
    Info<< "annulus: max point error n = 8: " << e8 << ", n = 16: " << e16
        << ", order " << std::log2(e8/e16) << endl;
    EXPECT_LT(e16, 5e-3);
    EXPECT_GT(e8/e16, 3.0) << "e8 " << e8 << " e16 " << e16;
}
