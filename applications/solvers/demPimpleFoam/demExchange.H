// The DEM over this step with the particle forces of the last fluid state,
// then the liquid fraction at the particles' new positions and the fluid's
// momentum sink from the drag impulses they received
if (coupling.valid())
{
    alphac.oldTime();
    cloudPtr->evolve();
    coupling->exchange(U, alphac);
}
