/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    demCloudSnapshots

Group
    demFoam post-processing

Description
    Writes the DEM cloud of every selected time as a particle snapshot
    (demSnapshotWriter: VTK PolyData plus a ParaView .pvd collection) into
    VTK/demSnapshots/. The same files the solver writes at run time, made
    after the run from the written times; serial or -parallel (one piece per
    processor and a .pvtp per snapshot).

Usage
    demCloudSnapshots [-time ranges | -latestTime | ...] [-parallel]
        [-cloud name] [-name stem]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "timeSelector.H"
#include "demCloudIO.H"
#include "demSnapshotWriter.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Particle snapshots (VTK PolyData + .pvd) of the written DEM cloud "
        "times, into VTK/demSnapshots/"
    );
    timeSelector::addOptions(true, false);
    argList::addOption("cloud", "name", "cloud to read (default demCloud)");
    argList::addOption("name", "stem", "file name stem (default: the cloud name)");

    #include "setRootCase.H"
    #include "createTime.H"
    instantList timeDirs = timeSelector::select0(runTime, args);
    #include "createMesh.H"

    const word cloudName = args.getOrDefault<word>("cloud", "demCloud");
    const word stem = args.getOrDefault<word>("name", cloudName);

    demSnapshotWriter writer
    (
        runTime.globalPath()/"VTK"/"demSnapshots", stem
    );

    forAll(timeDirs, timei)
    {
        runTime.setTime(timeDirs[timei], timei);
        const demParticleColumns p = readDemCloud(mesh, cloudName);
        label n = p.size();
        reduce(n, sumOp<label>());
        if (n == 0) continue;
        const fileName f = writer.write(p, runTime.value());
        Info<< "Time = " << runTime.timeName() << ": " << n
            << " particles -> " << f << endl;
    }

    Info<< nl << "Wrote " << writer.collectionFile() << " (" << writer.size()
        << " snapshots)" << nl << "End" << nl << endl;
    return 0;
}
