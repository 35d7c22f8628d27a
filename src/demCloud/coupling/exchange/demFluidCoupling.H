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
        voidFraction    divided;    // centre | divided | gaussian
        kernelRadius    0.006;      // [m] > 0, gaussian only
        alphacMin       0.3;        // liquid fraction clipped to (0, 1)
        pressureGradientForce yes;  // -V_p rho grad(p) on the particles
                                    // and its reaction on the liquid
        fluidTorque     no;         // yes: Stokes rotational drag
                                    // pi mu d^3 (curl(u)/2 - omega)
        rhoFluid        1000;       // [kg/m3], = fluidDensity (buoyancy)
    }
    \endverbatim

    none    the particles only (no fluid field is read or solved)
    oneWay  the fluid moves the particles (drag, pressure gradient), the
            particles do not act on the fluid (gas-solid)
    twoWay  the liquid fraction alphac = 1 - C from the particles enters the
            fluid equations, and the cell-summed particle drag R enters the
            liquid momentum (Eq. 3 of the reference), semi-implicitly.

    The liquid's momentum equation keeps the whole -grad p (Eq. 3 of the
    reference: the pressure gradient is not weighted by alphac). The drag
    laws give the two-fluid coefficient beta of the form with -alphac grad p
    in the liquid (Ergun/Gidaspow, Di Felice). Two consistent pairs follow
    (Zhou, Kuang, Chu, Yu 2010, J. Fluid Mech. 661, models A and B):
      pressureGradientForce yes: the particles also get -V_p rho grad p and
            the liquid loses it too, which turns its -grad p into
            -alphac grad p (model A); the drag is beta (u - v);
      pressureGradientForce no: the particles get the drag beta/alphac
            (u - v) only (model B), besides the hydrostatic buoyancy of
            fluidDensity.
    Either way the momentum the particles receive is what the liquid loses;
    a packed bed gives Ergun's pressure drop and a steadily settling
    suspension's pressure difference carries its buoyant weight.

    Sequence of one fluid step t^n -> t^n+1 (demPimpleFoam):
      1. the DEM advances over the step with the drag beta (u - v) of every
         particle (beta, u and the pressure-gradient force from the fluid at
         t^n); the kernel integrates the drag exactly within each half kick,
         so any response time m/beta is stable, and it accumulates the drag
         impulse J_i each particle received;
      2. exchange(): the particles are located at their new positions; the
         liquid fraction at t^n+1 (twoWay) and the fluid's momentum sink per
         unit mass  K (U - U^n) + sum_i w_ic J_i/(rho V_c dt),  K = sum_i w_ic
         beta_i'/(rho V_c): the explicit part is the momentum the particles
         actually received (exactly conserved once U settles), the implicit
         part is its linearised response to a change of U with beta' = (m/dt)
         (1 - exp(-beta dt/m)) (= beta for a heavy particle, m/dt for one
         that follows the fluid), so that neither heavy loadings nor light
         particles destabilise the fluid;
      3. the fluid step;
      4. setParticleForces(): beta, u and the pressure-gradient force for the
         next DEM advance from the new fluid fields (same positions).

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
#include "clockTime.H"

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
    bool fluidTorque_;
    scalar rhoFluid_;

    //- Liquid fraction from the particles (drag input in every mode)
    volScalarField alphaParticles_;

    //- Fluid momentum sink of the last exchange: Kd U - Sd [m/s2]
    volScalarField::Internal Kd_;
    volVectorField::Internal Sd_;

    //- Clipping to alphacMin so far: cell-steps, steps, most cells at once
    label nClipped_;
    label nClipSteps_;
    label maxClipped_;

    //- Fluid step of the last DEM advance (0 before the first)
    scalar dtExchange_;

    //- Wall time spent in the exchange (locating, kernels, forces, sink)
    clockTime clock_;
    scalar wallTime_;

    //- Locate the particles and set alphaParticles_ (and alphac if twoWay)
    void locate(volScalarField& alphac);

public:

    //- The mode of a case (none when the case has no coupling entry)
    static couplingMode readMode(const dictionary& cloudDict);

    demFluidCoupling(const fvMesh& mesh, demCloud& cloud);

    couplingMode mode() const { return mode_; }
    bool twoWay() const { return mode_ == couplingMode::twoWay; }

    //- Before the first step (also after a restart): the liquid fraction of
    //  the particles' positions and the particle forces from U, p, nu
    void initialise
    (
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField& nu,
        volScalarField& alphac
    );

    //- After the DEM advanced over the fluid step: the liquid fraction at
    //  the new positions (into alphac when twoWay) and the fluid's sink from
    //  the drag impulses; U is still the fluid velocity of the old time
    void exchange(const volVectorField& U, volScalarField& alphac);

    //- After the fluid step: drag coefficient, fluid velocity and pressure-
    //  gradient force of every particle for the next DEM advance; resets
    //  the particles' drag impulses
    void setParticleForces
    (
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField& nu
    );

    //- The sink Kd U - Sd to add to the U equation (twoWay)
    tmp<fvVectorMatrix> momentumSink(volVectorField& U) const;

    //- Totals (conservation checks): solid volume of the cells, sum of the
    //  particle volumes, fluid sink (Kd U - Sd) rho V summed over the cells
    //  for the given U, and the mean force the particles received from the
    //  liquid over the last DEM advance, sum_i J_i/dt (+ the pressure-
    //  gradient forces)
    scalar cellSolidVolume() const;
    scalar particleVolume() const;
    vector fluidSinkTotal(const volVectorField& U) const;
    vector particleDragTotal() const;

    //- Wall time spent in exchange() and setParticleForces() so far [s]
    scalar wallTime() const { return wallTime_; }

    //- Log line for write times: exchange wall time and clipping so far
    void report(const Time& runTime) const;
};

} // End namespace Foam

#endif
