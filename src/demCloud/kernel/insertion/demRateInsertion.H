/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Rate-based insertion during a run (the kernel's part, no mesh):
    particles requested at 'rate' per second over [start, end] inside a box
    or a cylinder, placed without overlap with the particles, the walls and
    each other.

    Request k (k = 0, 1, ...) is due at start + k/rate. By the time t,
    dueBy(t) = floor(rate (min(t, end) - start) + 1e-6) requests are due
    (zero before start): an insertion event at t handles the requests
    [processed, dueBy(t)), so the count follows rate (t - start) to within
    one particle whatever the event times, the fraction carried on.

    Everything about request k is a function of (seed, k) only: its species
    (a Weyl sequence over the number fractions, so each species' count stays
    within about two particles of its share), its diameter (uniform in the
    species' size range) and the centre of each of its maxAttempts candidate
    positions (a counter-based hash, splitmix64, of seed, k, attempt).
    Nothing is drawn from a stream, so there is no generator state: an event
    gives the same particles in a restart and on any number of processors.

    An event is three stages, so that a parallel caller needs one reduction:
      candidates()  every attempt of every request of the event, in order;
      markBlocked() which of them overlap the system's particles (own and
                    ghosts, periodic images) or its walls (each processor
                    marks against its own; the union is the answer); the
                    first attempts first, the others only where needed;
      choose()      per request in order, the first attempt that is not
                    blocked and does not overlap a particle chosen before
                    it in this event; a request with none is counted as
                    failed (not retried later).
    insertDue() is the three for a serial system.

    Inserted particles get the id (origProcId 0, origId idBase + k): unique
    when idBase exceeds every origId of the particles read at the start.

SourceFiles
    demRateInsertion.C
\*---------------------------------------------------------------------------*/
#ifndef demRateInsertion_H
#define demRateInsertion_H

#include "demTypes.H"
#include "demSpecies.H"
#include "demNeighbourSearch.H"

#include <array>
#include <cstdint>
#include <vector>

namespace Foam
{
namespace dem
{

class demSystem;

//- A box (lo, hi) or a cylinder (axis p1 -> p2, radius) that holds the
//  centres of the inserted spheres with their whole volume inside
struct insertionRegion
{
    enum class shape { box, cylinder };
    shape type = shape::box;
    vec3 lo = vec3::Zero();
    vec3 hi = vec3::Zero();
    vec3 p1 = vec3::Zero();
    vec3 p2 = vec3::Zero();
    double radius = 0;

    //- Throws parameterError for an empty box or a degenerate cylinder
    void validate() const;

    //- Whether a sphere of radius r fits inside
    bool fits(double r) const;

    //- The centre of a sphere of radius r from three uniform numbers in
    //  [0, 1) (uniform over the centres that keep the sphere inside)
    vec3 sample(double r, const std::array<double, 3>& u) const;

    //- Axis-aligned bounds of the region
    void bounds(vec3& lo, vec3& hi) const;
};

struct rateInsertionSettings
{
    insertionRegion region;
    std::vector<int> species;       //!< species indices
    std::vector<double> fractions;  //!< their number fractions (> 0; normalised)
    double rate = 0;                //!< requests per second (> 0)
    double start = 0;               //!< [s]
    double end = 0;                 //!< [s] > start
    vec3 velocity = vec3::Zero();   //!< initial velocity
    std::uint64_t seed = 1;
    int maxAttempts = 20;           //!< candidate positions per request
    std::uint64_t idBase = 0;       //!< origId of request 0
};

//- One candidate position of request 'index'
struct insertionCandidate
{
    long index = 0;
    int attempt = 0;
    int species = 0;
    double d = 0;
    vec3 x = vec3::Zero();
};

class demRateInsertion
{
    rateInsertionSettings s_;
    std::vector<double> cumulative_;    //!< cumulative fractions
    std::vector<double> dMin_, dMax_;   //!< per entry of s_.species
    double speciesOffset_ = 0;          //!< Weyl sequence offset from the seed

    //- Requests handled (placed, failed, or skipped: due before the
    //  start of the first run with the insertion), placed, failed
    long processed_ = 0;
    long inserted_ = 0;
    long failed_ = 0;

public:

    //- Validates the settings against the table (throws parameterError)
    demRateInsertion(const rateInsertionSettings& s, const demSpeciesTable& table);

    const rateInsertionSettings& settings() const { return s_; }

    //- Number of requests due by time t
    long dueBy(double t) const;

    //- Species (table index) and diameter of request k
    int speciesOf(long k) const;
    double diameterOf(long k) const;

    //- Centre of attempt a of request k (a sphere of radius r)
    vec3 position(long k, int a, double r) const;

    //- Every attempt of the requests [first, last), request-major
    std::vector<insertionCandidate> candidates(long first, long last) const;

    //- Set blocked[c] for the candidates overlapping a particle of s (own or
    //  ghost; the nearest periodic image) or one of its walls (a centre
    //  closer to a wall than its radius, or behind it). Touching is allowed.
    static void markBlocked
    (
        const demSystem& s,
        const std::vector<insertionCandidate>& c,
        std::vector<unsigned char>& blocked
    );

    //- blocked[] of a candidate not yet marked (choose stops there)
    static constexpr unsigned char unknown = 2;

    //- Per request, the first attempt neither blocked nor overlapping a
    //  candidate chosen before it (the nearest periodic image); the indices
    //  into c, in request order; nFailed: the requests with none. It stops
    //  at the first request that needs a candidate whose mark is 'unknown':
    //  stop is the index of that request's first candidate (c.size() when
    //  every request is decided), the result holds the requests before it.
    //  So a caller can mark the first attempts only, and the rest from stop
    //  on if needed: the choice is the same as with every mark known.
    static std::vector<std::size_t> choose
    (
        const std::vector<insertionCandidate>& c,
        const std::vector<unsigned char>& blocked,
        const demPeriodicBox& periodic,
        long& nFailed,
        std::size_t& stop
    );

    //- The id of request k
    particleId idOf(long k) const { return makeParticleId(0, s_.idBase + std::uint64_t(k)); }

    //- Add candidate c to s with the initial velocity and its body force
    //  (gravity, buoyancy: what the first half kick needs); storage index
    std::size_t add(demSystem& s, const insertionCandidate& c) const;

    //- Mass of candidate c's particle (as demParticles computes it)
    double mass(const demSpeciesTable& table, const insertionCandidate& c) const;

    //- The outcome of one event
    struct eventResult
    {
        long requested = 0;
        long inserted = 0;
        long failed = 0;
    };

    //- Serial: one event at time t into s (markBlocked, choose, add)
    eventResult insertDue(demSystem& s, double t);

    //- Book an event's outcome (a parallel caller that added the particles)
    void record(const eventResult& r);

    // The state (written with the cloud for a restart)

        long processed() const { return processed_; }
        long inserted() const { return inserted_; }
        long failed() const { return failed_; }
        void setState(long processed, long inserted, long failed);
};

} // namespace dem
} // namespace Foam

#endif
