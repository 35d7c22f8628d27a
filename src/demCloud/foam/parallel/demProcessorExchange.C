/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demProcessorExchange.H"
#include "processorPolyPatch.H"
#include "PstreamBuffers.H"
#include "treeBoundBox.H"
#include "Random.H"

#include <cstring>
#include <unordered_set>

namespace
{

using namespace Foam;

//- A flat byte buffer with typed append/read (one per neighbour and stage)
class byteBuffer
{
    std::vector<char> bytes_;
    std::size_t pos_ = 0;

public:

    template<class T>
    void put(const T& v)
    {
        const char* p = reinterpret_cast<const char*>(&v);
        bytes_.insert(bytes_.end(), p, p + sizeof(T));
    }

    template<class T>
    T get()
    {
        T v;
        std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }

    bool done() const { return pos_ >= bytes_.size(); }

    void send(PstreamBuffers& pBufs, label proc) const
    {
        UOPstream os(proc, pBufs);
        os << label(bytes_.size());
        if (!bytes_.empty()) os.write(bytes_.data(), bytes_.size());
    }

    void receive(PstreamBuffers& pBufs, label proc)
    {
        UIPstream is(proc, pBufs);
        label n = 0;
        is >> n;
        bytes_.resize(n);
        pos_ = 0;
        if (n > 0) is.read(bytes_.data(), n);
    }
};


//- The full state of a particle that crosses a processor boundary,
//  including what the fluid coupling set for the current fluid step (a
//  particle that migrates within the step keeps its drag and forces)
struct particleState
{
    dem::particleId id;
    std::int32_t species;
    double radius;
    double dragCoeff, rotDragCoeff;
    dem::vec3 x, v, omega, f, torque, fExt, tExt, uFluid, dragImpulse, omegaFluid;

    static particleState of(const dem::demParticles& P, std::size_t i)
    {
        return
        {
            P.id[i], P.species[i], P.radius[i], P.dragCoeff[i], P.rotDragCoeff[i],
            P.x[i], P.v[i], P.omega[i], P.f[i], P.torque[i],
            P.fExt[i], P.tExt[i], P.uFluid[i], P.dragImpulse[i], P.omegaFluid[i]
        };
    }

    void put(byteBuffer& b) const
    {
        b.put(id); b.put(species); b.put(radius); b.put(dragCoeff); b.put(rotDragCoeff);
        for
        (
            const dem::vec3* v
          : {&x, &this->v, &omega, &f, &torque, &fExt, &tExt, &uFluid, &dragImpulse, &omegaFluid}
        )
        {
            b.put((*v)[0]); b.put((*v)[1]); b.put((*v)[2]);
        }
    }

    static particleState get(byteBuffer& b)
    {
        particleState s;
        s.id = b.get<dem::particleId>();
        s.species = b.get<std::int32_t>();
        s.radius = b.get<double>();
        s.dragCoeff = b.get<double>();
        s.rotDragCoeff = b.get<double>();
        for
        (
            dem::vec3* v
          : {&s.x, &s.v, &s.omega, &s.f, &s.torque, &s.fExt, &s.tExt, &s.uFluid, &s.dragImpulse, &s.omegaFluid}
        )
        {
            for (int k = 0; k < 3; ++k) (*v)[k] = b.get<double>();
        }
        return s;
    }

    //- Append to the system (mass and inertia from the species)
    std::size_t addTo(dem::demSystem& s, bool ghost) const
    {
        const std::size_t i =
            s.addParticle(id, species, 2*radius, x, v, omega, ghost);
        dem::demParticles& P = s.particles();
        P.f[i] = f;
        P.torque[i] = torque;
        P.fExt[i] = fExt;
        P.tExt[i] = tExt;
        P.dragCoeff[i] = dragCoeff;
        P.uFluid[i] = uFluid;
        P.dragImpulse[i] = dragImpulse;
        P.rotDragCoeff[i] = rotDragCoeff;
        P.omegaFluid[i] = omegaFluid;
        return i;
    }
};

//- Send each neighbour its ghosts, add the ones received (recv: their
//  storage indices, -1 for a particle this processor has already)
void exchangeGhosts
(
    const labelList& neighbours_,
    dem::demSystem& s,
    const std::vector<byteBuffer>& out,
    std::unordered_set<dem::particleId>& present,
    List<DynamicList<label>>& recv
)
{
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    forAll(neighbours_, n) out[n].send(pBufs, neighbours_[n]);
    pBufs.finishedSends();
    forAll(neighbours_, n)
    {
        byteBuffer in;
        in.receive(pBufs, neighbours_[n]);
        while (!in.done())
        {
            const particleState st = particleState::get(in);
            // a particle this processor has already (own or ghost) is dropped
            recv[n].append
            (
                present.insert(st.id).second ? label(st.addTo(s, true)) : -1
            );
        }
    }
}

} // End anonymous namespace


bool Foam::demProcessorExchange::nearPatch(const point& x, label n) const
{
    const auto& tree = trees_[n];
    if (!tree) return false;
    const pointIndexHit hit = tree->findNearest(x, sqr(haloWidth_));
    return hit.hit();
}


void Foam::demProcessorExchange::globalInventory
(
    const dem::demSystem& s,
    label& n,
    scalar& mass,
    scalar& idSum,
    scalar& idSqSum
) const
{
    const dem::demParticles& P = s.particles();
    n = 0;
    mass = idSum = idSqSum = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.ghost[i]) continue;
        ++n;
        mass += P.mass[i];
        // exact in double up to 2^53: ids below ~1e7 for 1e8 particles
        const scalar id = scalar(dem::origIdOf(P.id[i]))
          + 1e9*scalar(dem::origProcOf(P.id[i]));
        idSum += id;
        idSqSum += id*id;
    }
    reduce(n, sumOp<label>());
    reduce(mass, sumOp<scalar>());
    reduce(idSum, sumOp<scalar>());
    reduce(idSqSum, sumOp<scalar>());
}


void Foam::demProcessorExchange::verifyInventory(const dem::demSystem& s) const
{
    label n;
    scalar mass, idSum, idSqSum;
    globalInventory(s, n, mass, idSum, idSqSum);
    if
    (
        n != nGlobal0_
     || mag(mass - mass0_) > 1e-9*mass0_
     || idSum != idSum0_
     || idSqSum != idSqSum0_
    )
    {
        FatalErrorInFunction
            << "DEM particles lost or duplicated at step " << s.stepIndex()
            << ": " << n << " particles (expected " << nGlobal0_ << "), mass "
            << mass << " (expected " << mass0_ << "), id sums " << idSum
            << ", " << idSqSum << " (expected " << idSum0_ << ", "
            << idSqSum0_ << ")" << exit(FatalError);
    }
}


Foam::demProcessorExchange::demProcessorExchange
(
    const fvMesh& mesh,
    scalar haloWidth,
    bool checkEveryStep
)
:
    mesh_(mesh),
    haloWidth_(haloWidth),
    checkEveryStep_(checkEveryStep),
    nGlobal0_(-1),
    mass0_(0),
    idSum0_(0),
    idSqSum0_(0),
    nMigrated_(0),
    nRebuilds_(0),
    clock_(),
    exchangeTime_(0)
{
    // Neighbours and the faces of the processor patches towards each
    DynamicList<label> procs;
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    for (const polyPatch& pp : patches)
    {
        const auto* ppp = isA<processorPolyPatch>(pp);
        if (ppp && pp.size() && !procs.found(ppp->neighbProcNo()))
        {
            procs.append(ppp->neighbProcNo());
        }
    }
    Foam::sort(procs);
    neighbours_.transfer(procs);

    trees_.resize(neighbours_.size());
    Random rnd(123456);
    forAll(neighbours_, n)
    {
        DynamicList<label> faces;
        for (const polyPatch& pp : patches)
        {
            const auto* ppp = isA<processorPolyPatch>(pp);
            if (ppp && ppp->neighbProcNo() == neighbours_[n])
            {
                forAll(pp, i) faces.append(pp.start() + i);
            }
        }
        treeBoundBox bb(mesh_.points());
        bb = bb.extend(rnd, 1e-4);
        bb.min() -= point::uniform(haloWidth_);
        bb.max() += point::uniform(haloWidth_);
        trees_[n].reset
        (
            new indexedOctree<treeDataFace>
            (
                treeDataFace(false, mesh_, faces),
                bb, 8, 10, 3.0
            )
        );
    }

    send1_.setSize(neighbours_.size());
    send2_.setSize(neighbours_.size());
    recv1_.setSize(neighbours_.size());
    recv2_.setSize(neighbours_.size());
}


bool Foam::demProcessorExchange::globalRebuild(bool localNeedsRebuild)
{
    const scalar t0 = clock_.elapsedTime();
    reduce(localNeedsRebuild, orOp<bool>());
    exchangeTime_ += clock_.elapsedTime() - t0;
    return localNeedsRebuild;
}


void Foam::demProcessorExchange::migrate(dem::demSystem& s)
{
    dem::demParticles& P = s.particles();

    std::vector<byteBuffer> out(neighbours_.size());
    DynamicList<label> leaving;
    const dem::demPeriodicBox& periodic = s.settings().periodic;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.ghost[i]) continue;
        // a particle through a cyclic end is back in the box (and on this
        // processor: periodic directions are not decomposed); the kernel's
        // list build that follows wraps the same way
        periodic.wrap(P.x[i]);
        const point x(P.x[i][0], P.x[i][1], P.x[i][2]);
        if (mesh_.findCell(x, polyMesh::CELL_TETS) < 0) leaving.append(label(i));
    }
    std::vector<std::vector<dem::historyRecord>> histories;
    if (leaving.size()) s.historyByParticle(histories);

    for (const label i : leaving)
    {
        // Left the local cells: to every neighbour it is near
        const point x(P.x[i][0], P.x[i][1], P.x[i][2]);
        const particleState st = particleState::of(P, i);
        const std::vector<dem::historyRecord>& hist = histories[i];
        label nCandidates = 0;
        forAll(neighbours_, n)
        {
            if (!nearPatch(x, n)) continue;
            ++nCandidates;
            st.put(out[n]);
            out[n].put(std::uint32_t(hist.size()));
            for (const dem::historyRecord& h : hist)
            {
                out[n].put(h.kind); out[n].put(h.a); out[n].put(h.b);
                out[n].put(h.hist[0]); out[n].put(h.hist[1]); out[n].put(h.hist[2]);
            }
        }
        if (nCandidates == 0)
        {
            FatalErrorInFunction
                << "DEM particle origProcId " << dem::origProcOf(P.id[i])
                << " origId " << label(dem::origIdOf(P.id[i])) << " at " << x
                << " left the mesh of processor " << Pstream::myProcNo()
                << " away from any processor patch (through a wall?);"
                << " DEM step " << s.stepIndex() << exit(FatalError);
        }
    }
    // The old ghosts go (the storage indices above are spent), then the
    // emigrants, found by id
    std::unordered_set<dem::particleId> gone;
    for (const label i : leaving) gone.insert(P.id[i]);
    P.clearGhosts();
    for (std::size_t k = P.size(); k-- > 0;)
    {
        if (gone.count(P.id[k])) s.removeParticle(k);
    }

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    forAll(neighbours_, n) out[n].send(pBufs, neighbours_[n]);
    pBufs.finishedSends();

    label adopted = 0;
    forAll(neighbours_, n)
    {
        byteBuffer in;
        in.receive(pBufs, neighbours_[n]);
        while (!in.done())
        {
            const particleState st = particleState::get(in);
            std::vector<dem::historyRecord> hist(in.get<std::uint32_t>());
            for (dem::historyRecord& h : hist)
            {
                h.kind = in.get<decltype(h.kind)>();
                h.a = in.get<decltype(h.a)>();
                h.b = in.get<decltype(h.b)>();
                for (int k = 0; k < 3; ++k) h.hist[k] = in.get<double>();
            }
            const point x(st.x[0], st.x[1], st.x[2]);
            if (mesh_.findCell(x, polyMesh::CELL_TETS) >= 0)
            {
                st.addTo(s, false);
                s.importHistory(st.id, hist);
                ++adopted;
            }
        }
    }

    // No particle lost, none adopted twice
    label nLeft = leaving.size();
    reduce(nLeft, sumOp<label>());
    reduce(adopted, sumOp<label>());
    if (nLeft != adopted)
    {
        FatalErrorInFunction
            << nLeft << " DEM particles left their processors at step "
            << s.stepIndex() << " but " << adopted << " were adopted: a "
            << "particle moved further than the halo width " << haloWidth_
            << " m in one rebuild interval, sits exactly on a processor face, or"
            << " its centre left the mesh through a wall (an overlap larger than"
            << " its radius: the stiffness is too low for the impact velocity)"
            << exit(FatalError);
    }
    nMigrated_ += nLeft;
}


void Foam::demProcessorExchange::buildGhosts(dem::demSystem& s)
{
    dem::demParticles& P = s.particles();
    const label nNbr = neighbours_.size();

    std::unordered_set<dem::particleId> present;
    for (std::size_t i = 0; i < P.size(); ++i) present.insert(P.id[i]);

    // Stage 1: own particles near each patch
    std::vector<byteBuffer> out(nNbr);
    forAll(neighbours_, n)
    {
        send1_[n].clear();
        send2_[n].clear();
        recv1_[n].clear();
        recv2_[n].clear();
    }
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const point x(P.x[i][0], P.x[i][1], P.x[i][2]);
        forAll(neighbours_, n)
        {
            if (nearPatch(x, n))
            {
                send1_[n].append(label(i));
                particleState::of(P, i).put(out[n]);
            }
        }
    }

    exchangeGhosts(neighbours_, s, out, present, recv1_);

    // Stage 2: forward the new ghosts to the other neighbours they are near
    // (processors meeting only at an edge or corner). The owner, the
    // neighbour they came from, gets none back; a receiver that has the
    // particle already drops the copy.
    std::vector<byteBuffer> out2(nNbr);
    forAll(neighbours_, from)
    {
        for (const label i : recv1_[from])
        {
            if (i < 0) continue;
            const point x(P.x[i][0], P.x[i][1], P.x[i][2]);
            forAll(neighbours_, n)
            {
                if (n != from && nearPatch(x, n))
                {
                    send2_[n].append(i);
                    particleState::of(P, i).put(out2[n]);
                }
            }
        }
    }
    exchangeGhosts(neighbours_, s, out2, present, recv2_);
}


void Foam::demProcessorExchange::transferState
(
    dem::demSystem& s,
    const List<DynamicList<label>>& send,
    const List<DynamicList<label>>& recv
) const
{
    // Between rebuilds the routing is fixed and both sides know the counts:
    // direct non-blocking messages of 23 doubles per particle (x, v, omega,
    // f, torque, and the fluid's uFluid, omegaFluid, beta and beta_r that a
    // ghost's predicted velocities need), only between neighbours that have
    // something to exchange
    constexpr int nd = 23;
    dem::demParticles& P = s.particles();
    const label nNbr = neighbours_.size();
    std::vector<std::vector<double>> out(nNbr), in(nNbr);
    const label startRequest = UPstream::nRequests();
    const int tag = UPstream::msgType() + 314;

    for (label n = 0; n < nNbr; ++n)
    {
        if (recv[n].empty()) continue;
        in[n].resize(nd*recv[n].size());
        UIPstream::read
        (
            UPstream::commsTypes::nonBlocking, neighbours_[n],
            reinterpret_cast<char*>(in[n].data()),
            std::streamsize(in[n].size()*sizeof(double)), tag
        );
    }
    for (label n = 0; n < nNbr; ++n)
    {
        if (send[n].empty()) continue;
        std::vector<double>& b = out[n];
        b.reserve(nd*send[n].size());
        for (const label i : send[n])
        {
            for (const dem::vec3* v : {&P.x[i], &P.v[i], &P.omega[i], &P.f[i], &P.torque[i], &P.uFluid[i], &P.omegaFluid[i]})
            {
                b.push_back((*v)[0]); b.push_back((*v)[1]); b.push_back((*v)[2]);
            }
            b.push_back(P.dragCoeff[i]);
            b.push_back(P.rotDragCoeff[i]);
        }
        UOPstream::write
        (
            UPstream::commsTypes::nonBlocking, neighbours_[n],
            reinterpret_cast<const char*>(b.data()),
            std::streamsize(b.size()*sizeof(double)), tag
        );
    }
    UPstream::waitRequests(startRequest);

    for (label n = 0; n < nNbr; ++n)
    {
        const double* d = in[n].data();
        for (const label i : recv[n])
        {
            if (i >= 0)
            {
                for (dem::vec3* v : {&P.x[i], &P.v[i], &P.omega[i], &P.f[i], &P.torque[i], &P.uFluid[i], &P.omegaFluid[i]})
                {
                    (*v)[0] = d[0]; (*v)[1] = d[1]; (*v)[2] = d[2];
                    d += 3;
                }
                P.dragCoeff[i] = *d++;
                P.rotDragCoeff[i] = *d++;
            }
            else
            {
                d += nd;
            }
        }
    }
}


void Foam::demProcessorExchange::rebuild(dem::demSystem& s)
{
    if (nGlobal0_ < 0)
    {
        globalInventory(s, nGlobal0_, mass0_, idSum0_, idSqSum0_);
    }
    const scalar t0 = clock_.elapsedTime();
    migrate(s);     // also removes the old ghosts
    buildGhosts(s);
    s.markModified();
    ++nRebuilds_;
    verifyInventory(s);
    exchangeTime_ += clock_.elapsedTime() - t0;
}


void Foam::demProcessorExchange::update(dem::demSystem& s)
{
    const scalar t0 = clock_.elapsedTime();
    transferState(s, send1_, recv1_);
    transferState(s, send2_, recv2_);
    if (checkEveryStep_)
    {
        verifyInventory(s);
    }
    exchangeTime_ += clock_.elapsedTime() - t0;
}
