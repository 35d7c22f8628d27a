// Liquid fraction, particle forces and the fluid's momentum sink from the
// particles at the start of the step, then the DEM over the step
if (coupling.valid())
{
    alphac.oldTime();
    coupling->update(U, p, laminarTransport.nu()(), alphac);
    cloudPtr->evolve();
}
