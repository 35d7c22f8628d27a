/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demGraphicsSpool

Description
    Hands graphics frames from the solver to a background thread that
    writes them, so that the solver never waits for the disk or for the
    graphic process.

    Three buffers that are swapped, never copied: the solver fills fill(),
    submit() swaps it with the pending slot (a mutex held for the swap
    only), the thread swaps the pending slot with the one it writes. If a
    frame is still pending when the next one is submitted (the thread is
    busy writing), the older one is replaced: it is counted as coalesced
    and never written. The solver's cost per frame is the filling of the
    buffer (its capacity is kept, so no allocation once warm) and the swap.

    The sink is the function that writes a frame (writeDemGraphicsFrame into
    the spool folder in the solver; a test may pass one that blocks, to
    stand for a stalled consumer).

SourceFiles
    demGraphicsSpool.C
\*---------------------------------------------------------------------------*/

#ifndef demGraphicsSpool_H
#define demGraphicsSpool_H

#include "demGraphicsFrame.H"

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace Foam
{

class demGraphicsSpool
{
public:

    //- Writes one frame; returns false on failure (counted, not fatal)
    typedef std::function<bool(const demGraphicsFrame&)> sinkType;

    //- Counters (read at any time from the solver's thread)
    struct counters
    {
        long submitted = 0;
        long written = 0;
        long coalesced = 0;
        long failed = 0;
    };


private:

    // Private data

        sinkType sink_;

        demGraphicsFrame fill_;
        demGraphicsFrame pending_;
        demGraphicsFrame writing_;
        bool hasPending_;
        bool busy_;
        bool stop_;

        std::mutex mutex_;
        std::condition_variable wake_;
        std::condition_variable idle_;

        std::atomic<long> submitted_;
        std::atomic<long> written_;
        std::atomic<long> coalesced_;
        std::atomic<long> failed_;

        std::thread thread_;


    // Private Member Functions

        //- The writer thread's loop
        void run();


public:

    explicit demGraphicsSpool(sinkType sink);

    demGraphicsSpool(const demGraphicsSpool&) = delete;
    void operator=(const demGraphicsSpool&) = delete;

    //- Writes what is pending, then stops the thread
    ~demGraphicsSpool();


    // Member Functions

        //- The buffer to fill for the next frame (solver's thread only)
        demGraphicsFrame& fill() { return fill_; }

        //- Hand the filled buffer over; never waits for the writing
        void submit();

        //- Wait until nothing is pending or being written (the end of a
        //  run, and tests)
        void flush();

        counters count() const;
};

} // End namespace Foam

#endif
