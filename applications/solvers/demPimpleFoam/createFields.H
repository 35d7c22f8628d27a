// Fields of the liquid phase: p, U, the flux phi, the liquid fraction alphac

Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

// Liquid volume fraction Phi = 1 - C: read when the case has 0/alphac,
// otherwise 1 everywhere and not written (a pure-liquid case).
const bool alphacGiven =
    IOobject("alphac", runTime.timeName(), mesh).typeHeaderOk<volScalarField>(true);

volScalarField alphac
(
    IOobject
    (
        "alphac",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        alphacGiven ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);
Info<< "Liquid fraction alphac: "
    << (alphacGiven ? "read from " + runTime.timeName() + "/alphac" : "uniform 1").c_str()
    << ", range " << gMin(alphac) << " .. " << gMax(alphac) << nl << endl;

surfaceScalarField alphacf("alphacf", fvc::interpolate(alphac));
surfaceScalarField alphaPhic("alphaPhic", alphacf*phi);

singlePhaseTransportModel laminarTransport(U, phi);

autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>>
turbulence
(
    PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
    (
        alphac,
        U,
        alphaPhic,
        phi,
        laminarTransport
    )
);
