// Pressure correction for the fraction-weighted continuity equation
//     d(alphac)/dt + div(alphacf phi) = 0

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA) + alphacf*rAUf*fvc::ddtCorr(U, phi)
);

if (p.needReference())
{
    adjustPhi(phiHbyA, U, p);
}

// Fixed-flux pressure boundaries see the interstitial flux
constrainPressure(p, U, phiHbyA, rAUf);

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(alphacf*rAUf, p)
     ==
        fvc::ddt(alphac) + fvc::div(alphacf*phiHbyA)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux()/alphacf;
        alphaPhic = alphacf*phi;
    }
}

#include "alphacContinuityErrs.H"

p.relax();

U = HbyA - rAU*fvc::grad(p);
U.correctBoundaryConditions();
fvOptions.correct(U);
