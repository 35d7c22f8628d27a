/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    bfcMesh

Group
    grpMeshGenerationUtilities

Description
    Elliptic multiblock body-fitted mesh generator (section 2.1 of the
    reference): reads system/bfcMeshDict, builds the algebraic start by
    transfinite interpolation, iterates the elliptic system of Eq. (1) in
    every block (residual logged per iteration as "Time = <iteration>"),
    and writes constant/polyMesh with one cellZone per block, the block
    decomposition (constant/cellDecomposition, system/decomposeParDict with
    method manual) and the quality report (printed and written to
    postProcessing/bfcMesh/quality.dat, residuals to residuals.dat).

Usage
    bfcMesh [-dict <file>] [-algebraic] [-noDecompose]

    -dict <file>    dictionary (default system/bfcMeshDict)
    -algebraic      write the algebraic (TFI) mesh, skip the elliptic solve
    -noDecompose    do not write the decomposition files

    See docs/bfcMesh.md and src/bfcMesh for the dictionary.
\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "bfcMeshGenerator.H"
#include "bfcDecomposition.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Elliptic multiblock body-fitted mesh generator (system/bfcMeshDict)"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("dict", "file", "Alternative bfcMeshDict");
    argList::addBoolOption("algebraic", "Write the algebraic (TFI) mesh only");
    argList::addBoolOption("noDecompose", "Do not write the decomposition");

    #include "setRootCase.H"
    #include "createTime.H"

    const fileName dictPath =
        args.opt<fileName>("dict", runTime.system()/"bfcMeshDict");

    IOdictionary meshDict
    (
        IOobject
        (
            dictPath.isAbsolute() ? dictPath : runTime.path()/dictPath,
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    Info<< "Reading " << meshDict.objectPath() << nl << endl;
    bfc::meshGenerator gen(meshDict);

    Info<< "Algebraic start (transfinite interpolation) of "
        << gen.blocks().size() << " blocks" << nl << endl;
    gen.algebraic();

    const IOobject memIO
    (
        "bfcMeshQuality",
        runTime.constant(),
        runTime,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );
    const List<bfc::blockQuality> qAlg = gen.quality(memIO);

    List<bfc::blockQuality> qEll;
    if (!args.found("algebraic"))
    {
        Info<< "Elliptic solve of Eq. (1)" << nl << endl;
        gen.elliptic(true);
        if (gen.solver().nIterations() > 0)
        {
            qEll = gen.quality(memIO);
        }
    }

    autoPtr<polyMesh> meshPtr = gen.mesh
    (
        IOobject
        (
            polyMesh::defaultRegion,
            runTime.constant(),
            runTime,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    );
    polyMesh& mesh = meshPtr.ref();

    Info<< "Writing polyMesh: " << mesh.nPoints() << " points, "
        << mesh.nCells() << " cells, " << mesh.nInternalFaces()
        << " internal faces, patches " << mesh.boundaryMesh().names()
        << ", cellZones " << mesh.cellZones().names() << nl << endl;

    mesh.removeFiles();
    if (!mesh.write())
    {
        FatalErrorInFunction
            << "Failed writing polyMesh" << exit(FatalError);
    }

    if (!args.found("noDecompose"))
    {
        const label nDomains = gen.description().nSubDomains();
        bfc::writeDecomposition
        (
            mesh,
            bfc::cellDecomposition(gen.blocks()),
            nDomains
        );
        Info<< "Wrote constant/cellDecomposition and system/decomposeParDict"
            << " (method manual, " << nDomains << " sub-domains)" << nl << endl;
    }

    // Quality report and residual history
    const fileName outDir = runTime.path()/"postProcessing"/"bfcMesh";
    mkDir(outDir);

    bfc::writeQualityReport(Info, gen.blocks(), qAlg, qEll);
    {
        OFstream os(outDir/"quality.dat");
        bfc::writeQualityReport(os, gen.blocks(), qAlg, qEll);
    }
    {
        OFstream os(outDir/"residuals.dat");
        os  << "# iteration residual" << nl;
        forAll(gen.solver().history(), i)
        {
            os  << i + 1 << ' ' << gen.solver().history()[i] << nl;
        }
    }
    Info<< nl << "Wrote " << outDir/"quality.dat" << " and residuals.dat"
        << nl << nl << "End" << nl << endl;

    return 0;
}
