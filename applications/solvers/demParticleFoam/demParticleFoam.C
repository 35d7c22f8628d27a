/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    demParticleFoam

Group
    demFoam solvers

Description
    DEM only: particles in a gas whose effect is neglected (the rotating
    drum), on the mesh of the case. No fluid field is read or solved.
    Each time step of system/controlDict is advanced with DEM steps of
    'timeStep' (constant/demCloudProperties); the particles are written at
    the write times in OpenFOAM's lagrangian layout.

Usage
    demParticleFoam [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "demCloud.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "DEM-only solver: the particles of constant/demCloudProperties on the"
        " mesh of the case, walls from its wall patches; no fluid."
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    demCloud cloud(mesh);

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        cloud.evolve();

        runTime.write();
        if (runTime.writeTime())
        {
            cloud.write();
        }

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}
