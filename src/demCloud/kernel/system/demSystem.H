/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The DEM kernel's main object: particles, walls, materials, contact model
    and the step loop

        half kick -> drift (wrap, rebuild if max displacement > skin/2)
        -> forces (gravity/buoyancy/external, pair contacts, wall contacts)
        -> half kick + NaN/Inf check

    (velocity Verlet: second order in position, symplectic for conservative
    forces, one force evaluation per step; see docs/dem-kernel.md).

    Usage from the OpenFOAM layer
        demSystem s(table, settings);     // table: demSpeciesTable
        s.walls().addCylinder(...);
        s.addParticle(id, species, d, x, v);
        s.initialise(dt);                 // stability report, throws
        each fluid step: write s.particles().fExt, s.advance(deltaTFluid)
\*---------------------------------------------------------------------------*/
#ifndef demSystem_H
#define demSystem_H

#include "demContactModels.H"
#include "demErrors.H"
#include "demRollingModels.H"
#include "demExchange.H"
#include "demNeighbourSearch.H"
#include "demParticles.H"
#include "demSpecies.H"
#include "demStability.H"
#include "demWalls.H"

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

namespace Foam
{
namespace dem
{

struct demSettings
{
    std::string contactModel = "linearSpringDashpot";
    vec3 gravity = vec3(0, 0, -9.81);
    double skin = 0;               //!< absolute [m]; <= 0: skinFactor*d_max
    double skinFactor = 0.1;
    //- The largest diameter of the particles a run can hold [m] (the cloud
    //  sets it from the species in use: those with particles or an
    //  injection); it scales the skin (skinFactor) and the spatial order's
    //  cells, so that a species listed but never used (a 6.4 mm bead beside
    //  0.7 mm ones) does not widen every list. <= 0: the largest of the
    //  species table and of the particles
    double sizeDiameter = 0;
    //- The species a run can hold particles of (index: species; the cloud
    //  sets it with sizeDiameter): the time-step check resolves only their
    //  pairs (a 1 mm species listed but never used would otherwise set the
    //  sub-steps of a 3 mm bed). Empty, or none true: every species
    std::vector<bool> speciesInUse;
    double timeStepRatio = 10;     //!< require dt <= t_c,min/ratio
    bool autoSubStep = false;      //!< sub-step instead of refusing dt
    double fluidDensity = 0;       //!< buoyancy: F_B = -rho_f V g
    double maxInitialOverlap = 0.05;  //!< fraction of the smaller radius
    bool checkFinite = true;       //!< NaN/Inf check each step
    //- Reorder the particle storage along a Morton curve every n list
    //  builds (0: never). Results are bitwise unaffected; storage indices
    //  then change inside step()/advance(): map particles by particles().id
    int reorderInterval = 0;
    //- Sum each particle's pair forces in increasing partner id (bitwise
    //  independent of storage order, ghosts, decomposition: the pair list
    //  is sorted by (id_a, id_b) and scattered in list order); false: the
    //  list in storage order (reproducible only for the same storage order)
    bool deterministicSum = true;
    //- Pair loop: prefetch the partners' data ahead of the walk from this
    //  many particles (per processor) on: where they no longer fit in the
    //  caches, a mixed bed's partners lie anywhere in memory (measured in
    //  docs/performance.md); below, the prefetches only cost instructions.
    //  No effect on the results
    std::size_t prefetchMinParticles = 65536;
    //- Sum the pair forces in a spatial order (orderKey, id) instead of the
    //  id order, and keep the storage in it: once a bed has mixed, the id
    //  order is spread over the space and the pair loop reads memory at
    //  random. The keys are set by setOrderKeys (the caller decides when, at
    //  the same steps on every processor) and move with the particles, so the
    //  results stay independent of storage, skin, decomposition and restart;
    //  they differ from the id order's at round-off. Not with reorderInterval
    bool spatialSumOrder = false;
    demPeriodicBox periodic;
    //- Stability check: the number of contacts whose explicit dashpots and
    //  springs act on one particle at once (1: a single contact; ~6 bounds a
    //  dense packing); see demStability.H
    double coordinationNumber = 1;

    void validate() const;
};

//- One contact of the last force evaluation (per-contact output)
struct contactRecord
{
    particleId a = 0;         //!< the particle (pairs: the lower id)
    particleId b = 0;         //!< partner particle id (walls: 0)
    int kind = 0;             //!< 0 pair, 1 plane, 2 cylinder, 3 surface
    std::uint32_t wall = 0;   //!< wall or surface index (walls)
    double overlap = 0;
    vec3 normal = vec3::Zero();    //!< from the partner to a
    vec3 point = vec3::Zero();     //!< contact point
    double Fn = 0;                 //!< normal force on a (>0 repulsive)
    vec3 Ft = vec3::Zero();        //!< tangential force on a
    vec3 rollingTorque = vec3::Zero();  //!< rolling resistance torque on a
    bool slip = false;             //!< Coulomb slider active
};

//- Contact springs of one key: tangential (t) and rolling (r), with which
//  of the two are set (bit 1: t, bit 2: r)
struct contactSprings
{
    vec3 t = vec3::Zero();
    vec3 r = vec3::Zero();
    unsigned char has = 0;
};

//- A kick factor (1 - exp(-beta h/m))/beta and the (beta, m) it is for
struct kickFactorMemo
{
    double beta, m, k;
};

class demSystem
{
public:
    struct wallSlot
    {
        std::uint32_t p;
        std::uint32_t w;
        vec3 hist;
        vec3 roll;    //!< rolling spring torque (EPSD)
    };

private:
    demSpeciesTable table_;
    demSettings settings_;
    contactModelType model_;
    rollingModelType rolling_;
    demParticles particles_;
    demWalls walls_;
    demNeighbourSearch search_;

    std::vector<demPairSlot> pairs_;
    std::vector<vec3> pairHist_;    //!< tangential springs, parallel to pairs_
    std::vector<vec3> pairRoll_;    //!< rolling springs (EPSD only), parallel to pairs_
    std::vector<std::uint32_t> touching_;   //!< slots in contact this step (pair loop scratch)
    //- Per slot, fixed between builds: m* and R* (parallel to pairs_)
    struct pairConstants { double mEff; double rEff; };
    std::vector<pairConstants> pairConst_;
    std::vector<std::pair<particleId, particleId>> pairKeys_;
    std::vector<std::array<std::uint32_t, 2>> pairOrderKeys_;   //!< orderKey of a, b at the build
    std::vector<std::pair<std::uint32_t, particleId>> planeKeys_;
    std::vector<std::pair<std::uint32_t, particleId>> cylKeys_;
    std::vector<wallSlot> planeSlots_;
    std::vector<wallSlot> cylSlots_;
    std::vector<std::uint32_t> triCandStart_;   //!< CSR per (surface, particle) entry
    std::vector<std::uint32_t> triCandParticle_;
    std::vector<std::uint32_t> triCandSurface_;
    std::vector<std::uint32_t> triCand_;
    //- Contact histories of a (surface, particle) entry: up to maxTriContacts
    //  features (face/edge/vertex keys) with their tangential springs
    static constexpr int maxTriContacts = 6;
    struct triHistory
    {
        int n = 0;
        std::array<std::uint64_t, maxTriContacts> key{};
        std::array<vec3, maxTriContacts> hist;
        std::array<vec3, maxTriContacts> roll;
    };
    std::vector<triHistory> triHist_;                       //!< per entry
    std::vector<std::pair<std::uint32_t, particleId>> triKeys_;  //!< (surface, id)

    demExchange* exchange_ = nullptr;   //!< parallel hooks (not owned)
    //- Imported springs waiting for the next list build
    std::vector<std::pair<std::pair<particleId, particleId>, contactSprings>> pendingPairs_;
    std::vector<std::pair<std::pair<std::uint32_t, particleId>, contactSprings>> pendingPlanes_;
    std::vector<std::pair<std::pair<std::uint32_t, particleId>, contactSprings>> pendingCyls_;
    std::vector<std::pair<std::pair<std::uint32_t, particleId>,
        std::pair<std::uint64_t, contactSprings>>> pendingTri_;

    bool recordContacts_ = false;
    std::vector<particleId> recordOnly_;    //!< sorted; empty: all contacts
    std::vector<contactRecord> records_;

    std::vector<vec3> x0_;     //!< positions at the last build
    std::vector<vec3> vEnd_;   //!< predicted end-of-step velocity (dashpots)
    std::vector<vec3> wEnd_;   //!< predicted end-of-step angular velocity
    //- The drag kicks' factors per particle, with the (beta, m) they were
    //  computed from: the coupling changes beta once per fluid step, the
    //  kicks use it three times per sub-step
    std::vector<kickFactorMemo> kickV_;   //!< translation: (beta, m)
    std::vector<kickFactorMemo> kickW_;   //!< rotation: (beta_r, I)
    double kickH_ = 0;              //!< the half step the factors are for
    double skin_ = 0;
    double dt_ = 0;            //!< requested step
    double dtSub_ = 0;         //!< sub-step actually integrated
    stabilityReport report_;
    bool initialised_ = false;
    bool needRebuild_ = true;
    bool keysChanged_ = false;   //!< order keys set since the last build
    long step_ = 0;
    double time_ = 0;
    std::size_t nRebuilds_ = 0;
    std::size_t nContacts_ = 0;
    std::size_t nWallContacts_ = 0;

    void rebuild();
    //- Permute the particle storage (new index k holds old index perm[k]) and
    //  the per-particle state kept beside it
    void reorderStorage(const std::vector<std::size_t>& perm);
    void computeForces(double dtHist);
    //- Pair contacts (demSystemPairForces.C): dispatch on the model once,
    //  then the loop over the pair list
    void pairForces(double dtHist);
    template<class Model, class Roll> void pairLoop(double dtHist);
    //- Wall contacts (demSystemWallForces.C)
    void wallForces(double dtHist);
    template<class Model, class Roll> void wallLoop(double dtHist);
    //- Throw the numericalError of particle i whose centre reached analytic
    //  wall w (kind 1 plane, 2 cylinder) at distance dist <= 0
    [[noreturn]] void wallPassed(std::uint32_t i, int kind, std::uint32_t w, double dist) const;
    bool recorded(particleId a, particleId b) const;
    void buildWallCandidates();
    void checkInitialOverlaps() const;
    void substep();

public:
    demSystem(const demSpeciesTable& table, const demSettings& settings);

    demParticles& particles() { return particles_; }
    const demParticles& particles() const { return particles_; }
    demWalls& walls() { return walls_; }
    const demWalls& walls() const { return walls_; }
    const demSpeciesTable& species() const { return table_; }
    const demSettings& settings() const { return settings_; }
    contactModelType model() const { return model_; }
    rollingModelType rollingModel() const { return rolling_; }

    //- Add a particle of species s with diameter d; returns storage index
    std::size_t addParticle
    (
        particleId id, int s, double d, const vec3& x,
        const vec3& v = vec3::Zero(), const vec3& omega = vec3::Zero(),
        bool ghost = false
    );
    void removeParticle(std::size_t i);
    //- Call after changing particle storage directly (add/remove/reorder)
    void markModified() { needRebuild_ = true; }
    //- Reorder storage by stable id (better locality of the pair loop)
    void sortById();
    //- Reorder storage by (orderKey, id), the pair sums' order (the own
    //  particles before the ghosts); rebuilds the lists at the next step
    void sortByOrderKey();
    //- Spatial order keys from the positions now (spatialSumOrder): cells of
    //  sizeDiameter (<= 0: the largest diameter of the species table), 10
    //  bits per direction (z slowest, periodic in 1024 cells); call at the
    //  same step everywhere (all processors, a restarted run), e.g. every n
    //  fluid steps. Takes effect at the next list build, which it requests
    void setOrderKeys();

    //- Stability analysis + dt check, initial overlap check, first forces
    //  (restartForces: keep the f/torque already in the arrays, e.g. read
    //  from a restart, instead of evaluating them)
    const stabilityReport& initialise(double dt, bool restartForces = false);

    //- Parallel hooks, called between drift and forces every step (the
    //  object is not owned; nullptr: serial)
    void setExchange(demExchange* e) { exchange_ = e; }

    //- demSettings::sizeDiameter, known once the particles are read (before
    //  initialise; throws parameterError unless finite and >= 0)
    void setSizeDiameter(double d);

    //- demSettings::speciesInUse, known once the particles are read (before
    //  initialise; throws parameterError unless one entry per species)
    void setSpeciesInUse(std::vector<bool> used);

    //- The diameter the skin and the order keys' cells follow:
    //  demSettings::sizeDiameter, or if unset the largest of the species
    //  table and of the particles held here
    double sizeDiameter() const;

    //- The Verlet skin the lists will use: demSettings::skin, or skinFactor
    //  times sizeDiameter() (initialise sets skin() to it; the parallel
    //  layer sizes its halo with it before)
    double verletSkin() const;

    //- Contact springs of every particle (index = storage index): pair
    //  records appear for both partners
    void historyByParticle(std::vector<std::vector<historyRecord>>& out) const;

    //- Springs of particle id (after a migration or a restart); taken into
    //  the lists at the next build (which this requests)
    void importHistory(particleId id, const std::vector<historyRecord>& records);

    //- Hand every particle to the processor that owns its position (through
    //  the exchange, if any), wrap periodic positions and rebuild the lists:
    //  after it each particle lies in its own processor's part of the mesh
    //  (what the fluid coupling needs) and positions equal what is written
    void redistribute();
    //- Change the step (re-checked)
    void setTimeStep(double dt);

    //- One step of dt (nSubSteps DEM steps)
    void step();
    //- Integrate over deltaT (e.g. one fluid step) with steps <= dt
    void advance(double deltaT);

    const stabilityReport& stability() const { return report_; }
    long stepIndex() const { return step_; }
    double time() const { return time_; }
    double timeStep() const { return dt_; }
    double skin() const { return skin_; }
    std::size_t nRebuilds() const { return nRebuilds_; }
    //- Touching particle pairs / wall contacts at the last evaluation
    std::size_t nContacts() const { return nContacts_; }
    std::size_t nWallContacts() const { return nWallContacts_; }
    std::size_t nPairSlots() const { return pairs_.size(); }
    double kineticEnergy() const;
    std::size_t memoryBytes() const;
    //- Tangential spring of the pair (ida, idb), zero if none
    vec3 pairHistory(particleId ida, particleId idb) const;

    //- Record every contact of each force evaluation (the records of the
    //  last one are kept; only particles in 'only' if it is not empty;
    //  pairs between an owned particle and a ghost once over the processors)
    void setContactRecording(bool on, std::vector<particleId> only = {});
    const std::vector<contactRecord>& contactRecords() const { return records_; }
};

} // namespace dem
} // namespace Foam

#endif
