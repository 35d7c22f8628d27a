/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demProcessorExchange.H"
#include "processorPolyPatch.H"
#include "treeBoundBox.H"
#include "Random.H"

#include <cstdlib>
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

    std::vector<char>& bytes() { return bytes_; }
};

//- Send every neighbour its buffer, receive theirs (sizes first)
std::vector<byteBuffer> exchangeBuffers
(
    demNeighbourComms& comms,
    std::vector<byteBuffer>& out,
    int tag
)
{
    std::vector<std::vector<char>> o(out.size()), in;
    for (std::size_t n = 0; n < out.size(); ++n) o[n].swap(out[n].bytes());
    comms.exchange(o, in, tag);
    std::vector<byteBuffer> result(in.size());
    for (std::size_t n = 0; n < in.size(); ++n) result[n].bytes().swap(in[n]);
    return result;
}


//- The full state of a particle that crosses a processor boundary,
//  including what the fluid coupling set for the current fluid step (a
//  particle that migrates within the step keeps its drag and forces)
struct particleState
{
    dem::particleId id;
    std::uint32_t orderKey;
    std::int32_t species;
    double radius;
    double dragCoeff, rotDragCoeff;
    dem::vec3 x, v, omega, f, torque, fExt, tExt, uFluid, dragImpulse, omegaFluid;

    static particleState of(const dem::demParticles& P, std::size_t i)
    {
        return
        {
            P.id[i], P.orderKey[i], P.species[i], P.radius[i], P.dragCoeff[i], P.rotDragCoeff[i],
            P.x[i], P.v[i], P.omega[i], P.f[i], P.torque[i],
            P.fExt[i], P.tExt[i], P.uFluid[i], P.dragImpulse[i], P.omegaFluid[i]
        };
    }

    void put(byteBuffer& b) const
    {
        b.put(id); b.put(orderKey); b.put(species); b.put(radius); b.put(dragCoeff); b.put(rotDragCoeff);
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
        s.orderKey = b.get<std::uint32_t>();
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
        P.orderKey[i] = orderKey;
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
    demNeighbourComms& comms,
    dem::demSystem& s,
    std::vector<byteBuffer>& out,
    std::unordered_set<dem::particleId>& present,
    List<DynamicList<label>>& recv,
    int tag
)
{
    std::vector<byteBuffer> in = exchangeBuffers(comms, out, tag);
    for (std::size_t n = 0; n < in.size(); ++n)
    {
        while (!in[n].done())
        {
            const particleState st = particleState::get(in[n]);
            // a particle this processor has already (own or ghost) is dropped
            recv[n].append
            (
                present.insert(st.id).second ? label(st.addTo(s, true)) : -1
            );
        }
    }
}

//- An emigrant: its state, then its contact histories
void putEmigrant
(
    byteBuffer& b,
    const particleState& st,
    const std::vector<dem::historyRecord>& hist
)
{
    st.put(b);
    b.put(std::uint32_t(hist.size()));
    for (const dem::historyRecord& h : hist)
    {
        b.put(h.kind); b.put(h.a); b.put(h.b);
        b.put(h.hist[0]); b.put(h.hist[1]); b.put(h.hist[2]);
    }
}

//- The contact histories that follow an emigrant's state
std::vector<dem::historyRecord> getHistory(byteBuffer& b)
{
    std::vector<dem::historyRecord> hist(b.get<std::uint32_t>());
    for (dem::historyRecord& h : hist)
    {
        h.kind = b.get<decltype(h.kind)>();
        h.a = b.get<decltype(h.a)>();
        h.b = b.get<decltype(h.b)>();
        for (int k = 0; k < 3; ++k) h.hist[k] = b.get<double>();
    }
    return hist;
}

//- Message tags of the exchange (OpenFOAM's own messages use small tags)
constexpr int tagMigrate = 31400;
constexpr int tagMigrate2 = 31405;  // emigrants forwarded one processor on
constexpr int tagGhosts1 = 31410;
constexpr int tagGhosts2 = 31420;
constexpr int tagState1 = 31430;
constexpr int tagState2 = 31440;
constexpr int tagSum = 31450;       // .. 31453: sumOverHolders

//- Doubles per ghost in a state update: x, v, omega, f, torque, and, in a
//  coupled run, the fluid's uFluid, omegaFluid, beta and beta_r that a
//  ghost's predicted velocities need
constexpr int stateDoublesSolid = 15;
constexpr int stateDoublesFluid = 23;

} // End anonymous namespace


bool Foam::demProcessorExchange::nearFaces(const point& x, label n) const
{
    const auto& tree = trees_[n];
    if (!tree || !boxes_[n].contains(x)) return false;
    const pointIndexHit hit = tree->findNearest(x, sqr(haloWidth_));
    return hit.hit();
}


bool Foam::demProcessorExchange::nearPatch(const point& x, label n) const
{
    if (nearFaces(x, n)) return true;
    if (!periodic_.any()) return false;
    // the images across the periodic ends x is near: -1, 0 or +1 box
    // lengths per direction (one image per end a particle is near; two or
    // three at an edge or corner of the box)
    int lo[3], hi[3];
    for (direction k = 0; k < 3; ++k)
    {
        lo[k] = hi[k] = 0;
        if (!periodic_.periodic[k]) continue;
        if (x[k] - periodic_.lo[k] < haloWidth_) hi[k] = 1;
        if (periodic_.hi[k] - x[k] < haloWidth_) lo[k] = -1;
    }
    const dem::vec3 L = periodic_.length();
    for (int i = lo[0]; i <= hi[0]; ++i)
    for (int j = lo[1]; j <= hi[1]; ++j)
    for (int k = lo[2]; k <= hi[2]; ++k)
    {
        if (i == 0 && j == 0 && k == 0) continue;
        if (nearFaces(x + vector(i*L[0], j*L[1], k*L[2]), n)) return true;
    }
    return false;
}


void Foam::demProcessorExchange::localInventory
(
    const dem::demSystem& s,
    double* v
)
{
    const dem::demParticles& P = s.particles();
    v[0] = v[1] = v[2] = v[3] = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.ghost[i]) continue;
        v[0] += 1;
        v[1] += P.mass[i];
        // exact in double up to 2^53: ids below ~1e7 for 1e8 particles
        const double id = double(dem::origIdOf(P.id[i]))
          + 1e9*double(dem::origProcOf(P.id[i]));
        v[2] += id;
        v[3] += id*id;
    }
}


void Foam::demProcessorExchange::verifyInventory
(
    const dem::demSystem& s,
    const double* v
) const
{
    if
    (
        label(v[0]) != nGlobal0_
     || mag(v[1] - mass0_) > 1e-9*mass0_
     || v[2] != idSum0_
     || v[3] != idSqSum0_
    )
    {
        FatalErrorInFunction
            << "DEM particles lost or duplicated at step " << s.stepIndex()
            << ": " << label(v[0]) << " particles (expected " << nGlobal0_
            << "), mass " << v[1] << " (expected " << mass0_ << "), id sums "
            << v[2] << ", " << v[3] << " (expected " << idSum0_ << ", "
            << idSqSum0_ << ")" << exit(FatalError);
    }
}


void Foam::demProcessorExchange::addToInventory
(
    label n,
    scalar mass,
    scalar idSum,
    scalar idSqSum
)
{
    // before the first rebuild the inventory is taken from the particles
    if (nGlobal0_ < 0) return;
    nGlobal0_ += n;
    mass0_ += mass;
    idSum0_ += idSum;
    idSqSum0_ += idSqSum;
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
    flagInState_(false),
    forwarding_(false),
    routedSize_(-1),
    stateReceived_(false),
    checkEveryStep_(checkEveryStep),
    fluidState_(false),
    nGlobal0_(-1),
    mass0_(0),
    idSum0_(0),
    idSqSum0_(0),
    nMigrated_(0),
    nRebuilds_(0),
    nOwned_(0),
    nGhosts_(0),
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
    if (const char* f = std::getenv("DEM_TEST_FAULT"))
    {
        fault_ = f;
        if (fault_ != "dropEmigrant" && fault_ != "duplicateImmigrant" && fault_ != "leaveMesh")
        {
            FatalErrorInFunction
                << "DEM_TEST_FAULT = " << fault_ << " (a test-only switch): allowed "
                << "dropEmigrant, duplicateImmigrant, leaveMesh" << exit(FatalError);
        }
        Info<< "demProcessorExchange: test fault injection " << fault_ << endl;
    }
    comms_.reset(new demNeighbourComms(neighbours_));
    forwarding_ = returnReduce(neighbours_.size() >= 2, orOp<bool>());
    flagInState_ = returnReduce
    (
        neighbours_.size() == Pstream::nProcs() - 1, andOp<bool>()
    );

    trees_.resize(neighbours_.size());
    boxes_.resize(neighbours_.size());
    Random rnd(123456);
    forAll(neighbours_, n)
    {
        DynamicList<label> faces;
        DynamicList<point> facePoints;
        for (const polyPatch& pp : patches)
        {
            const auto* ppp = isA<processorPolyPatch>(pp);
            if (ppp && ppp->neighbProcNo() == neighbours_[n])
            {
                forAll(pp, i) faces.append(pp.start() + i);
                facePoints.append(pp.localPoints());
            }
        }
        treeBoundBox faceBox(facePoints);
        faceBox.min() -= point::uniform(haloWidth_*(1 + 1e-6));
        faceBox.max() += point::uniform(haloWidth_*(1 + 1e-6));
        boxes_[n] = faceBox;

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
    out1_.resize(neighbours_.size());
    in1_.resize(neighbours_.size());
    out2_.resize(neighbours_.size());
    in2_.resize(neighbours_.size());
}


void Foam::demProcessorExchange::postState
(
    const dem::demSystem& s,
    const List<DynamicList<label>>& send,
    const List<DynamicList<label>>& recv,
    std::vector<std::vector<double>>& out,
    std::vector<std::vector<double>>& in,
    int tag,
    const double* flag
)
{
    // Between rebuilds the routing is fixed and both sides know the counts:
    // direct messages, only between neighbours that have something to send
    // (with a flag: to every neighbour, the flag first)
    const dem::demParticles& P = s.particles();
    const label head = flag ? 1 : 0;
    const int per = fluidState_ ? stateDoublesFluid : stateDoublesSolid;
    forAll(neighbours_, n)
    {
        if (recv[n].empty() && !flag) continue;
        in[n].resize(head + per*recv[n].size());
        comms_->postReceive(n, in[n].data(), in[n].size()*sizeof(double), tag);
    }
    forAll(neighbours_, n)
    {
        if (send[n].empty() && !flag) continue;
        std::vector<double>& b = out[n];
        b.resize(head + per*send[n].size());
        double* d = b.data();
        if (flag) *d++ = *flag;
        const auto put = [&d](const dem::vec3& v)
        {
            d[0] = v[0]; d[1] = v[1]; d[2] = v[2];
            d += 3;
        };
        for (const label i : send[n])
        {
            put(P.x[i]); put(P.v[i]); put(P.omega[i]); put(P.f[i]); put(P.torque[i]);
            if (fluidState_)
            {
                put(P.uFluid[i]); put(P.omegaFluid[i]);
                *d++ = P.dragCoeff[i];
                *d++ = P.rotDragCoeff[i];
            }
            else if (P.dragCoeff[i] != 0 || P.rotDragCoeff[i] != 0)
            {
                // the ghost would integrate without the drag its owner feels
                FatalErrorInFunction
                    << "DEM particle origProcId " << label(dem::origProcOf(P.id[i]))
                    << " origId " << label(dem::origIdOf(P.id[i])) << " has a fluid drag "
                    << "coefficient " << P.dragCoeff[i] << " (rotational "
                    << P.rotDragCoeff[i] << ") but the processor exchange was not "
                    << "asked to send the fluid's fields (exchangeFluidState): a "
                    << "fluid coupling must be constructed before the first step"
                    << abort(FatalError);
            }
        }
        comms_->postSend(n, b.data(), b.size()*sizeof(double), tag);
    }
}


void Foam::demProcessorExchange::unpackState
(
    dem::demSystem& s,
    const List<DynamicList<label>>& recv,
    const std::vector<std::vector<double>>& in,
    label offset
) const
{
    dem::demParticles& P = s.particles();
    forAll(neighbours_, n)
    {
        if (recv[n].empty()) continue;
        const double* d = in[n].data() + offset;
        const auto get = [&d](dem::vec3& v)
        {
            v[0] = d[0]; v[1] = d[1]; v[2] = d[2];
            d += 3;
        };
        for (const label i : recv[n])
        {
            if (i < 0)
            {
                d += fluidState_ ? stateDoublesFluid : stateDoublesSolid;
                continue;
            }
            get(P.x[i]); get(P.v[i]); get(P.omega[i]); get(P.f[i]); get(P.torque[i]);
            if (fluidState_)
            {
                get(P.uFluid[i]); get(P.omegaFluid[i]);
                P.dragCoeff[i] = *d++;
                P.rotDragCoeff[i] = *d++;
            }
        }
    }
}


bool Foam::demProcessorExchange::globalRebuild(bool localNeedsRebuild)
{
    // The decision and this step's ghost state in one round: if the answer
    // is a rebuild, the state received is not used (rebuild sends it anew)
    const scalar t0 = clock_.elapsedTime();
    const dem::demSystem* s = system_;
    const bool routed = s && routedSize_ >= 0;
    bool rebuild = localNeedsRebuild;
    if (routed && flagInState_)
    {
        // the neighbours are all the processors: their flags are the or
        const double flag = localNeedsRebuild ? 1 : 0;
        postState(*s, send1_, recv1_, out1_, in1_, tagState1, &flag);
        comms_->waitAll();
        forAll(neighbours_, n) rebuild = rebuild || in1_[n][0] != 0;
    }
    else
    {
        if (routed)
        {
            postState(*s, send1_, recv1_, out1_, in1_, tagState1);
        }
        comms_->startOr(localNeedsRebuild);
        rebuild = comms_->waitAll();
    }
    stateReceived_ = routed && !rebuild;
    exchangeTime_ += clock_.elapsedTime() - t0;
    return rebuild;
}


void Foam::demProcessorExchange::migrate
(
    dem::demSystem& s,
    label& nLeft,
    label& nAdopted
)
{
    dem::demParticles& P = s.particles();

    std::vector<byteBuffer> out(neighbours_.size());
    DynamicList<label> leaving;
    const dem::demPeriodicBox& periodic = s.settings().periodic;
    // only particles near a processor patch at the last rebuild can have
    // crossed one since (they moved less than skin/2 < halo width); after
    // additions or removals every particle is tested
    const bool all = routedSize_ != label(P.size());
    if (fault_ == "leaveMesh" && !faultDone_ && !all && s.stepIndex() > 0)
    {
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            if (!P.ghost[i] && nearPatch_[i])
            {
                P.x[i][1] += 1.0;
                faultDone_ = true;
                break;
            }
        }
    }
    std::unordered_map<dem::particleId, label> lastCell;
    lastCell.swap(lastCell_);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.ghost[i]) continue;
        // a particle through a cyclic end is back in the box; where the
        // decomposition cuts the periodic direction that is another
        // processor's part (it emigrates below, to the neighbour whose
        // processorCyclic faces its image is near); the kernel's list build
        // that follows wraps the same way
        periodic.wrap(P.x[i]);
        if (!all && !nearPatch_[i]) continue;
        const point x(P.x[i][0], P.x[i][1], P.x[i][2]);
        // in its cell of the last test (most are): in the local cells
        const auto last = lastCell.find(P.id[i]);
        label c = last != lastCell.end()
            && mesh_.pointInCell(x, last->second, polyMesh::CELL_TETS) ? last->second : -1;
        if (c < 0) c = mesh_.findCell(x, polyMesh::CELL_TETS);
        if (c < 0)
        {
            leaving.append(label(i));
        }
        else
        {
            lastCell_.emplace(P.id[i], c);
        }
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
        const bool drop = fault_ == "dropEmigrant" && !faultDone_;
        forAll(neighbours_, n)
        {
            if (!nearPatch(x, n)) continue;
            if (drop)
            {
                // test fault: removed below, sent nowhere
                faultDone_ = true;
                ++nCandidates;
                continue;
            }
            ++nCandidates;
            putEmigrant(out[n], st, hist);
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
    if (!gone.empty())
    {
        for (std::size_t k = P.size(); k-- > 0;)
        {
            if (gone.count(P.id[k])) s.removeParticle(k);
        }
    }

    std::vector<byteBuffer> in = exchangeBuffers(*comms_, out, tagMigrate);

    // Adopt what lies in the local cells. A particle that crossed the edge or
    // corner where this processor's neighbours meet (it went to a processor
    // that shares no face with the one it left) is not in the cells of the
    // neighbours it was sent to: they forward it once more, to their other
    // neighbours it is near (the stage 2 of the ghosts); a copy that arrives
    // twice, from both processors between, is adopted once.
    std::unordered_set<dem::particleId> adopted;
    std::vector<byteBuffer> out2(forwarding_ ? neighbours_.size() : 0);
    auto adoptFrom = [&](std::vector<byteBuffer>& bufs, bool forward)
    {
        forAll(neighbours_, from)
        {
            byteBuffer& b = bufs[from];
            while (!b.done())
            {
                const particleState st = particleState::get(b);
                const std::vector<dem::historyRecord> hist = getHistory(b);
                const point x(st.x[0], st.x[1], st.x[2]);
                if (mesh_.findCell(x, polyMesh::CELL_TETS) >= 0)
                {
                    if (!adopted.insert(st.id).second) continue;
                    st.addTo(s, false);
                    s.importHistory(st.id, hist);
                    if (fault_ == "duplicateImmigrant" && !faultDone_)
                    {
                        st.addTo(s, false);     // test fault: a second copy
                        faultDone_ = true;
                    }
                }
                else if (forward)
                {
                    forAll(neighbours_, n)
                    {
                        if (n == from || !nearPatch(x, n)) continue;
                        putEmigrant(out2[n], st, hist);
                    }
                }
            }
        }
    };
    adoptFrom(in, forwarding_);
    if (forwarding_)
    {
        std::vector<byteBuffer> in2 = exchangeBuffers(*comms_, out2, tagMigrate2);
        adoptFrom(in2, false);
    }
    nAdopted = label(adopted.size());
    nLeft = leaving.size();
}


void Foam::demProcessorExchange::buildGhosts(dem::demSystem& s)
{
    dem::demParticles& P = s.particles();
    const label nNbr = neighbours_.size();

    std::unordered_set<dem::particleId> present;
    present.reserve(2*P.size());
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
    nearPatch_.assign(P.size(), 0);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const point x(P.x[i][0], P.x[i][1], P.x[i][2]);
        forAll(neighbours_, n)
        {
            if (nearPatch(x, n))
            {
                send1_[n].append(label(i));
                particleState::of(P, i).put(out[n]);
                nearPatch_[i] = 1;
            }
        }
    }

    exchangeGhosts(*comms_, s, out, present, recv1_, tagGhosts1);

    // Stage 2: forward the new ghosts to the other neighbours they are near
    // (processors meeting only at an edge or corner). The owner, the
    // neighbour they came from, gets none back; a receiver that has the
    // particle already drops the copy. Skipped where no processor has two
    // neighbours (nothing can be forwarded).
    if (forwarding_)
    {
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
        exchangeGhosts(*comms_, s, out2, present, recv2_, tagGhosts2);
    }
    nGhosts_ = 0;
    forAll(neighbours_, n)
    {
        for (const label i : recv1_[n]) nGhosts_ += i >= 0;
        for (const label i : recv2_[n]) nGhosts_ += i >= 0;
    }
    nOwned_ = label(P.size()) - nGhosts_;
    // the ghosts' storage indices are past the own particles': flags of
    // own particles only are kept
    nearPatch_.resize(P.size(), 0);
}


void Foam::demProcessorExchange::rebuild(dem::demSystem& s)
{
    system_ = &s;
    periodic_ = s.settings().periodic;
    if (nGlobal0_ < 0)
    {
        double v[4];
        localInventory(s, v);
        demNeighbourComms::sumAll(v, 4);
        nGlobal0_ = label(v[0]);
        mass0_ = v[1];
        idSum0_ = v[2];
        idSqSum0_ = v[3];
    }
    const scalar t0 = clock_.elapsedTime();
    stateReceived_ = false;
    label nLeft = 0, nAdopted = 0;
    migrate(s, nLeft, nAdopted);     // also removes the old ghosts
    // the own particles in the pair sums' order, before the ghosts and their
    // routes are made (they refer to storage indices)
    if (s.settings().spatialSumOrder) s.sortByOrderKey();
    buildGhosts(s);
    routedSize_ = label(s.particles().size());
    s.markModified();
    ++nRebuilds_;

    // one reduction: the inventory and the migration balance
    double v[6];
    localInventory(s, v);
    v[4] = nLeft;
    v[5] = nAdopted;
    demNeighbourComms::sumAll(v, 6);
    if (v[4] != v[5])
    {
        FatalErrorInFunction
            << label(v[4]) << " DEM particles left their processors at step "
            << s.stepIndex() << " but " << label(v[5]) << " were adopted: a "
            << "particle moved further than the halo width " << haloWidth_
            << " m in one rebuild interval, sits exactly on a processor face, or"
            << " its centre left the mesh through a wall (an overlap larger than"
            << " its radius: the stiffness is too low for the impact velocity)"
            << exit(FatalError);
    }
    verifyInventory(s, v);
    nMigrated_ += label(v[4]);
    exchangeTime_ += clock_.elapsedTime() - t0;
}


void Foam::demProcessorExchange::update(dem::demSystem& s)
{
    const scalar t0 = clock_.elapsedTime();
    if (stateReceived_)
    {
        unpackState(s, recv1_, in1_, flagInState_ ? 1 : 0);
    }
    else
    {
        // not announced through globalRebuild: a round of its own
        postState(s, send1_, recv1_, out1_, in1_, tagState1);
        comms_->waitAll();
        unpackState(s, recv1_, in1_);
    }
    stateReceived_ = false;
    if (forwarding_)
    {
        // forwarded ghosts carry the state just received
        postState(s, send2_, recv2_, out2_, in2_, tagState2);
        comms_->waitAll();
        unpackState(s, recv2_, in2_);
    }
    if (checkEveryStep_)
    {
        double v[4];
        localInventory(s, v);
        demNeighbourComms::sumAll(v, 4);
        verifyInventory(s, v);
    }
    exchangeTime_ += clock_.elapsedTime() - t0;
}


void Foam::demProcessorExchange::sumOverHolders
(
    const dem::demParticles& P,
    const std::vector<bool>& publish,
    label nComp,
    std::vector<scalar>& values
) const
{
    const std::size_t N = P.size();
    if (label(N) != routedSize_)
    {
        FatalErrorInFunction
            << "The particle storage (" << N << ") is not the one of the last"
            << " exchange rebuild (" << routedSize_ << "): redistribute first"
            << exit(FatalError);
    }
    // the published shares: subtotals summed up the ghost routes
    std::vector<scalar> sub(nComp*N, 0);
    for (std::size_t i = 0; i < N; ++i)
    {
        if (!publish[i]) continue;
        for (label c = 0; c < nComp; ++c) sub[nComp*i + c] = values[nComp*i + c];
    }
    const label nNbr = neighbours_.size();
    std::vector<std::vector<scalar>> out(nNbr), in(nNbr);

    // One pass along the routes of a stage: 'from' lists the storage
    // indices whose subtotals are sent (-1: a dropped duplicate, sends 0),
    // 'to' those of the other side that receive them, added (towards the
    // owner) or assigned (the totals back out)
    auto pass = [&]
    (
        const List<DynamicList<label>>& from,
        const List<DynamicList<label>>& to,
        bool add,
        int tag
    )
    {
        forAll(neighbours_, n)
        {
            in[n].assign(nComp*to[n].size(), 0);
            if (to[n].size())
            {
                comms_->postReceive(n, in[n].data(), in[n].size()*sizeof(scalar), tag);
            }
            out[n].assign(nComp*from[n].size(), 0);
            forAll(from[n], k)
            {
                const label i = from[n][k];
                if (i < 0) continue;
                for (label c = 0; c < nComp; ++c) out[n][nComp*k + c] = sub[nComp*i + c];
            }
            if (from[n].size())
            {
                comms_->postSend(n, out[n].data(), out[n].size()*sizeof(scalar), tag);
            }
        }
        comms_->waitAll();
        forAll(neighbours_, n)
        {
            forAll(to[n], k)
            {
                const label i = to[n][k];
                if (i < 0) continue;
                for (label c = 0; c < nComp; ++c)
                {
                    scalar& v = sub[nComp*i + c];
                    v = add ? v + in[n][nComp*k + c] : in[n][nComp*k + c];
                }
            }
        }
    };
    // the ghosts' shares back to the owner (stage 2, then stage 1), the
    // owner's totals out again (stage 1, then stage 2)
    if (forwarding_) pass(recv2_, send2_, true, tagSum);
    pass(recv1_, send1_, true, tagSum + 1);
    pass(send1_, recv1_, false, tagSum + 2);
    if (forwarding_) pass(send2_, recv2_, false, tagSum + 3);

    for (std::size_t i = 0; i < N; ++i)
    {
        for (label c = 0; c < nComp; ++c)
        {
            const std::size_t k = nComp*i + c;
            values[k] = publish[i] ? sub[k] : values[k] + sub[k];
        }
    }
}
