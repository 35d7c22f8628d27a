/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demNeighbourComms

Description
    The messages of the parallel DEM, straight on MPI (MPI_COMM_WORLD, which
    is OpenFOAM v1912's world communicator), so that a DEM step costs what
    the data needs and not what a general stream costs:

    - point-to-point messages with the processors that share a processor
      patch only: non-blocking, into buffers the caller keeps between steps;
    - variable-size exchanges (migration, new ghosts) send their sizes to the
      neighbours first, not through a global all-to-all;
    - the per-step rebuild decision is one non-blocking logical-or
      all-reduce of one int, overlapped with the ghost messages of the same
      step (OpenFOAM v1912 reduces a bool through a gather/scatter tree);
    - the inventory check at rebuilds is one all-reduce of a few doubles.

    MPI types stay in the .C file: users of this header need no MPI headers.

SourceFiles
    demNeighbourComms.C
\*---------------------------------------------------------------------------*/

#ifndef demNeighbourComms_H
#define demNeighbourComms_H

#include "labelList.H"

#include <cstddef>
#include <memory>
#include <vector>

namespace Foam
{

class demNeighbourComms
{
    struct requests;

    //- Processors sharing a processor patch with this one (sorted)
    labelList neighbours_;

    //- Outstanding non-blocking operations
    std::unique_ptr<requests> req_;

    //- Result buffer of the non-blocking all-reduce
    int orIn_ = 0, orOut_ = 0;

    //- Sizes of the variable-size exchange
    std::vector<unsigned long long> sizeOut_, sizeIn_;


public:

    explicit demNeighbourComms(const labelList& neighbours);
    ~demNeighbourComms();

    demNeighbourComms(const demNeighbourComms&) = delete;
    void operator=(const demNeighbourComms&) = delete;

    const labelList& neighbours() const { return neighbours_; }

    //- Post a receive of 'bytes' bytes from neighbour n (index in neighbours)
    void postReceive(label n, void* data, std::size_t bytes, int tag);

    //- Post a send of 'bytes' bytes to neighbour n
    void postSend(label n, const void* data, std::size_t bytes, int tag);

    //- Start the logical or of 'local' over all processors
    void startOr(bool local);

    //- Wait for everything posted; returns the or (false if none started)
    bool waitAll();

    //- Send out[n] to every neighbour n, receive in[n] from it (any sizes,
    //  sizes exchanged with the neighbours first); blocking
    void exchange
    (
        const std::vector<std::vector<char>>& out,
        std::vector<std::vector<char>>& in,
        int tag
    );

    //- Sum n doubles over all processors, in place (one all-reduce)
    static void sumAll(double* values, int n);

    //- Largest of n doubles over all processors, in place
    static void maxAll(double* values, int n);
};

} // End namespace Foam

#endif
