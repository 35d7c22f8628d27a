/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "demSpeciesDict.H"
#include "demWallPatches.H"
#include "uniformDimensionedFields.H"
#include "Time.H"

#include <sstream>

namespace
{

Foam::dem::vec3 toVec3(const Foam::vector& v)
{
    return Foam::dem::vec3(v.x(), v.y(), v.z());
}

Foam::vector toVector(const Foam::dem::vec3& v)
{
    return Foam::vector(v[0], v[1], v[2]);
}

} // End anonymous namespace


Foam::dem::demSettings Foam::demCloud::readSettings() const
{
    dem::demSettings s;

    s.contactModel =
        dict_.getOrDefault<word>("contactModel", "linearSpringDashpot");
    try
    {
        dem::contactModelFromName(s.contactModel);
    }
    catch (const dem::parameterError&)
    {
        FatalIOErrorInFunction(dict_)
            << "Unknown 'contactModel' " << s.contactModel << "; allowed:";
        for (const auto& n : dem::contactModelNames()) FatalIOError << ' ' << n.c_str();
        FatalIOError << exit(FatalIOError);
    }

    const uniformDimensionedVectorField g
    (
        IOobject
        (
            "g",
            mesh_.time().constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    s.gravity = toVec3(g.value());

    s.timeStepRatio = dict_.getOrDefault<scalar>("timeStepRatio", 10);
    s.autoSubStep = dict_.getOrDefault<bool>("autoSubStep", false);
    s.skinFactor = dict_.getOrDefault<scalar>("skinFactor", 0.1);
    s.fluidDensity = dict_.getOrDefault<scalar>("fluidDensity", 0);
    try
    {
        s.validate();
    }
    catch (const dem::parameterError& err)
    {
        FatalIOErrorInFunction(dict_) << err.what() << exit(FatalIOError);
    }
    return s;
}


void Foam::demCloud::readParticles()
{
    const demParticleColumns p = readDemCloud(mesh_, cloudName_);
    for (label i = 0; i < p.size(); ++i)
    {
        const label s = p.speciesId[i];
        if (s < 0 || s >= label(species_.size()))
        {
            FatalErrorInFunction
                << "Particle origId " << p.origId[i] << " of cloud "
                << cloudName_ << " has speciesId " << s << "; the case has "
                << species_.size() << " species" << exit(FatalError);
        }
        system_->addParticle
        (
            dem::makeParticleId(p.origProcId[i], p.origId[i]), s, p.d[i],
            toVec3(p.position[i]), toVec3(p.U[i]), toVec3(p.omega[i])
        );
    }
}


Foam::demCloud::demCloud(const fvMesh& mesh)
:
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            "demCloudProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    cloudName_(dict_.getOrDefault<word>("cloudName", "demCloud")),
    species_(readDemSpeciesList(dict_)),
    system_(),
    timeStep_(readPositiveScalar(dict_, "timeStep")),
    clock_(),
    wallTime_(0),
    simulatedSinceStart_(0)
{
    dem::demSpeciesTable table;
    for (const auto& s : species_) table.addSpecies(s);
    if (dict_.found("characteristicVelocity"))
    {
        table.setCharacteristicVelocity
        (
            readPositiveScalar(dict_, "characteristicVelocity")
        );
    }
    const HashTable<label> materials = readDemWallMaterials(dict_, table);

    system_.reset(new dem::demSystem(table, readSettings()));
    addDemWallPatches(mesh_, dict_, materials, system_->walls());

    readParticles();

    try
    {
        const dem::stabilityReport& r = system_->initialise(timeStep_);
        Info<< "demCloud " << cloudName_ << ": " << nParticlesGlobal()
            << " particles, " << species_.size() << " species, "
            << system_->walls().size() << " walls, contact model "
            << system_->settings().contactModel.c_str() << nl
            << r.summary().c_str() << endl;
    }
    catch (const dem::stabilityError& err)
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'timeStep' = " << timeStep_ << " is too large: "
            << err.what() << ". Largest allowed timeStep " << err.dtMax()
            << " (pair " << err.pair().c_str() << "); or set 'autoSubStep yes'"
            << exit(FatalIOError);
    }
    catch (const dem::parameterError& err)
    {
        FatalIOErrorInFunction(dict_) << err.what() << exit(FatalIOError);
    }
    catch (const dem::numericalError& err)
    {
        FatalErrorInFunction
            << "Cloud " << cloudName_ << " at time " << mesh_.time().timeName()
            << ": " << err.what() << exit(FatalError);
    }
}


Foam::label Foam::demCloud::nParticlesGlobal() const
{
    label n = 0;
    const auto& P = system_->particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (!P.ghost[i]) ++n;
    }
    reduce(n, sumOp<label>());
    return n;
}


void Foam::demCloud::evolve()
{
    const scalar deltaT = mesh_.time().deltaTValue();
    const scalar t0 = clock_.elapsedTime();
    try
    {
        system_->advance(deltaT);
    }
    catch (const dem::numericalError& err)
    {
        FatalErrorInFunction
            << "Cloud " << cloudName_ << ", time " << mesh_.time().timeName()
            << ", DEM step " << err.step() << ", particle origProcId "
            << dem::origProcOf(err.particle()) << " origId "
            << label(dem::origIdOf(err.particle())) << ": " << err.what()
            << exit(FatalError);
    }
    wallTime_ += clock_.elapsedTime() - t0;
    simulatedSinceStart_ += deltaT;
}


Foam::demParticleColumns Foam::demCloud::columns() const
{
    demParticleColumns c;
    const auto& P = system_->particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.ghost[i]) continue;
        c.append
        (
            toVector(P.x[i]), toVector(P.v[i]), toVector(P.omega[i]),
            2*P.radius[i], P.species[i],
            label(dem::origProcOf(P.id[i])), label(dem::origIdOf(P.id[i]))
        );
    }
    return c;
}


void Foam::demCloud::write()
{
    writeDemCloud(mesh_, cloudName_, columns());

    const Time& time = mesh_.time();
    label contacts = label(system_->nContacts() + system_->nWallContacts());
    scalar ke = system_->kineticEnergy();
    reduce(contacts, sumOp<label>());
    reduce(ke, sumOp<scalar>());
    const scalar perSecond =
        simulatedSinceStart_ > 0 ? wallTime_/simulatedSinceStart_ : 0;
    const scalar left = perSecond*(time.endTime().value() - time.value());

    Info<< "demCloud " << cloudName_ << ": time " << time.timeName()
        << ", steps " << system_->stepIndex()
        << ", particles " << nParticlesGlobal()
        << ", contacts " << contacts
        << ", kinetic energy " << ke << " J"
        << ", wall time per simulated s " << perSecond << " s"
        << ", estimated time left " << left << " s" << endl;
}
