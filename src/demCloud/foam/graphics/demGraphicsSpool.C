/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demGraphicsSpool.H"

#include <utility>

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

Foam::demGraphicsSpool::demGraphicsSpool(sinkType sink)
:
    sink_(std::move(sink)),
    hasPending_(false),
    busy_(false),
    stop_(false),
    submitted_(0),
    written_(0),
    coalesced_(0),
    failed_(0),
    thread_(&demGraphicsSpool::run, this)
{}


Foam::demGraphicsSpool::~demGraphicsSpool()
{
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demGraphicsSpool::run()
{
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;)
    {
        wake_.wait(lock, [this] { return hasPending_ || stop_; });
        if (!hasPending_)
        {
            break;      // stopped with nothing left to write
        }
        std::swap(pending_, writing_);
        hasPending_ = false;
        busy_ = true;

        lock.unlock();
        const bool ok = sink_(writing_);
        lock.lock();

        (ok ? written_ : failed_)++;
        busy_ = false;
        idle_.notify_all();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demGraphicsSpool::submit()
{
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (hasPending_)
        {
            // the writer has not taken the last one yet: the newer wins
            ++coalesced_;
        }
        std::swap(fill_, pending_);
        hasPending_ = true;
        ++submitted_;
    }
    wake_.notify_one();
}


void Foam::demGraphicsSpool::flush()
{
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [this] { return !hasPending_ && !busy_; });
}


Foam::demGraphicsSpool::counters Foam::demGraphicsSpool::count() const
{
    counters c;
    c.submitted = submitted_;
    c.written = written_;
    c.coalesced = coalesced_;
    c.failed = failed_;
    return c;
}
