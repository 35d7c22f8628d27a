// Momentum of the liquid, weighted by the liquid fraction. The Sp term
// removes the continuity residual so that the equation stays consistent with
// d(alphac)/dt + div(alphaPhic) = 0 between pressure corrections.

fvVectorMatrix UEqn
(
    fvm::ddt(alphac, U)
  + fvm::div(alphaPhic, U)
  - fvm::Sp(fvc::ddt(alphac) + fvc::div(alphaPhic), U)
  + turbulence->divDevRhoReff(U)
 ==
    fvOptions(alphac, U)
);

// the cell-summed drag of the particles (twoWay), implicit in U
if (coupling.valid() && coupling->twoWay())
{
    UEqn += coupling->momentumSink(U);
}

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    solve(UEqn == -fvc::grad(p));

    fvOptions.correct(U);
}
