/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demFluidCoupling.H"
#include "demSpeciesDict.H"
#include "demUnusedEntries.H"
#include "fvcGrad.H"
#include "fvcCurl.H"
#include "fvmSup.H"
#include "mathematicalConstants.H"

#include <cmath>

Foam::demFluidCoupling::couplingMode Foam::demFluidCoupling::readMode
(
    const dictionary& cloudDict
)
{
    if (!cloudDict.found("coupling")) return couplingMode::none;
    const dictionary& d = cloudDict.subDict("coupling");
    // the first reader of 'coupling' (the solver asks for the mode first)
    checkDemKeywords
    (
        d,
        {
            "mode", "drag", "voidFraction", "kernelRadius", "alphacMin",
            "pressureGradientForce", "fluidTorque", "rhoFluid"
        },
        "coupling", false
    );
    const word m = d.get<word>("mode");
    if (m == "none") return couplingMode::none;
    if (m == "oneWay") return couplingMode::oneWay;
    if (m == "twoWay") return couplingMode::twoWay;
    FatalIOErrorInFunction(d)
        << "Unknown coupling 'mode' " << m << "; allowed: none oneWay twoWay"
        << exit(FatalIOError);
    return couplingMode::none;
}


namespace
{

Foam::word checkedName
(
    const Foam::dictionary& d,
    const Foam::word& key,
    const Foam::wordList& allowed
)
{
    const Foam::word name = d.get<Foam::word>(key);
    if (!allowed.found(name))
    {
        FatalIOErrorInFunction(d)
            << "Unknown '" << key << "' " << name << "; allowed: " << allowed
            << Foam::exit(Foam::FatalIOError);
    }
    return name;
}

} // End anonymous namespace


Foam::demFluidCoupling::demFluidCoupling(const fvMesh& mesh, demCloud& cloud)
:
    mesh_(mesh),
    cloud_(cloud),
    mode_(readMode(cloud.dict())),
    drag_(checkedName(cloud.dict().subDict("coupling"), "drag", demDragModel::names())),
    voidFraction_
    (
        mesh,
        checkedName(cloud.dict().subDict("coupling"), "voidFraction", demVoidFraction::names()),
        cloud.dict().subDict("coupling").get<word>("voidFraction") == "gaussian"
      ? readPositiveScalar(cloud.dict().subDict("coupling"), "kernelRadius")
      : 0
    ),
    alphacMin_(cloud.dict().subDict("coupling").get<scalar>("alphacMin")),
    pressureGradientForce_
    (
        cloud.dict().subDict("coupling").getOrDefault<bool>("pressureGradientForce", true)
    ),
    fluidTorque_
    (
        cloud.dict().subDict("coupling").getOrDefault<bool>("fluidTorque", false)
    ),
    rhoFluid_(readPositiveScalar(cloud.dict().subDict("coupling"), "rhoFluid")),
    alphaParticles_
    (
        IOobject("alphaParticles", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        "zeroGradient"
    ),
    Kd_
    (
        IOobject("demDragCoefficient", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar("zero", dimless/dimTime, 0)
    ),
    Sd_
    (
        IOobject("demDragSource", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector("zero", dimVelocity/dimTime, Zero)
    ),
    nClipped_(0),
    nClipSteps_(0),
    maxClipped_(0),
    dtExchange_(0),
    clock_(),
    wallTime_(0)
{
    const dictionary& d = cloud.dict().subDict("coupling");
    if (!(alphacMin_ > 0 && alphacMin_ < 1))
    {
        FatalIOErrorInFunction(d)
            << "Keyword 'alphacMin' = " << alphacMin_ << " is out of range: "
            << "allowed range (0, 1)" << exit(FatalIOError);
    }
    const scalar rhoB = cloud.system().settings().fluidDensity;
    if (mag(rhoB - rhoFluid_) > 1e-12*rhoFluid_)
    {
        FatalIOErrorInFunction(cloud.dict())
            << "Keyword 'fluidDensity' = " << rhoB << " (buoyancy of the "
            << "particles) differs from coupling/rhoFluid = " << rhoFluid_
            << "; allowed: the same value" << exit(FatalIOError);
    }
    if
    (
        cloud.exchange()
     && voidFraction_.kernel() == demVoidFraction::model::gaussian
     && d.get<scalar>("kernelRadius") > cloud.exchange()->haloWidth()
    )
    {
        WarningInFunction
            << "coupling/kernelRadius " << d.get<scalar>("kernelRadius")
            << " m is wider than the halo (haloWidth "
            << cloud.exchange()->haloWidth() << " m): kernels are cut at "
            << "processor boundaries (still conservative, but the decomposed "
            << "run differs from the serial one); set haloWidth >= "
            << "kernelRadius in " << cloud.dict().name() << endl;
    }
    // the void-fraction model is chosen here: so is its unused kernelRadius
    if (voidFraction_.kernel() != demVoidFraction::model::gaussian && d.found("kernelRadius"))
    {
        reportDemUnusedEntries
        (
            cloud.dict(), cloud.name(),
            {{
                "coupling", "kernelRadius", "voidFraction " + d.get<word>("voidFraction")
              + ": only gaussian spreads a particle over a kernel radius"
            }}
        );
    }
    // the drag this coupling sets must reach the ghosts at every step
    cloud.exchangeFluidState();
    Info<< "demFluidCoupling: mode "
        << (mode_ == couplingMode::twoWay ? "twoWay" : mode_ == couplingMode::oneWay ? "oneWay" : "none")
        << ", drag " << d.get<word>("drag") << ", void fraction "
        << d.get<word>("voidFraction") << ", alphacMin " << alphacMin_
        << ", pressure-gradient force " << pressureGradientForce_
        << ", fluid torque " << fluidTorque_ << endl;
}


void Foam::demFluidCoupling::locate(volScalarField& alphac)
{
    dem::demParticles& P = cloud_.system().particles();
    voidFraction_.update(P, cloud_.system().settings().periodic, cloud_.exchange());
    const scalarField& V = mesh_.V();
    const scalar pi = constant::mathematical::pi;

    // Solid volume per cell -> liquid fraction, clipped
    scalarField solid(mesh_.nCells(), Zero);
    const bool cellKernel = voidFraction_.kernel() != demVoidFraction::model::gaussian;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const scalar Vp = 4.0/3.0*pi*pow3(P.radius[i]);
        if (twoWay() && cellKernel && voidFraction_.end(i) > voidFraction_.begin(i))
        {
            // a cell smaller than the particle: the cell kernels would make
            // the liquid fraction jump between 1 and alphacMin as the
            // particle moves, and continuity turns that into spurious flow
            const label c = voidFraction_.cell(voidFraction_.begin(i));
            if (V[c] < Vp)
            {
                FatalIOErrorInFunction(cloud_.dict().subDict("coupling"))
                    << "DEM particle origId " << label(dem::origIdOf(P.id[i]))
                    << " (d = " << 2*P.radius[i] << " m, volume " << Vp
                    << " m3) is in cell " << c << " of volume " << V[c]
                    << " m3, smaller than the particle: 'voidFraction "
                    << cloud_.dict().subDict("coupling").get<word>("voidFraction")
                    << "' needs cells larger than the particles (allowed: "
                    << "cell volume >= particle volume); use 'voidFraction "
                    << "gaussian' with 'kernelRadius' of about "
                    << 3*P.radius[i] << " m or more, or a coarser mesh"
                    << exit(FatalIOError);
            }
        }
        for (label k = voidFraction_.begin(i); k < voidFraction_.end(i); ++k)
        {
            solid[voidFraction_.cell(k)] += voidFraction_.weight(k)*Vp;
        }
    }
    label clipped = 0;
    forAll(solid, c)
    {
        scalar a = 1 - solid[c]/V[c];
        if (a < alphacMin_)
        {
            a = alphacMin_;
            ++clipped;
        }
        alphaParticles_[c] = a;
    }
    alphaParticles_.correctBoundaryConditions();
    reduce(clipped, sumOp<label>());
    if (clipped)
    {
        // warned once; the running totals go to the write-time report
        if (nClipSteps_ == 0)
        {
            WarningInFunction
                << clipped << " cells with a liquid fraction below alphacMin "
                << alphacMin_ << " clipped at time " << mesh_.time().timeName()
                << "; later clippings are counted in the 'demFluidCoupling:'"
                << " line at write times" << endl;
        }
        nClipped_ += clipped;
        ++nClipSteps_;
        maxClipped_ = max(maxClipped_, clipped);
    }
    if (twoWay())
    {
        alphac = alphaParticles_;
    }
}


void Foam::demFluidCoupling::initialise
(
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& nu,
    volScalarField& alphac
)
{
    locate(alphac);
    setParticleForces(U, p, nu);
}


void Foam::demFluidCoupling::exchange
(
    const volVectorField& U,
    volScalarField& alphac
)
{
    const scalar t0 = clock_.elapsedTime();
    locate(alphac);
    dtExchange_ = mesh_.time().deltaTValue();
    if (!twoWay())   // one-way: the fluid gets nothing back
    {
        wallTime_ += clock_.elapsedTime() - t0;
        return;
    }

    // the fluid's share of the drag with the particles' weights: the impulse
    // received over the step (explicit) and its linearised response to U
    dem::demParticles& P = cloud_.system().particles();
    const scalarField& V = mesh_.V();
    Kd_ = dimensionedScalar("zero", Kd_.dimensions(), 0);
    Sd_ = dimensionedVector("zero", Sd_.dimensions(), Zero);
    // ghosts too: their entries are the part of a kernel on this side of a
    // processor boundary (their drag and impulse came with the halo build)
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const scalar m = P.mass[i];
        const scalar beta = P.dragCoeff[i];
        const scalar betaU = beta > 0 ? -m/dtExchange_*std::expm1(-beta*dtExchange_/m) : 0;
        // what the particle received from the liquid over the step: the drag
        // impulse and, with the pressure-gradient force, that force (held
        // over the step); the liquid loses the same
        vector F(P.dragImpulse[i][0], P.dragImpulse[i][1], P.dragImpulse[i][2]);
        F /= dtExchange_;
        if (pressureGradientForce_)
        {
            F += vector(P.fExt[i][0], P.fExt[i][1], P.fExt[i][2]);
        }
        for (label k = voidFraction_.begin(i); k < voidFraction_.end(i); ++k)
        {
            const label c = voidFraction_.cell(k);
            const scalar w = voidFraction_.weight(k)/(rhoFluid_*V[c]);
            Kd_[c] += w*betaU;
            Sd_[c] -= w*F;
        }
    }
    forAll(Sd_, c)
    {
        Sd_[c] += Kd_[c]*U[c];
    }
    wallTime_ += clock_.elapsedTime() - t0;
}


void Foam::demFluidCoupling::setParticleForces
(
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& nu
)
{
    const scalar t0 = clock_.elapsedTime();
    dem::demParticles& P = cloud_.system().particles();
    const scalar pi = constant::mathematical::pi;
    // grad p only where the pressure-gradient force is asked for
    tmp<volVectorField> tgradp, tcurlU;
    if (pressureGradientForce_) tgradp = fvc::grad(p);
    if (fluidTorque_) tcurlU = fvc::curl(U);
    const std::size_t N = P.size();

    // what each particle sees: u, grad p, alphac, nu, curl u weighted over
    // its cells; the parts of kernels cut by processor boundaries come from
    // the ghosts
    constexpr label nc = 11;
    std::vector<scalar> seen(nc*N, 0);
    std::vector<bool> publish(N, false);
    for (std::size_t i = 0; i < N; ++i)
    {
        scalar* q = &seen[nc*i];
        for (label k = voidFraction_.begin(i); k < voidFraction_.end(i); ++k)
        {
            const label c = voidFraction_.cell(k);
            const scalar w = voidFraction_.weight(k);
            for (direction d = 0; d < 3; ++d)
            {
                q[d] += w*U[c][d];
            }
            if (pressureGradientForce_)
            {
                for (direction d = 0; d < 3; ++d) q[3 + d] += w*tgradp()[c][d];
            }
            if (fluidTorque_)
            {
                for (direction d = 0; d < 3; ++d) q[8 + d] += w*tcurlU()[c][d];
            }
            q[6] += w*alphaParticles_[c];
            q[7] += w*nu[c];
        }
        publish[i] = P.ghost[i] && voidFraction_.end(i) > voidFraction_.begin(i);
    }
    demVoidFraction::sumOverProcessors(cloud_.exchange(), P, publish, nc, seen);

    for (std::size_t i = 0; i < N; ++i)
    {
        P.dragImpulse[i] = dem::vec3::Zero();
        // ghosts get their owner's values from the processor exchange
        if (P.ghost[i]) continue;
        const scalar* q = &seen[nc*i];
        const vector u(q[0], q[1], q[2]), gp(q[3], q[4], q[5]);
        const vector v(P.v[i][0], P.v[i][1], P.v[i][2]);
        const scalar d = 2*P.radius[i];
        // the drag laws give the two-fluid coefficient, whose liquid
        // equation has -alphac grad p; with the pressure-gradient force
        // (and its reaction) the pair is that model, without it the liquid
        // keeps the whole -grad p and the consistent force is beta/alphac
        // (Zhou et al. 2010, J. Fluid Mech. 661, models A and B)
        const scalar beta = drag_.beta(d, q[6], mag(u - v), rhoFluid_, q[7]);
        P.dragCoeff[i] = pressureGradientForce_ ? beta : beta/q[6];
        P.uFluid[i] = dem::vec3(u.x(), u.y(), u.z());
        const scalar Vp = pi/6*pow3(d);
        const vector fp = pressureGradientForce_ ? -Vp*rhoFluid_*gp : vector::zero;
        P.fExt[i] = dem::vec3(fp.x(), fp.y(), fp.z());
        if (fluidTorque_)
        {
            // Stokes rotational drag: T = pi mu d^3 (curl(u)/2 - omega)
            P.rotDragCoeff[i] = pi*rhoFluid_*q[7]*pow3(d);
            P.omegaFluid[i] = 0.5*dem::vec3(q[8], q[9], q[10]);
        }
    }
    wallTime_ += clock_.elapsedTime() - t0;
}


Foam::tmp<Foam::fvVectorMatrix> Foam::demFluidCoupling::momentumSink
(
    volVectorField& U
) const
{
    tmp<fvVectorMatrix> tm(fvm::Sp(Kd_, U));
    tm.ref() -= Sd_;
    return tm;
}


Foam::scalar Foam::demFluidCoupling::cellSolidVolume() const
{
    return gSum((1 - alphaParticles_.primitiveField())*mesh_.V());
}


Foam::scalar Foam::demFluidCoupling::particleVolume() const
{
    const dem::demParticles& P = cloud_.system().particles();
    scalar v = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (!P.ghost[i]) v += 4.0/3.0*constant::mathematical::pi*pow3(P.radius[i]);
    }
    return returnReduce(v, sumOp<scalar>());
}


Foam::vector Foam::demFluidCoupling::fluidSinkTotal(const volVectorField& U) const
{
    return gSum((Kd_.field()*U.primitiveField() - Sd_.field())*mesh_.V())*rhoFluid_;
}


Foam::vector Foam::demFluidCoupling::particleDragTotal() const
{
    const dem::demParticles& P = cloud_.system().particles();
    vector f(Zero);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.ghost[i]) continue;
        const dem::vec3& J = P.dragImpulse[i];
        f += vector(J[0], J[1], J[2])/max(dtExchange_, VSMALL);
        if (pressureGradientForce_)
        {
            f += vector(P.fExt[i][0], P.fExt[i][1], P.fExt[i][2]);
        }
    }
    return returnReduce(f, sumOp<vector>());
}


void Foam::demFluidCoupling::report(const Time& runTime) const
{
    Info<< "demFluidCoupling: exchange wall time " << wallTime_ << " s of "
        << runTime.elapsedClockTime() << " s; liquid fraction clipped to "
        << "alphacMin " << alphacMin_ << " in " << nClipped_ << " cells at "
        << nClipSteps_ << " steps so far (at most " << maxClipped_
        << " at once)" << endl;
}
