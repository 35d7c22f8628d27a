/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demRateInjection

Description
    Rate-based insertion into a region over a time window while the solver
    runs (demParticleFoam, demPimpleFoam): the 'injection' sub-dictionary of
    constant/demCloudProperties. The placement is the kernel's
    (dem::demRateInsertion); this class reads the dictionary, checks the
    region against the mesh, runs one insertion event at the end of every
    case time step, keeps the count across restarts and reports it.

    \verbatim
    injection
    {
        region
        {
            type    box;                 // box { min (..); max (..); }
            min     (0.005 0.005 0.06);  // or cylinder { p1 (..); p2 (..);
            max     (0.045 0.045 0.085); //              radius ..; }
        }
        species     { N3 0.5; A3 0.5; }  // number fractions (normalised)
        rate        2000;                // particles per second, > 0
        start       0.1;                 // window [start, end] [s], optional
        end         0.6;                 // (start 0), end > start
        velocity    (0 0 -0.5);          // initial velocity, optional (0)
        seed        7;                   // optional (1)
        maxAttempts 20;                  // candidate positions per particle,
                                         // optional (20)
    }
    \endverbatim

    Events: after every case time step that ends at t >= start, the
    particles due by t, floor(rate (min(t, end) - start)), that are not yet
    handled are placed (so the count at every write is that number minus the
    failed placements; the fraction carries to the next step). A particle
    tries its maxAttempts candidate positions in order and takes the first
    that overlaps no particle (touching is allowed), no wall of the kernel
    (planes, cylinders, triangulated surfaces), no particle placed before it
    in the same event, and whose centre and six extreme points (x +- r e_i)
    lie inside the mesh. A particle with no such position is counted as
    failed and not retried: the log reports it at every write.

    Determinism: the candidates of particle k are a function of (seed, k)
    only (demRateInsertion.H), so the particles do not depend on the event
    times, on a restart or on the decomposition. In parallel every processor
    draws the same candidates, marks those that overlap its own particles,
    ghosts and walls or whose points it does not find in its cells, one
    reduction (bitwise or) combines the marks (the first attempts of the
    step's particles first; the other attempts, from the first particle that
    needs them on, in a second round only if one does), the choice among the
    free ones is made identically on every processor, and the processor whose
    cells hold the centre (the lowest one of a shared face: a second, small
    reduction) adds the particle. The ghost halo is at least the largest
    diameter plus the skin, so the owner of a centre sees every particle
    that could touch it.

    Ids: (origProcId 0, origId idBase + k), idBase one past the largest
    origId of the particles at the first run with injection.

    Restart: the state (handled, inserted, failed, idBase) is written at
    every write time to <time>/uniform/demInjection (per processor in a
    parallel run; decomposePar and reconstructPar copy the uniform folder)
    and read back at the start time; a start without it (the first run, or
    injection added to a running case) starts with the particles due by the
    start time counted as handled, so none are inserted for the past.

    Log: a start-up line with the settings, and at every write
    \verbatim
    demCloud demCloud: injection inserted 60 of 60 requested (0 failed) by t = 0.04, 80 to come
    \endverbatim

SourceFiles
    demRateInjection.C
\*---------------------------------------------------------------------------*/

#ifndef demRateInjection_H
#define demRateInjection_H

#include "fvMesh.H"
#include "demRateInsertion.H"
#include "demSystem.H"

#include <memory>

namespace Foam
{

class demProcessorExchange;

class demRateInjection
{
    // Private data

        const fvMesh& mesh_;
        const dictionary& dict_;
        word cloudName_;
        std::unique_ptr<dem::demRateInsertion> insertion_;

        //- The counts at the previous write (for the log)
        label insertedAtWrite_;
        label failedAtWrite_;


    // Private Member Functions

        static dem::insertionRegion readRegion(const dictionary& dict);

        //- FatalIOError unless the centres of the smallest spheres at the
        //  region's corners (box; cylinder: axis ends and rims) are inside
        //  the mesh
        void checkRegionInMesh(const dictionary& regionDict, scalar rMin) const;

        //- Which of the centre and the six extreme points of the sphere
        //  (bits 0 .. 6) this processor finds in its cells
        label foundPoints(const dem::vec3& x, scalar r) const;


public:

    //- Read from the cloud dictionary's 'injection' sub-dictionary; the
    //  state from the start time (the particles are already read into s)
    demRateInjection
    (
        const fvMesh& mesh,
        const dictionary& cloudDict,
        const word& cloudName,
        const std::vector<dem::speciesParams>& species,
        const dem::demSystem& s
    );


    // Member functions

        //- One event at the current time (after the DEM has advanced the
        //  time step): the particles due are added to s on the processors
        //  of their cells; exchange (parallel) books them in its inventory
        void inject(dem::demSystem& s, demProcessorExchange* exchange);

        //- Write the state at the current time and log the counts
        void write();

        const dem::demRateInsertion& insertion() const { return *insertion_; }
};

} // End namespace Foam

#endif
