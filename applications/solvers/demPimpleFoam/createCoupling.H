// The exchange with the particles (oneWay or twoWay)
autoPtr<demFluidCoupling> coupling;
if (cloudPtr.valid())
{
    coupling.reset(new demFluidCoupling(mesh, cloudPtr()));
    if (coupling->twoWay())
    {
        alphac.writeOpt() = IOobject::AUTO_WRITE;
    }
}
