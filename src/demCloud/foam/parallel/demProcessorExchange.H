/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demProcessorExchange

Description
    Parallel DEM on a decomposed mesh, between the drift and the force
    evaluation of every DEM step (dem::demExchange):

    - ownership: a processor owns the particles whose centres were in its
      cells at the last neighbour-list rebuild;
    - migration (at rebuilds): a particle no longer inside the local cells is
      sent, with its state and its contact history, to the neighbours whose
      processor patches are within the halo width; the one that finds it in
      its cells adopts it. A particle that crossed an edge or corner into a
      processor that shares no patch with the one it left is forwarded once
      more by the neighbours between, like the ghosts below (adopted once if
      both forward it). The global particle count is checked at every
      rebuild: a particle is never lost or duplicated silently;
    - halo (the near-boundary volumes of Ushijima & Nezu, Fig. 1): particles
      within the halo width (largest diameter + skin) of a processor patch are
      sent to that neighbour as read-only ghosts, so that contacts across the
      patch are found as if the neighbour's near-boundary volume were glued
      outside it. Ghosts received from one neighbour are forwarded once to
      the other neighbours they are near, which covers processors that meet
      only at an edge or a corner (the axis of a 4-sector drum). Between
      rebuilds only the ghosts' state is sent, in the same order.

    Only processors that share a processor patch exchange data; no particle
    is ever gathered globally. Each contact across a patch is evaluated on
    both sides from bitwise-identical data, so the result does not depend on
    the decomposition (docs/parallel.md).

    Cost (docs/parallel.md has the model): a step between rebuilds is one
    non-blocking all-reduce of one int overlapped with one message per
    neighbour (plus one per corner neighbour where ghosts are forwarded),
    into buffers kept between steps. A rebuild tests for emigration only the
    particles that were within the halo of a processor patch at the last
    rebuild (the others moved less than skin/2 < halo width and cannot have
    crossed a patch), rejects particles outside a patch's bounding box
    before the face search, exchanges sizes with the neighbours only, and
    checks the inventory with one all-reduce.

SourceFiles
    demProcessorExchange.C
\*---------------------------------------------------------------------------*/

#ifndef demProcessorExchange_H
#define demProcessorExchange_H

#include "fvMesh.H"
#include "indexedOctree.H"
#include "treeDataFace.H"
#include "clockTime.H"
#include "treeBoundBox.H"
#include "demSystem.H"
#include "demNeighbourComms.H"

#include <memory>
#include <unordered_map>
#include <vector>

namespace Foam
{

class demProcessorExchange
:
    public dem::demExchange
{
    // Private data

        const fvMesh& mesh_;

        //- Ghost range: largest diameter + skin
        scalar haloWidth_;

        //- Processors sharing a processor patch with this one
        labelList neighbours_;

        //- Per neighbour: octree of the processor-patch faces towards it
        std::vector<std::unique_ptr<indexedOctree<treeDataFace>>> trees_;

        //- Per neighbour: bounding box of those faces grown by the halo
        //  width (a cheap reject before the octree search)
        std::vector<treeBoundBox> boxes_;

        //- Messages with the neighbours
        std::unique_ptr<demNeighbourComms> comms_;

        //- The system served (set at the first rebuild): the ghost state
        //  sent with the rebuild decision is read from it
        const dem::demSystem* system_ = nullptr;

        //- Its periodic box (copied at each rebuild): the images nearPatch
        //  tests
        dem::demPeriodicBox periodic_;

        //- Every processor neighbours all others (2 processors, or a
        //  decomposition whose sub-domains all touch): the rebuild decision
        //  then travels as one flag in each step's ghost message, with no
        //  all-reduce
        bool flagInState_;

        //- Whether any processor has two or more neighbours (ghosts may be
        //  forwarded: the second ghost stage runs)
        bool forwarding_;

        //- Ghost routing of the last rebuild, per neighbour (index in
        //  neighbours_): storage indices sent in stage 1 (own particles) and
        //  stage 2 (forwarded ghosts); storage indices of the ghosts received
        //  in each stage (-1: a duplicate, not stored)
        List<DynamicList<label>> send1_, send2_;
        List<DynamicList<label>> recv1_, recv2_;

        //- Per storage index at the last rebuild: within the halo width of a
        //  processor patch (the only candidates for emigration)
        std::vector<char> nearPatch_;

        //- The cell of each own particle tested at the last rebuild: the
        //  first guess of the next (a point-in-cell test, not a tree search)
        std::unordered_map<dem::particleId, label> lastCell_;

        //- Storage size at the end of the last rebuild (-1: none yet); a
        //  different size (particles added or removed in between) makes the
        //  next rebuild test every particle
        label routedSize_;

        //- Ghost state buffers of the two stages, kept between steps
        std::vector<std::vector<double>> out1_, in1_, out2_, in2_;

        //- The stage-1 ghost state of this step was received with the
        //  rebuild decision (globalRebuild) and waits to be unpacked
        bool stateReceived_;

        //- Check particle count, mass and id set at every step
        bool checkEveryStep_;

        //- The ghosts' state rounds carry the fluid's fields (uFluid,
        //  omegaFluid, beta, beta_r): a coupled run. Without, a round
        //  carries 15 doubles per ghost instead of 23 (a drum of 300 then
        //  stays below the shared-memory eager limit)
        bool fluidState_;

        //- The global count, mass and id sums they must keep
        label nGlobal0_;
        scalar mass0_, idSum0_, idSqSum0_;

        //- Test-only fault injection (environment DEM_TEST_FAULT, read at
        //  construction; tests/demCloud/foam/parallel/faultInjection.sh):
        //  dropEmigrant        the first emigrant is removed but never sent
        //  duplicateImmigrant  the first adopted particle is adopted twice
        //  leaveMesh           the first particle near a processor patch is
        //                      moved 1 m off, out of every processor's cells
        //  Each fires once, on the lowest processor where it can, so that the
        //  detectors are proven to stop the run with their message.
        word fault_;
        bool faultDone_ = false;

        //- Statistics
        label nMigrated_;
        label nRebuilds_;
        label nOwned_, nGhosts_;     //!< on this processor, last rebuild

        //- Wall time spent in the exchange (incl. waiting for neighbours)
        clockTime clock_;
        scalar exchangeTime_;


    // Private Member Functions

        //- Local count, mass, sum and sum of squares of the ids of own
        //  particles into v[0..3]
        static void localInventory(const dem::demSystem& s, double* v);

        //- FatalError if the summed inventory v[0..3] changed
        void verifyInventory(const dem::demSystem& s, const double* v) const;

        //- Is x, or one of its periodic images, within the halo width of
        //  the patch towards neighbour n? (An image matters where the
        //  decomposition cuts a periodic direction: processorCyclic faces
        //  lie at one end of the box, the particle near the other.)
        bool nearPatch(const point& x, label n) const;

        //- Is x within the halo width of those faces (no images)?
        bool nearFaces(const point& x, label n) const;

        //- Send own emigrants to their candidate neighbours; adopt
        //  immigrants. Returns the numbers that left and were adopted here.
        void migrate(dem::demSystem& s, label& nLeft, label& nAdopted);

        //- Build the ghost lists and add the ghosts
        void buildGhosts(dem::demSystem& s);

        //- Post the state messages of one stage (receives and sends)
        void postState
        (
            const dem::demSystem& s,
            const List<DynamicList<label>>& send,
            const List<DynamicList<label>>& recv,
            std::vector<std::vector<double>>& out,
            std::vector<std::vector<double>>& in,
            int tag,
            const double* flag = nullptr
        );

        //- Write the received state of one stage into the ghosts
        void unpackState
        (
            dem::demSystem& s,
            const List<DynamicList<label>>& recv,
            const std::vector<std::vector<double>>& in,
            label offset = 0
        ) const;


public:

    //- Construct for the mesh's processor patches; checkEveryStep: verify
    //  the particle count, mass and id set at every DEM step (else at every
    //  rebuild only)
    demProcessorExchange
    (
        const fvMesh& mesh,
        scalar haloWidth,
        bool checkEveryStep = false
    );

    virtual ~demProcessorExchange() = default;


    // Member functions

        scalar haloWidth() const { return haloWidth_; }

        //- Send the fluid's fields with each step's ghost state from now on
        //  (the fluid coupling asks for it; every processor the same)
        void exchangeFluidState() { fluidState_ = true; }
        const labelList& neighbours() const { return neighbours_; }
        //- Particles that changed processor since this run started, all processors
        //  together (the same on every processor: from the rebuild's reduction)
        label nMigrated() const { return nMigrated_; }
        label nRebuilds() const { return nRebuilds_; }

        //- Own particles and ghosts on this processor at the last rebuild
        label nOwned() const { return nOwned_; }
        label nGhosts() const { return nGhosts_; }

        //- Wall time spent exchanging so far [s]
        scalar exchangeTime() const { return exchangeTime_; }

        //- Particles added during the run (injection): n particles of the
        //  given total mass and sums of ids and squared ids (as the
        //  inventory counts them: origId + 1e9 origProcId), the same values
        //  on every processor; the inventory checks expect them from now on
        void addToInventory(label n, scalar mass, scalar idSum, scalar idSqSum);

        //- Sum per-particle values over the processors that hold the
        //  particle (owner and ghosts), through the ghost routes of the last
        //  rebuild only: each holder ends with its own values plus what the
        //  others marked in 'publish' contributed (values: nComp per storage
        //  index; the storage must be the one of the last rebuild). The
        //  owner adds its ghosts' shares and sends the total back, so every
        //  holder has the same bits.
        void sumOverHolders
        (
            const dem::demParticles& P,
            const std::vector<bool>& publish,
            label nComp,
            std::vector<scalar>& values
        ) const;

        // dem::demExchange

            //- All processors rebuild together; the decision travels with
            //  the ghost state of the step (used by update())
            virtual bool globalRebuild(bool localNeedsRebuild);

            //- Migration, then new ghosts (particle storage changes)
            virtual void rebuild(dem::demSystem& s);

            //- New state of the ghosts (storage unchanged)
            virtual void update(dem::demSystem& s);
};

} // End namespace Foam

#endif
