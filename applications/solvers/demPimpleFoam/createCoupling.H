// The exchange with the particles (oneWay or twoWay): the liquid fraction of
// the initial positions and the particle forces for the first DEM advance
autoPtr<demFluidCoupling> coupling;
if (cloudPtr.valid())
{
    coupling.reset(new demFluidCoupling(mesh, cloudPtr()));
    coupling->initialise(U, p, laminarTransport.nu()(), alphac);
    if (coupling->twoWay())
    {
        alphac.writeOpt() = IOobject::AUTO_WRITE;
    }
    alphacf = fvc::interpolate(alphac);
    alphaPhic = alphacf*phi;
}
