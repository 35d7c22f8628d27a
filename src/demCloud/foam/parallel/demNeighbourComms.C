/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demNeighbourComms.H"
#include "error.H"

#include <mpi.h>

struct Foam::demNeighbourComms::requests
{
    std::vector<MPI_Request> list;
};


namespace
{

void check(int rc, const char* what)
{
    if (rc != MPI_SUCCESS)
    {
        FatalErrorInFunction
            << "MPI call " << what << " failed with code " << rc
            << " in the parallel DEM exchange" << Foam::exit(Foam::FatalError);
    }
}

} // End anonymous namespace


Foam::demNeighbourComms::demNeighbourComms(const labelList& neighbours)
:
    neighbours_(neighbours),
    req_(new requests),
    sizeOut_(neighbours.size()),
    sizeIn_(neighbours.size())
{
    req_->list.reserve(4*neighbours.size() + 1);
}


Foam::demNeighbourComms::~demNeighbourComms() = default;


void Foam::demNeighbourComms::postReceive
(
    label n, void* data, std::size_t bytes, int tag
)
{
    req_->list.emplace_back();
    check
    (
        MPI_Irecv(data, int(bytes), MPI_BYTE, int(neighbours_[n]), tag,
            MPI_COMM_WORLD, &req_->list.back()),
        "MPI_Irecv"
    );
}


void Foam::demNeighbourComms::postSend
(
    label n, const void* data, std::size_t bytes, int tag
)
{
    req_->list.emplace_back();
    check
    (
        MPI_Isend(const_cast<void*>(data), int(bytes), MPI_BYTE,
            int(neighbours_[n]), tag, MPI_COMM_WORLD, &req_->list.back()),
        "MPI_Isend"
    );
}


void Foam::demNeighbourComms::startOr(bool local)
{
    orIn_ = local ? 1 : 0;
    orOut_ = 0;
    req_->list.emplace_back();
    check
    (
        MPI_Iallreduce(&orIn_, &orOut_, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD,
            &req_->list.back()),
        "MPI_Iallreduce"
    );
}


bool Foam::demNeighbourComms::waitAll()
{
    if (!req_->list.empty())
    {
        check
        (
            MPI_Waitall(int(req_->list.size()), req_->list.data(),
                MPI_STATUSES_IGNORE),
            "MPI_Waitall"
        );
        req_->list.clear();
    }
    const bool result = orOut_ != 0;
    orOut_ = 0;
    return result;
}


void Foam::demNeighbourComms::exchange
(
    const std::vector<std::vector<char>>& out,
    std::vector<std::vector<char>>& in,
    int tag
)
{
    const label nNbr = neighbours_.size();
    in.resize(nNbr);
    forAll(neighbours_, n)
    {
        sizeOut_[n] = out[n].size();
        postReceive(n, &sizeIn_[n], sizeof(sizeIn_[n]), tag);
        postSend(n, &sizeOut_[n], sizeof(sizeOut_[n]), tag);
    }
    waitAll();
    forAll(neighbours_, n)
    {
        in[n].resize(sizeIn_[n]);
        if (sizeIn_[n]) postReceive(n, in[n].data(), in[n].size(), tag + 1);
        if (sizeOut_[n]) postSend(n, out[n].data(), out[n].size(), tag + 1);
    }
    waitAll();
}


void Foam::demNeighbourComms::sumAll(double* values, int n)
{
    check
    (
        MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_SUM,
            MPI_COMM_WORLD),
        "MPI_Allreduce"
    );
}


void Foam::demNeighbourComms::maxAll(double* values, int n)
{
    check
    (
        MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_MAX,
            MPI_COMM_WORLD),
        "MPI_Allreduce"
    );
}
