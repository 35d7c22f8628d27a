/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    demInsertParticles

Group
    demFoam pre-processing

Description
    Places the particles of constant/demCloudProperties (species and
    'insertion' sub-dictionaries) inside the mesh, and writes them as the
    cloud at the start time: 'type random' (the default) randomly and without
    overlap (demRandomInsertion.H); 'type file' from a CSV or OpenFOAM List
    file, 'type case' from another case's cloud at one of its times
    (demFileInsertion.H), refusing unknown species, overlaps and particles
    outside the mesh with the file and line. Repeatable and independent of
    the decomposition: run it serial before decomposePar, or in parallel on
    the decomposed case, and the particle set is the same.

Usage
    demInsertParticles [-parallel] [-overwrite]

    Without -overwrite an existing cloud at the start time is an error.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "demSpeciesDict.H"
#include "demFileInsertion.H"
#include "demCloudIO.H"
#include "cloud.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Insert DEM particles randomly without overlap (constant/"
        "demCloudProperties: species, insertion) and write the cloud."
    );
    argList::addBoolOption("overwrite", "replace an existing cloud");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    IOdictionary cloudDict
    (
        IOobject
        (
            "demCloudProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    const word cloudName = cloudDict.getOrDefault<word>("cloudName", "demCloud");

    const fileName cloudDir =
        runTime.timePath()/cloud::prefix/cloudName;
    if (isDir(cloudDir) && !args.found("overwrite"))
    {
        FatalErrorInFunction
            << "A cloud exists already in " << cloudDir
            << "; use -overwrite to replace it" << exit(FatalError);
    }

    const auto species = readDemSpeciesList(cloudDict);
    const demParticleColumns particles =
        insertDemParticles(mesh, cloudDict.subDict("insertion"), species);

    label nTotal = particles.size();
    scalar volume = 0;
    for (const scalar d : particles.d)
    {
        volume += constant::mathematical::pi/6*pow3(d);
    }
    reduce(nTotal, sumOp<label>());
    reduce(volume, sumOp<scalar>());

    writeDemCloud(mesh, cloudName, particles);

    Info<< "Inserted " << nTotal << " particles (solid volume " << volume
        << " m3) into cloud " << cloudName << " at time "
        << runTime.timeName() << nl << "End" << nl << endl;

    return 0;
}
