/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demFluidCoupling

Description
    The exchange between the liquid (demPimpleFoam) and the DEM particles,
    once per fluid step, set in the 'coupling' sub-dictionary of
    constant/demCloudProperties:

    \verbatim
    coupling
    {
        mode            twoWay;     // none | oneWay | twoWay
        drag            DiFelice;   // SchillerNaumann | DiFelice | Gidaspow
        voidFraction    divided;    // centre | divided
        alphacMin       0.3;        // liquid fraction clipped to (0, 1)
        pressureGradientForce yes;  // -V_p rho grad(p) on the particles
        rhoFluid        1000;       // [kg/m3], = fluidDensity (buoyancy)
    }
    \endverbatim

    none    the particles only (no fluid field is read or solved)
    oneWay  the fluid moves the particles (drag, pressure gradient), the
            particles do not act on the fluid (gas-solid)
    twoWay  the liquid fraction alphac = 1 - C from the particles enters the
            fluid equations, and the cell-summed particle drag R enters the
            liquid momentum (Eq. 3 of the reference), semi-implicitly: the
            coefficient sum(beta)/(rho V) on U implicit, the particle
            velocities explicit.

    The drag on a particle is beta (u - v) with beta from the drag model at
    the start of the fluid step and u the fluid velocity it sees; the DEM
    evaluates it at every DEM step with the particle's current velocity, so
    that the particle relaxes towards u within the fluid step. A particle
    whose response time m/beta is shorter than a DEM step is refused with a
    clear error (that explicit relaxation would be unstable).

SourceFiles
    demFluidCoupling.C
\*---------------------------------------------------------------------------*/

#ifndef demFluidCoupling_H
#define demFluidCoupling_H

#include "demCloud.H"
#include "demDragModel.H"
#include "demVoidFraction.H"
#include "volFields.H"
#include "fvMatrices.H"

namespace Foam
{

class demFluidCoupling
{
public:

    enum class couplingMode { none, oneWay, twoWay };

private:

    const fvMesh& mesh_;
    demCloud& cloud_;
    couplingMode mode_;
    demDragModel drag_;
    demVoidFraction voidFraction_;
    scalar alphacMin_;
    bool pressureGradientForce_;
    scalar rhoFluid_;

    //- Liquid fraction from the particles (drag input in every mode)
    volScalarField alphaParticles_;

    //- Fluid momentum sink of the last update: Kd U - Sd [m/s2]
    volScalarField::Internal Kd_;
    volVectorField::Internal Sd_;

    //- Cells clipped to alphacMin so far
    label nClipped_;

public:

    //- The mode of a case (none when the case has no coupling entry)
    static couplingMode readMode(const dictionary& cloudDict);

    demFluidCoupling(const fvMesh& mesh, demCloud& cloud);

    couplingMode mode() const { return mode_; }
    bool twoWay() const { return mode_ == couplingMode::twoWay; }

    //- From the particles' current positions and the fluid's U, p, nu:
    //  the liquid fraction (into alphac when twoWay), the drag coefficient,
    //  fluid velocity and pressure-gradient force of every particle, and the
    //  fluid momentum sink
    void update
    (
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField& nu,
        volScalarField& alphac
    );

    //- The sink Kd U - Sd to add to the U equation (twoWay)
    tmp<fvVectorMatrix> momentumSink(volVectorField& U) const;

    //- Totals of the last update (conservation checks): solid volume of the
    //  cells, sum of the particle volumes, fluid sink (Kd u - Sd) rho V
    //  summed over cells with the given U, and the drag on the particles
    //  beta (u_i - v_i) summed
    scalar cellSolidVolume() const;
    scalar particleVolume() const;
    vector fluidSinkTotal(const volVectorField& U) const;
    vector particleDragTotal() const;

    label nClipped() const { return nClipped_; }
};

} // End namespace Foam

#endif
