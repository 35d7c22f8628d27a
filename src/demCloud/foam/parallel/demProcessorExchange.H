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
      its cells adopts it. The global particle count is checked at every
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

SourceFiles
    demProcessorExchange.C
\*---------------------------------------------------------------------------*/

#ifndef demProcessorExchange_H
#define demProcessorExchange_H

#include "fvMesh.H"
#include "indexedOctree.H"
#include "treeDataFace.H"
#include "clockTime.H"
#include "demSystem.H"

#include <memory>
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

        //- Ghost routing of the last rebuild, per neighbour (index in
        //  neighbours_): storage indices sent in stage 1 (own particles) and
        //  stage 2 (forwarded ghosts); storage indices of the ghosts received
        //  in each stage (-1: a duplicate, not stored)
        List<DynamicList<label>> send1_, send2_;
        List<DynamicList<label>> recv1_, recv2_;

        //- Check particle count, mass and id set at every step
        bool checkEveryStep_;

        //- The global count, mass and id sums they must keep
        label nGlobal0_;
        scalar mass0_, idSum0_, idSqSum0_;

        //- Statistics
        label nMigrated_;
        label nRebuilds_;

        //- Wall time spent in the exchange (incl. waiting for neighbours)
        clockTime clock_;
        scalar exchangeTime_;


    // Private Member Functions

        //- Global count, mass, sum and sum of squares of the ids of own particles
        void globalInventory
        (
            const dem::demSystem& s,
            label& n,
            scalar& mass,
            scalar& idSum,
            scalar& idSqSum
        ) const;

        //- FatalError if the inventory changed
        void verifyInventory(const dem::demSystem& s) const;

        //- Is x within the halo width of the patch towards neighbour n?
        bool nearPatch(const point& x, label n) const;

        //- Send own emigrants to their candidate neighbours; adopt immigrants
        void migrate(dem::demSystem& s);

        //- Build the ghost lists and add the ghosts
        void buildGhosts(dem::demSystem& s);

        //- Send the state of the particles in 'send', write it into 'recv'
        void transferState
        (
            dem::demSystem& s,
            const List<DynamicList<label>>& send,
            const List<DynamicList<label>>& recv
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
        const labelList& neighbours() const { return neighbours_; }
        label nMigrated() const { return nMigrated_; }
        label nRebuilds() const { return nRebuilds_; }

        //- Wall time spent exchanging so far [s]
        scalar exchangeTime() const { return exchangeTime_; }

        // dem::demExchange

            //- All processors rebuild together
            virtual bool globalRebuild(bool localNeedsRebuild);

            //- Migration, then new ghosts (particle storage changes)
            virtual void rebuild(dem::demSystem& s);

            //- New state of the ghosts (storage unchanged)
            virtual void update(dem::demSystem& s);
};

} // End namespace Foam

#endif
