/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    demPimpleFoam

Group
    demFoam solvers

Description
    Transient incompressible PIMPLE solver for the liquid of a liquid-solid
    flow, in the volume-fraction-weighted (ensemble-averaged) form of
    Ushijima and Nezu: with the liquid fraction alphac (Phi = 1 - C),

        d(alphac)/dt + div(alphac U) = 0
        d(alphac U)/dt + div(alphac U U) - div(alphac nuEff grad U)
            = - grad(p) + sources

    p is the kinematic pressure. Turbulence (laminar, k-epsilon, ...) comes
    from OpenFOAM's phase-weighted incompressible turbulence models.

    Without a field file 0/alphac the liquid fraction is 1 everywhere and the
    solver is pimpleFoam. PISO mode: nOuterCorrectors 1; outer-corrector
    (PIMPLE) mode: nOuterCorrectors > 1, both in system/fvSolution PIMPLE.

Usage
    demPimpleFoam [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "demFluidCoupling.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient incompressible PIMPLE solver for the liquid phase of a"
        " liquid-solid flow, weighted by the liquid volume fraction alphac."
    );

    #include "postProcess.H"
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createDemCloud.H"

    if (cloudPtr.valid() && couplingMode == demFluidCoupling::couplingMode::none)
    {
        #include "particlesOnly.H"
        return 0;
    }

    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "createFvOptions.H"
    #include "createCoupling.H"
    #include "initContinuityErrs.H"

    turbulence->validate();

    #include "CourantNo.H"
    #include "setInitialDeltaT.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // The DEM over this step, then the exchange; the liquid fraction is
        // held fixed within the fluid step
        #include "demExchange.H"
        alphacf = fvc::interpolate(alphac);

        while (pimple.loop())
        {
            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                laminarTransport.correct();
                turbulence->correct();
            }
        }

        // the particle forces for the next DEM advance from the new fluid
        if (coupling.valid())
        {
            coupling->setParticleForces(U, p, laminarTransport.nu()());
        }

        runTime.write();
        if (cloudPtr.valid() && runTime.writeTime())
        {
            cloudPtr->write();
            coupling->report(runTime);
        }

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
