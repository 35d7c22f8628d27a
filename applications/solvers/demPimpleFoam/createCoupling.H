// The exchange with the particles (oneWay or twoWay): the liquid fraction of
// the initial positions and the particle forces for the first DEM advance
autoPtr<demFluidCoupling> coupling;
if (cloudPtr.valid())
{
    // the exchange reads every particle in a cell of its own processor
    cloudPtr->redistributeEveryStep(true);
    coupling.reset(new demFluidCoupling(mesh, cloudPtr()));
    coupling->initialise(U, p, laminarTransport.nu()(), alphac);
    if (coupling->twoWay())
    {
        alphac.writeOpt() = IOobject::AUTO_WRITE;
    }
    alphacf = fvc::interpolate(alphac);
    alphaPhic = alphacf*phi;
}
