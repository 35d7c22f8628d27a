/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demCloud.H"

#include <algorithm>
#include "cloud.H"
#include "OSspecific.H"
#include "demSpeciesDict.H"
#include "demUnusedEntries.H"
#include "demWallPatches.H"
#include "uniformDimensionedFields.H"
#include "Time.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "processorCyclicPolyPatch.H"
#include "cyclicPolyPatch.H"

#include <cmath>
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

// 64-bit keys travel as two 32-bit labels (bit patterns kept)
Foam::label high32(std::uint64_t k) { return Foam::label(std::int32_t(std::uint32_t(k >> 32))); }
Foam::label low32(std::uint64_t k) { return Foam::label(std::int32_t(std::uint32_t(k))); }
std::uint64_t join64(Foam::label hi, Foam::label lo)
{
    return (std::uint64_t(std::uint32_t(hi)) << 32) | std::uint64_t(std::uint32_t(lo));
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

    // Periodic directions (axis-aligned), over the mesh's extent
    if (dict_.found("periodic"))
    {
        const dictionary& pd = dict_.subDict("periodic");
        checkDemKeywords(pd, {"directions"}, "periodic", false);
        const wordList dirs = pd.get<wordList>("directions");
        const boundBox global(mesh_.points(), true);
        const wordList axes({"x", "y", "z"});
        for (const word& d : dirs)
        {
            if (!axes.found(d))
            {
                FatalIOErrorInFunction(pd)
                    << "Unknown periodic direction '" << d << "'; allowed: x y z"
                    << exit(FatalIOError);
            }
            const direction k = direction(axes.find(d));
            s.periodic.periodic[k] = true;
            s.periodic.lo[k] = global.min()[k];
            s.periodic.hi[k] = global.max()[k];
            // The box wraps at the mesh's extent, so the cyclic faces normal
            // to the direction must lie on its two end planes (else a particle
            // would cross a cyclic the box does not wrap at). The
            // decomposition may cut the periodic direction: a particle
            // wrapped through the ends then emigrates to the processor
            // across them (processorCyclic patches), and ghosts reach over
            // them, which the exchange's periodic images cover.
            const scalar L = global.max()[k] - global.min()[k];
            const scalar tol = 1e-6*L;
            word offEnds;
            for (const polyPatch& pp : mesh_.boundaryMesh())
            {
                const bool cyclicFaces =
                    isA<processorCyclicPolyPatch>(pp) || isA<cyclicPolyPatch>(pp);
                if (!cyclicFaces || pp.empty()) continue;
                const vector n = pp.faceAreas()[0]/mag(pp.faceAreas()[0]);
                if (mag(n[k]) <= 0.5) continue;
                for (const point& c : pp.faceCentres())
                {
                    if
                    (
                        mag(c[k] - global.min()[k]) > tol
                     && mag(c[k] - global.max()[k]) > tol
                    )
                    {
                        offEnds = pp.name();
                        break;
                    }
                }
            }
            label bad = offEnds.empty() ? 0 : 1;
            reduce(bad, maxOp<label>());
            if (bad)
            {
                FatalIOErrorInFunction(pd)
                    << "The periodic direction " << d << " joins the planes "
                    << Foam::name(global.min()[k]) << " and "
                    << Foam::name(global.max()[k]) << " m"
                    << " (the mesh's extent), but cyclic faces normal to it"
                    << " lie elsewhere"
                    << (offEnds.empty() ? word::null : word(" (" + (Pstream::parRun() ? "processor " + Foam::name(Pstream::myProcNo()) + ", " : std::string()) + "patch " + offEnds + ")"))
                    << ": the cyclic patches of a periodic direction must be"
                    << " the mesh's two end planes normal to it"
                    << exit(FatalIOError);
            }
        }
    }

    s.timeStepRatio = dict_.getOrDefault<scalar>("timeStepRatio", 10);
    s.autoSubStep = dict_.getOrDefault<bool>("autoSubStep", false);
    s.skinFactor = dict_.getOrDefault<scalar>("skinFactor", 0.1);
    s.fluidDensity = dict_.getOrDefault<scalar>("fluidDensity", 0);
    s.coordinationNumber = dict_.getOrDefault<scalar>("coordinationNumber", 1);
    // kernel settings with their defaults (docs/dem-kernel.md)
    s.skin = dict_.getOrDefault<scalar>("skin", 0);
    s.maxInitialOverlap = dict_.getOrDefault<scalar>("maxInitialOverlap", s.maxInitialOverlap);
    s.reorderInterval = dict_.getOrDefault<label>("reorderInterval", 0);
    s.checkFinite = dict_.getOrDefault<bool>("checkFinite", true);
    // false: faster pair sums, but results then depend on the decomposition
    s.deterministicSum = dict_.getOrDefault<bool>("deterministicSum", true);
    const label orderKeyInterval = dict_.getOrDefault<label>("orderKeyInterval", 100);
    if (orderKeyInterval < 1)
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'orderKeyInterval' = " << orderKeyInterval
            << " is out of range: allowed range [1, inf) (case time steps between new order"
            << " keys of the pair sums)" << exit(FatalIOError);
    }
    if (s.reorderInterval != 0 && Pstream::parRun())
    {
        // the processor exchange keeps per-particle state in storage order
        FatalIOErrorInFunction(dict_)
            << "Keyword 'reorderInterval' = " << s.reorderInterval << " is not supported in "
            << "parallel runs: allowed 0 with -parallel (serial runs: [0, inf))"
            << exit(FatalIOError);
    }
    // the pair sums in a spatial order (memory read in order once the bed
    // has mixed: pays from some 20,000 particles per processor), with new keys
    // every orderKeyInterval case time steps; off by default (another
    // summation order: a run differs from the id order's at round-off)
    s.spatialSumOrder = dict_.getOrDefault<bool>("spatialSumOrder", false);
    if (s.spatialSumOrder && s.reorderInterval != 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'spatialSumOrder' = yes with 'reorderInterval' = " << s.reorderInterval
            << ": both order the particle storage (allowed: spatialSumOrder no, or"
            << " reorderInterval 0)" << exit(FatalIOError);
    }
    if (s.spatialSumOrder && !s.deterministicSum)
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'spatialSumOrder' = yes with 'deterministicSum' = no: the spatial"
            << " order is an order of the deterministic sum (allowed: deterministicSum yes,"
            << " or spatialSumOrder no)" << exit(FatalIOError);
    }
    if (s.reorderInterval < 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword 'reorderInterval' = " << s.reorderInterval
            << " is out of range: allowed range [0, inf) (0: never)" << exit(FatalIOError);
    }
    if (!s.deterministicSum && Pstream::parRun())
    {
        WarningInFunction
            << "deterministicSum no: the pair forces are summed in list order, so this "
            << "run is not bitwise equal to the serial one" << endl;
    }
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
    // A start time without the cloud (a write cut short, a wrong startTime)
    // would otherwise run on with no particles at all
    const fileName dir = mesh_.time().timePath()/cloud::prefix/cloudName_;
    const bool present = returnReduce
    (
        isFile(dir/"coordinates") || isFile(dir/"positions"), orOp<bool>()
    );
    if (!present && dict_.found("injection"))
    {
        // the injection brings all particles
        Info<< "demCloud " << cloudName_ << ": no particles at the start time "
            << mesh_.time().timeName() << "; the injection brings them" << endl;
        restartForces_ = false;
        return;
    }
    if (!present)
    {
        FatalErrorInFunction
            << "No particles of cloud " << cloudName_ << " at the start time "
            << mesh_.time().timeName() << ": "
            << (Pstream::parRun() ? "processor*/" : "")
            << mesh_.time().timeName()/cloud::prefix/cloudName_
            << "/coordinates (or positions) is missing. Insert them (demInsertParticles) or start"
            << " from a time that has them (system/controlDict startFrom,"
            << " startTime; a write cut short leaves a time folder without them:"
            << " remove it)" << exit(FatalError);
    }
    const demParticleColumns p = readDemCloud(mesh_, cloudName_);
    restartForces_ = returnReduce(p.force.size() == p.size() && p.size() > 0, orOp<bool>());
    // a run that starts without keys (inserted particles, an older cloud)
    // takes them from the positions it starts with, everywhere at once
    keysAtStart_ = !returnReduce(p.orderKey.size() == p.size() && p.size() > 0, orOp<bool>());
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
        const dem::particleId id = dem::makeParticleId(p.origProcId[i], p.origId[i]);
        const std::size_t k = system_->addParticle
        (
            id, s, p.d[i], toVec3(p.position[i]), toVec3(p.U[i]), toVec3(p.omega[i])
        );
        if (p.orderKey.size() == p.size())
        {
            // a key of 30 bits (three times 10) fits a label
            if (p.orderKey[i] < 0 || p.orderKey[i] >= (label(1) << 30))
            {
                FatalErrorInFunction
                    << "Particle origId " << p.origId[i] << " of cloud " << cloudName_
                    << " has orderKey " << p.orderKey[i] << " (allowed range [0, 2^30))"
                    << exit(FatalError);
            }
            system_->particles().orderKey[k] = std::uint32_t(p.orderKey[i]);
        }
        if (p.force.size() == p.size())
        {
            system_->particles().f[k] = toVec3(p.force[i]);
            system_->particles().torque[k] = toVec3(p.torque[i]);
        }
        if (p.history.size() == p.size() && p.history[i].size())
        {
            std::vector<dem::historyRecord> records(p.history[i].size());
            const labelList& k = p.historyKeys[i];
            forAll(p.history[i], r)
            {
                records[r].kind = k[5*r];
                records[r].a = join64(k[5*r + 1], k[5*r + 2]);
                records[r].b = join64(k[5*r + 3], k[5*r + 4]);
                records[r].hist = toVec3(p.history[i][r]);
            }
            system_->importHistory(id, records);
        }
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
    fluidStepMultiple_(dict_.getOrDefault<bool>("fluidStepMultiple", false)),
    snapshots_(),
    snapshotInterval_(0),
    nextSnapshot_(GREAT),
    graphics_(),
    restartForces_(false),
    orderKeyInterval_(dict_.getOrDefault<label>("orderKeyInterval", 100)),
    keysAtStart_(false),
    clock_(),
    wallTime_(0),
    simulatedSinceStart_(0),
    runStart_(-1),
    progress_(std::string(cloudName_) + " |")
{
    // every keyword of the dictionary is read by the cloud, the insertion
    // (demInsertParticles), the fluid coupling or the graphics
    checkDemKeywords
    (
        dict_,
        {
            "cloudName", "contactModel", "timeStep", "timeStepRatio", "autoSubStep",
            "skinFactor", "fluidDensity", "fluidStepMultiple", "characteristicVelocity",
            "coordinationNumber", "periodic", "haloWidth", "checkParticlesEveryStep",
            "skin", "maxInitialOverlap", "reorderInterval", "checkFinite", "deterministicSum",
            "spatialSumOrder", "orderKeyInterval",
            "tangentialDamping", "clipNormalForce", "rollingModel", "rollingDampingRatio",
            "wallPairRule", "wallPairs", "contactOutput", "snapshots", "graphics",
            "species", "wallMaterials", "walls", "insertion", "injection", "coupling"
        },
        "demCloud " + cloudName_, true
    );
    dem::demSpeciesTable table;
    table.setContactOptions(readDemContactOptions(dict_));
    for (const auto& s : species_) table.addSpecies(s);
    if (dict_.found("characteristicVelocity"))
    {
        table.setCharacteristicVelocity
        (
            readPositiveScalar(dict_, "characteristicVelocity")
        );
    }
    const HashTable<label> materials = readDemWallMaterials(dict_, table);
    readDemWallPairTable(dict_, materials, table);
    system_.reset(new dem::demSystem(table, readSettings()));
    wallMotions_ = addDemWallPatches(mesh_, dict_, materials, system_->walls());
    applyDemWallMotions(wallMotions_, mesh_.time().value(), system_->walls());
    // entries the selected models do not read: reported, not fatal (after
    // the walls, so that an unknown motion or geometry is refused first)
    reportDemUnusedEntries
    (
        dict_, cloudName_,
        findDemUnusedEntries(dict_, table, system_->model(), Pstream::parRun())
    );

    readParticles();
    if (dict_.found("injection"))
    {
        injection_.reset
        (
            new demRateInjection(mesh_, dict_, cloudName_, species_, *system_)
        );
    }
    setSpeciesInUse();

    if (dict_.found("contactOutput"))
    {
        const dictionary& cd = dict_.subDict("contactOutput");
        checkDemKeywords(cd, {"particles"}, "contactOutput", false);
        contactOutput_ = true;
        const ITstream& is = cd.lookup("particles");
        if (is.size() == 1 && is[0].isWord() && is[0].wordToken() == "all")
        {
        }
        else
        {
            const List<labelPair> ids = cd.get<List<labelPair>>("particles");
            for (const labelPair& p : ids)
            {
                if (p.first() < 0 || p.second() < 0)
                {
                    FatalIOErrorInFunction(cd)
                        << "Keyword 'particles': (origProcId origId) pairs must be >= 0, "
                        << "or 'all'" << exit(FatalIOError);
                }
                contactOutputIds_.push_back(dem::makeParticleId(p.first(), p.second()));
            }
        }
    }

    if (dict_.found("snapshots"))
    {
        const dictionary& sd = dict_.subDict("snapshots");
        checkDemKeywords(sd, {"interval"}, "snapshots", false);
        snapshotInterval_ = readPositiveScalar(sd, "interval");
        const scalar t = mesh_.time().value();
        snapshots_.reset
        (
            new demSnapshotWriter
            (
                mesh_.time().globalPath()/"VTK"/(cloudName_ + "Snapshots"),
                cloudName_, t
            )
        );
        nextSnapshot_ = t + snapshotInterval_;
    }
    if (dict_.found("graphics"))
    {
        wordList names(species_.size());
        scalarList diameters(species_.size());
        forAll(names, i)
        {
            names[i] = species_[i].name;
            diameters[i] = species_[i].diameter;
        }
        graphics_.reset
        (
            new demGraphicsFeed
            (
                mesh_, dict_.subDict("graphics"), timeStep_, cloudName_,
                names, diameters
            )
        );
    }

    if (Pstream::parRun())
    {
        // the kernel's own rule (the particles are read, none is a ghost
        // yet; with no species in use there are no particles either)
        const scalar dMax = system_->sizeDiameter();
        const scalar skin = system_->verletSkin();
        const scalar minHalo = dMax + skin;
        const scalar halo = dict_.getOrDefault<scalar>("haloWidth", minHalo);
        if (halo < minHalo*(1 - 1e-12))
        {
            FatalIOErrorInFunction(dict_)
                << "Keyword 'haloWidth' = " << halo << " is out of range: "
                << "allowed range [" << minHalo << ", inf) (largest particle "
                << "diameter in use " << dMax << " + Verlet skin " << skin << ")"
                << exit(FatalIOError);
        }
        exchange_.reset
        (
            new demProcessorExchange
            (
                mesh_, halo,
                dict_.getOrDefault<bool>("checkParticlesEveryStep", false)
            )
        );
        system_->setExchange(exchange_.get());
        if (IOstream::defaultPrecision() < 17)
        {
            WarningInFunction
                << "writePrecision " << IOstream::defaultPrecision()
                << " < 17 in system/controlDict: decomposePar and "
                << "reconstructPar copy the particle fields with it, so a "
                << "decomposed start and a reconstructed result are rounded "
                << "(the run then differs from the serial one at round-off)"
                << endl;
        }
        Info<< "demCloud " << cloudName_ << ": halo width " << halo
            << " m, processor neighbours of the master "
            << exchange_->neighbours() << endl;
    }

    try
    {
        // A restart continues with the written forces (velocity Verlet)
        const dem::stabilityReport& r =
            system_->initialise(timeStep_, restartForces_);
        Info<< "demCloud " << cloudName_ << ": " << nParticlesGlobal()
            << " particles, " << species_.size() << " species, "
            << system_->walls().size() << " walls, contact model "
            << system_->settings().contactModel.c_str() << ", Verlet skin "
            << system_->skin() << " m" << nl
            << system_->species().summary().c_str() << nl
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

    // The progress table: a new column is one addColumn here and one cell
    // in the same place in write()
    progress_.addColumn("Time", 11);
    progress_.addColumn("steps", 10);
    progress_.addColumn("particles", 10);
    progress_.addColumn("contacts", 10);
    progress_.addColumn("kinetic [J]", 11);
    progress_.addColumn("wall/sim [s/s]", 11);
    progress_.addColumn("ETA", 9);
    progress_.addColumn("exchange [%]", 9);
    if (exchange_)
    {
        progress_.addColumn("migrations", 10);
        progress_.addColumn("rebuilds", 8);
        progress_.addColumn("imbalance", 9);
    }

    writeFrames(true);
}


void Foam::demCloud::writeFrames(bool start)
{
    const scalar t = mesh_.time().value();
    const bool snapshot =
        snapshots_ && (start || t >= nextSnapshot_ - 1e-6*snapshotInterval_);
    const bool frame =
        graphics_ && (start || graphics_->due(t, mesh_.time().deltaTValue()));
    if (!snapshot && !frame)
    {
        return;
    }
    const scalar t0 = clock_.elapsedTime();
    const demParticleColumns c(columns(false));
    if (frame)
    {
        graphics_->post(c, nParticlesGlobal(), t);
        graphics_->addHandOverTime(clock_.elapsedTime() - t0);
    }
    if (snapshot)
    {
        snapshots_->write(c, t);
        while (!start && nextSnapshot_ <= t + 1e-6*snapshotInterval_)
        {
            nextSnapshot_ += snapshotInterval_;
        }
    }
}


void Foam::demCloud::setSpeciesInUse()
{
    // counts per species over all processors; an injected species counts as
    // used from the start (its particles may arrive at any step)
    labelList count(species_.size(), 0);
    scalar dParticles = 0;
    const auto& P = system_->particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.ghost[i]) continue;
        ++count[P.species[i]];
        dParticles = max(dParticles, 2*P.radius[i]);
    }
    Pstream::listCombineGather(count, plusEqOp<label>());
    Pstream::listCombineScatter(count);
    reduce(dParticles, maxOp<scalar>());
    if (injection_)
    {
        for (const int s : injection_->insertion().settings().species)
        {
            count[s] = max(count[s], label(1));
        }
    }
    scalar d = 0;
    wordList unused;
    std::vector<bool> used(species_.size(), false);
    forAll(count, s)
    {
        if (count[s] > 0)
        {
            d = max(d, species_[s].dMax());
            used[s] = true;
        }
        else
        {
            unused.append(word(species_[s].name));
        }
    }
    if (d > 0)
    {
        d = max(d, dParticles);
        system_->setSizeDiameter(d);
        system_->setSpeciesInUse(used);
        if (unused.size())
        {
            Info<< "demCloud " << cloudName_ << ": species " << unused
                << " without particles or injection: the time-step check "
                << "leaves out their pairs; the Verlet skin, the halo "
                << "and the spatial order's cells follow the largest diameter "
                << "in use, "
                << d << " m" << endl;
        }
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
    const scalar exchange0 = exchange_ ? exchange_->exchangeTime() : 0;
    if (runStart_ < 0)
    {
        // the wall-clock rate counts from the start of the first step
        runStart_ = t0;
    }
    if (fluidStepMultiple_)
    {
        const scalar ratio = deltaT/timeStep_;
        if (ratio < 1 - 1e-9 || mag(ratio - std::round(ratio)) > 1e-9*ratio)
        {
            FatalIOErrorInFunction(dict_)
                << "The fluid step deltaT = " << deltaT << " s (system/"
                << "controlDict, at time " << mesh_.time().timeName() << ") is "
                << ratio << " times keyword 'timeStep' = " << timeStep_
                << " s: with 'fluidStepMultiple yes' it must be a whole "
                << "multiple of it (allowed: deltaT = n timeStep, n = 1, 2, "
                << "...; or set 'fluidStepMultiple no')" << exit(FatalIOError);
        }
    }
    // walls start moving at the first step that begins at or after their start
    applyDemWallMotions
    (
        wallMotions_, mesh_.time().value() - deltaT, system_->walls()
    );
    const bool recordContacts = contactOutput_ && mesh_.time().writeTime();
    if (recordContacts) system_->setContactRecording(true, contactOutputIds_);
    // new order keys of the pair sums every orderKeyInterval steps of the
    // case: the time index is the same on every processor and in a run
    // restarted from any written time (the keys between are read back)
    if
    (
        system_->settings().spatialSumOrder
     && (keysAtStart_ || mesh_.time().timeIndex() % orderKeyInterval_ == 0)
    )
    {
        system_->setOrderKeys();
        keysAtStart_ = false;
    }
    try
    {
        system_->advance(deltaT);
        if (recordContacts)
        {
            writeContacts();
            system_->setContactRecording(false);
        }
        // the particles due by the end of this step (placed before the
        // redistribution below, which builds their ghosts and lists)
        if (injection_)
        {
            injection_->inject(*system_, exchange_.get());
        }
        // every particle on the processor of its cell, periodic positions
        // wrapped: the state a write and a restart read back, and what the
        // fluid coupling needs after each of its steps. A DEM-only run
        // skips it in between (a rebuild changes no force: contacts are
        // found within the skin and summed in partner-id order), which
        // saves a migration and a list build per case time step.
        if
        (
            redistributeEveryStep_
         || system_->settings().periodic.any()
         || mesh_.time().writeTime()
        )
        {
            system_->redistribute();
            placed_ = true;
        }
        else
        {
            placed_ = false;
        }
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
    catch (const dem::parameterError& err)
    {
        // a setting that a state reached in the run makes invalid (e.g. the
        // neighbour grid of a periodic box): an error, not a terminate
        FatalErrorInFunction
            << "Cloud " << cloudName_ << ", time " << mesh_.time().timeName()
            << ", DEM step " << system_->stepIndex() << ": " << err.what()
            << exit(FatalError);
    }
    wallTime_ += clock_.elapsedTime() - t0;
    if (exchange_) exchangeWallTime_ += exchange_->exchangeTime() - exchange0;
    simulatedSinceStart_ += deltaT;

    writeFrames(false);
}


void Foam::demCloud::writeContacts() const
{
    const Time& time = mesh_.time();
    const fileName dir = time.globalPath()/"postProcessing"/"demContacts"/time.timeName();
    mkDir(dir);
    const word name = Pstream::parRun()
        ? word("contacts.processor" + Foam::name(Pstream::myProcNo()) + ".dat")
        : word("contacts.dat");
    OFstream os(dir/name);
    os.precision(10);
    os  << "# contacts of the last DEM step before time " << time.timeName()
        << " (kind: 0 pair, 1 plane, 2 cylinder, 3 surface; b: partner origProcId origId,"
        << " or the wall index)" << nl
        << "# aProc aId kind bProc bId overlap nx ny nz px py pz Fn Ftx Fty Ftz"
        << " Mrx Mry Mrz slip" << nl;
    for (const dem::contactRecord& c : system_->contactRecords())
    {
        os  << dem::origProcOf(c.a) << ' ' << label(dem::origIdOf(c.a)) << ' ' << c.kind << ' ';
        if (c.kind == 0)
        {
            os << dem::origProcOf(c.b) << ' ' << label(dem::origIdOf(c.b));
        }
        else
        {
            os << -1 << ' ' << label(c.wall);
        }
        os  << ' ' << c.overlap
            << ' ' << c.normal[0] << ' ' << c.normal[1] << ' ' << c.normal[2]
            << ' ' << c.point[0] << ' ' << c.point[1] << ' ' << c.point[2]
            << ' ' << c.Fn << ' ' << c.Ft[0] << ' ' << c.Ft[1] << ' ' << c.Ft[2]
            << ' ' << c.rollingTorque[0] << ' ' << c.rollingTorque[1] << ' '
            << c.rollingTorque[2] << ' ' << (c.slip ? 1 : 0) << nl;
    }
}


Foam::demParticleColumns Foam::demCloud::columns(bool withState) const
{
    demParticleColumns c;
    const auto& P = system_->particles();
    std::vector<std::vector<dem::historyRecord>> histories;
    if (withState) system_->historyByParticle(histories);
    // in storage order: a restart reads the particles back in the order of the
    // run it continues (the fluid coupling's sums over particles follow it);
    // with spatialSumOrder that order follows the space, so that the files'
    // order changes between writes (match particles by origProcId, origId)
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.ghost[i]) continue;
        // inside the periodic box (the kernel wraps at its next rebuild)
        dem::vec3 x = P.x[i];
        system_->settings().periodic.wrap(x);
        c.append
        (
            toVector(x), toVector(P.v[i]), toVector(P.omega[i]),
            2*P.radius[i], P.species[i],
            label(dem::origProcOf(P.id[i])), label(dem::origIdOf(P.id[i]))
        );
        if (!withState) continue;
        const std::vector<dem::historyRecord>& records = histories[i];
        labelList keys(5*records.size());
        vectorField values(records.size());
        forAll(values, r)
        {
            const dem::historyRecord& h = records[r];
            keys[5*r] = h.kind;
            keys[5*r + 1] = high32(h.a);
            keys[5*r + 2] = low32(h.a);
            keys[5*r + 3] = high32(h.b);
            keys[5*r + 4] = low32(h.b);
            values[r] = toVector(h.hist);
        }
        c.historyKeys.append(keys);
        c.history.append(values);
        c.force.append(toVector(P.f[i]));
        c.torque.append(toVector(P.torque[i]));
        if (system_->settings().spatialSumOrder) c.orderKey.append(label(P.orderKey[i]));
    }
    return c;
}


void Foam::demCloud::write()
{
    // every processor writes the particles of its own cells
    if (!placed_)
    {
        system_->redistribute();
        placed_ = true;
    }
    writeDemCloud(mesh_, cloudName_, columns());

    const Time& time = mesh_.time();
    label contacts = label(system_->nContacts() + system_->nWallContacts());
    scalar ke = system_->kineticEnergy();
    reduce(contacts, sumOp<label>());
    reduce(ke, sumOp<scalar>());
    // the slowest processor's rate (the processors wait for each other, so
    // they differ little); over the whole run since its first step
    const scalar wall = runStart_ < 0 ? 0 : clock_.elapsedTime() - runStart_;
    const scalar perSecond = returnReduce
    (
        simulatedSinceStart_ > 0 ? wall/simulatedSinceStart_ : scalar(0),
        maxOp<scalar>()
    );
    const scalar left =
        perSecond*max(time.endTime().value() - time.value(), scalar(0));

    std::vector<std::string> cells
    {
        demProgressTable::sig(time.value(), 6),
        demProgressTable::count(system_->stepIndex()),
        demProgressTable::count(nParticlesGlobal()),
        demProgressTable::count(contacts),
        demProgressTable::sig(ke, 5),
        simulatedSinceStart_ > 0 ? demProgressTable::sig(perSecond, 5) : "-",
        simulatedSinceStart_ > 0 ? demProgressTable::hms(left) : "-"
    };
    std::string balance;
    if (exchange_)
    {
        // the largest share over the processors (the share includes waiting
        // for the neighbours: the least loaded processor has the largest)
        const scalar share =
            wallTime_ > 0 ? exchangeWallTime_/wallTime_ : 0;
        cells.push_back
        (
            demProgressTable::sig(100*returnReduce(share, maxOp<scalar>()), 4)
        );
        cells.push_back
        (
            demProgressTable::count(exchange_->nMigrated())
        );
        cells.push_back(demProgressTable::count(exchange_->nRebuilds()));
        // load balance: own particles per processor, max/mean, in the
        // table; the spread and the ghosts on a line of their own
        const label nOwn = exchange_->nOwned();
        const label nGhost = exchange_->nGhosts();
        const scalar mean = scalar(returnReduce(nOwn, sumOp<label>()))/Pstream::nProcs();
        const label maxOwn = returnReduce(nOwn, maxOp<label>());
        const label minOwn = returnReduce(nOwn, minOp<label>());
        const label minGhost = returnReduce(nGhost, minOp<label>());
        const label maxGhost = returnReduce(nGhost, maxOp<label>());
        cells.push_back(demProgressTable::sig(mean > 0 ? maxOwn/mean : 1, 4));
        balance = "particles per processor " + std::to_string(minOwn) + " .. "
            + std::to_string(maxOwn) + " (imbalance max/mean "
            + demProgressTable::sig(mean > 0 ? maxOwn/mean : 1, 4)
            + "), ghosts per processor " + std::to_string(minGhost) + " .. "
            + std::to_string(maxGhost);
        // the work of each processor (its DEM time less the exchange, which
        // holds the waits): a spread here is what the others wait for
        if (simulatedSinceStart_ > 0)
        {
            const scalar work = (wallTime_ - exchangeWallTime_)/simulatedSinceStart_;
            const scalar maxWork = returnReduce(work, maxOp<scalar>());
            const scalar meanWork = returnReduce(work, sumOp<scalar>())/Pstream::nProcs();
            balance += "; work per simulated s " + demProgressTable::sig
                (
                    returnReduce(work, minOp<scalar>()), 4
                )
              + " .. " + demProgressTable::sig(maxWork, 4) + " s (imbalance max/mean "
              + demProgressTable::sig(meanWork > 0 ? maxWork/meanWork : 1, 4) + ")";
        }
    }
    else
    {
        cells.push_back("-");
    }
    progress_.print(Info, cells);
    if (simulatedSinceStart_ > 0)
    {
        // the particles' own cost (evolve only; the slowest processor), for
        // scaling measurements (bench/parallelScaling)
        Info<< "demCloud " << cloudName_ << ": DEM wall time per simulated s "
            << demProgressTable::sig
               (
                   returnReduce(wallTime_/simulatedSinceStart_, maxOp<scalar>()), 5
               ).c_str() << endl;
    }
    if (!balance.empty())
    {
        Info<< "demCloud " << cloudName_ << ": " << balance.c_str() << endl;
    }
    if (injection_)
    {
        injection_->write();
    }
    if (graphics_)
    {
        graphics_->report();
    }
}
