/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demCloud

Description
    The DEM particles of a case on its OpenFOAM mesh: reads
    constant/demCloudProperties, builds the kernel's demSystem (species, wall
    materials, contact model, the walls from the mesh's wall patches,
    gravity from constant/g), reads the particles of the cloud at the start
    time (written by demInsertParticles or a previous run), advances them
    over each time step of the case and writes them at write times in the
    lagrangian layout.

    \verbatim
    cloudName       demCloud;             // lagrangian/<cloudName>
    contactModel    linearSpringDashpot;  // or hertzMindlin
    timeStep        1e-5;                 // DEM step [s]
    timeStepRatio   10;                   // require timeStep <= t_c/ratio
    autoSubStep     no;                   // yes: sub-step instead of refusing
    fluidStepMultiple no;                 // yes: the fluid step (controlDict
                                          // deltaT) must be a whole number
                                          // of timeSteps; no: the DEM step is
                                          // deltaT/ceil(deltaT/timeStep)
    skinFactor      0.1;                  // Verlet skin / largest diameter
                                          // in use (species with particles
                                          // or an injection; the others are
                                          // left out and named in the log)
    characteristicVelocity 1;             // [m/s] for kn from E and Hertz t_c
    fluidDensity    0;                    // [kg/m3] buoyancy (0: none)
    haloWidth       0.0073;               // parallel ghost range [m], at least
                                          // largest diameter in use + skin
                                          // (default)
    checkParticlesEveryStep no;           // parallel: verify count, mass and
                                          // ids every DEM step (else at rebuilds)
    species { ... }                       // demSpeciesDict.H
    wallMaterials { ... }                 // demWallPatches.H
    walls { ... }
    insertion { ... }                     // demRandomInsertion.H (before the run)
    injection { ... }                     // optional: rate-based insertion during
                                          // the run (demRateInjection.H)
    periodic                              // optional: periodic directions
    {                                     // over the mesh's extent (cyclic
        directions  (z);                  // ends; not decomposed across)
    }
    graphics                              // optional: frames for the
    {                                     // graphic process
        interval    100;                  // DEM steps between frames
    }                                     // (demGraphicsSettings.H)
    snapshots                             // optional: ASCII VTK written by
    {                                     // the solver itself
        interval    0.02;                 // simulated s between snapshots
    }
    \endverbatim

    Graphics frames (demGraphicsFeed: handed to a background thread, drawn
    by the separate program demGraphicProcess) go to
    postProcessing/demGraphics/frames. Snapshots (VTK PolyData + a ParaView
    .pvd collection, demSnapshotWriter, written synchronously) go to
    VTK/<cloudName>Snapshots while the run goes.

    The log gets one row of a progress table at every write (header every
    20 rows; demProgressTable), all values over all processors:
    \verbatim
    demCloud |   Time  steps  particles  contacts  kinetic [J]  wall/sim [s/s]
             |    ETA  exchange [%]  [migrations  rebuilds: parallel only]
    \endverbatim
    particles, contacts and kinetic energy summed over the processors; wall
    time per simulated second (the whole run since its first step: fluid,
    DEM, writing) and the estimated time left (ETA, h:mm:ss, at that rate to
    endTime) of the slowest processor; exchange: the largest share over the
    processors of the DEM wall time spent in the parallel exchange (it
    includes waiting for the neighbours, so the least loaded processor has
    the largest share); "-" in serial runs. Numbers at 5 significant digits.

SourceFiles
    demCloud.C
\*---------------------------------------------------------------------------*/

#ifndef demCloud_H
#define demCloud_H

#include "fvMesh.H"
#include "IOdictionary.H"
#include "clockTime.H"
#include "demCloudIO.H"
#include "demSystem.H"
#include "demProcessorExchange.H"
#include "demWallPatches.H"
#include "demSnapshotWriter.H"
#include "demGraphicsFeed.H"
#include "demProgressTable.H"
#include "demRateInjection.H"

#include <memory>
#include <vector>

namespace Foam
{

class demCloud
{
    // Private data

        const fvMesh& mesh_;
        IOdictionary dict_;
        word cloudName_;
        std::vector<dem::speciesParams> species_;
        std::unique_ptr<dem::demSystem> system_;
        scalar timeStep_;

        //- The fluid step must be a whole number of DEM steps
        bool fluidStepMultiple_;

        //- Wall motions with their start times
        List<demScheduledMotion> wallMotions_;

        //- Run-time snapshots (absent unless 'snapshots' is given)
        std::unique_ptr<demSnapshotWriter> snapshots_;
        scalar snapshotInterval_;
        scalar nextSnapshot_;

        //- Frames for the graphic process (absent unless 'graphics' is given)
        std::unique_ptr<demGraphicsFeed> graphics_;

        //- Read forces of the last evaluation with the particles (restart)
        bool restartForces_;

        //- Case time steps between new order keys of the pair sums
        //  (spatialSumOrder), and whether the first step sets them (the
        //  particles were read without keys)
        label orderKeyInterval_;
        bool keysAtStart_;

        //- Migration and halo exchange (parallel runs only)
        std::unique_ptr<demProcessorExchange> exchange_;

        //- Rate-based insertion during the run (absent unless 'injection')
        std::unique_ptr<demRateInjection> injection_;

        //- Per-contact output at write times ('contactOutput'): on, and the
        //  particles it is limited to (empty: all contacts)
        bool contactOutput_ = false;
        std::vector<dem::particleId> contactOutputIds_;

        //- Redistribute after every case time step (the fluid coupling needs
        //  every particle on the processor of its cell); else only before
        //  a write, and in periodic boxes (where wrapping must not depend
        //  on the rebuild times)
        bool redistributeEveryStep_ = false;

        //- Every particle is on the processor of its cell, periodic
        //  positions wrapped (true after a redistribution)
        bool placed_ = true;

        //- Wall-clock accounting for the progress report: the DEM part
        //  (evolve) and the whole run from the first evolve on
        clockTime clock_;
        scalar wallTime_;
        //- The exchange's time within evolve (its start-up and write-time
        //  redistributions lie outside wallTime_: the share stays <= 1)
        scalar exchangeWallTime_ = 0;
        scalar simulatedSinceStart_;
        scalar runStart_;

        //- The progress table of the log (one row per write)
        demProgressTable progress_;


    // Private Member Functions

        dem::demSettings readSettings() const;

        //- Particles of the cloud at the current time into the system (none
        //  if the time has no cloud and the case has an 'injection')
        void readParticles();

        //- The species in use (with particles on any processor, or
        //  injected) into the system: the set whose pairs the time-step
        //  check resolves, and the largest of their diameters and of the
        //  particles read (the skin, the halo, the spatial order's cells);
        //  logs the species left out. Unset if none is in use
        void setSpeciesInUse();

        //- The contacts recorded in this step into
        //  postProcessing/demContacts/<time>/contacts[.processorN].dat
        void writeContacts() const;

        //- The graphics frame and the snapshot due at the current time
        void writeFrames(bool start);


public:

    //- Construct from the mesh; reads the dictionary and the particles
    explicit demCloud(const fvMesh& mesh);

    demCloud(const demCloud&) = delete;
    void operator=(const demCloud&) = delete;


    // Member functions

        const word& name() const { return cloudName_; }
        const dictionary& dict() const { return dict_; }

        //- The processor exchange (parallel runs), else nullptr
        const demProcessorExchange* exchange() const { return exchange_.get(); }

        //- A fluid coupling sets drag on the particles: each step's ghost
        //  state then carries the fluid's fields too (parallel runs)
        void exchangeFluidState()
        {
            if (exchange_) exchange_->exchangeFluidState();
        }
        const std::vector<dem::speciesParams>& species() const { return species_; }
        dem::demSystem& system() { return *system_; }
        const dem::demSystem& system() const { return *system_; }

        //- Number of particles on all processors
        label nParticlesGlobal() const;

        //- Advance the particles over the current time step of the case
        void evolve();

        //- Place every particle on the processor of its cell after every
        //  evolve() (for the fluid coupling), not only before writes
        void redistributeEveryStep(bool on) { redistributeEveryStep_ = on; }

        //- This processor's particles as columns (ghosts excluded), with
        //  their forces and contact histories unless withState is false
        demParticleColumns columns(bool withState = true) const;

        //- Write the particles at the current time; report progress
        void write();
};

} // End namespace Foam

#endif
