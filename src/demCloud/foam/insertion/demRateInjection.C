/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demRateInjection.H"
#include "demProcessorExchange.H"
#include "demSpeciesDict.H"
#include "IOdictionary.H"
#include "Time.H"

#include <algorithm>

namespace
{

Foam::dem::vec3 toVec3(const Foam::vector& v)
{
    return Foam::dem::vec3(v.x(), v.y(), v.z());
}

Foam::vector toVector(const Foam::dem::vec3& v)
{
    return Foam::vector(v[0], v[1], v[2]);
}

// all seven points of a candidate were found in some processor's cells
constexpr Foam::label allFound = 127;
// the candidate overlaps a particle or a wall (on some processor)
constexpr Foam::label blockedBit = 128;

} // End anonymous namespace


Foam::dem::insertionRegion Foam::demRateInjection::readRegion
(
    const dictionary& dict
)
{
    dem::insertionRegion r;
    const word type = dict.get<word>("type");
    if (type == "box")
    {
        checkDemKeywords(dict, {"type", "min", "max"}, "injection region box", false);
        r.type = dem::insertionRegion::shape::box;
        r.lo = toVec3(dict.get<vector>("min"));
        r.hi = toVec3(dict.get<vector>("max"));
    }
    else if (type == "cylinder")
    {
        checkDemKeywords
        (
            dict, {"type", "p1", "p2", "radius"}, "injection region cylinder", false
        );
        r.type = dem::insertionRegion::shape::cylinder;
        r.p1 = toVec3(dict.get<vector>("p1"));
        r.p2 = toVec3(dict.get<vector>("p2"));
        r.radius = dict.get<scalar>("radius");
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'type' = " << type << " of the injection 'region' is not "
            << "known: allowed box cylinder" << exit(FatalIOError);
    }
    try
    {
        r.validate();
    }
    catch (const dem::parameterError& err)
    {
        FatalIOErrorInFunction(dict) << err.what() << exit(FatalIOError);
    }
    return r;
}


Foam::label Foam::demRateInjection::foundPoints
(
    const dem::vec3& x,
    scalar r
) const
{
    label bits = 0;
    for (direction c = 0; c < 7; ++c)
    {
        vector p = toVector(x);
        if (c > 0) p[(c - 1)/2] += ((c - 1) % 2 ? -r : r);
        if (mesh_.findCell(p, polyMesh::CELL_TETS) >= 0) bits |= (1 << c);
    }
    return bits;
}


void Foam::demRateInjection::checkRegionInMesh
(
    const dictionary& regionDict,
    scalar rMin
) const
{
    const dem::insertionRegion& g = insertion_->settings().region;
    std::vector<dem::vec3> pts;
    if (g.type == dem::insertionRegion::shape::box)
    {
        const dem::vec3 lo = g.lo + dem::vec3::Constant(rMin);
        const dem::vec3 hi = g.hi - dem::vec3::Constant(rMin);
        for (int c = 0; c < 8; ++c)
        {
            pts.emplace_back(c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]);
        }
        pts.push_back(0.5*(lo + hi));
    }
    else
    {
        const dem::vec3 a = (g.p2 - g.p1).normalized();
        const dem::vec3 e1 = a.unitOrthogonal(), e2 = a.cross(e1);
        const scalar R = g.radius - rMin;
        for (const dem::vec3& end : {dem::vec3(g.p1 + rMin*a), dem::vec3(g.p2 - rMin*a)})
        {
            pts.push_back(end);
            for (const dem::vec3& e : {e1, e2, dem::vec3(-e1), dem::vec3(-e2)})
            {
                pts.push_back(end + R*e);
            }
        }
    }
    labelList found(pts.size(), Zero);
    forAll(found, i)
    {
        found[i] = mesh_.findCell(toVector(pts[i]), polyMesh::CELL_TETS) >= 0 ? 1 : 0;
    }
    Pstream::listCombineGather(found, maxEqOp<label>());
    Pstream::listCombineScatter(found);
    forAll(found, i)
    {
        if (!found[i])
        {
            const boundBox bb(mesh_.points(), true);
            FatalIOErrorInFunction(regionDict)
                << "The injection 'region' is not inside the mesh: the point "
                << toVector(pts[i]) << " (a centre of the smallest particles, d = "
                << 2*rMin << ", at its " << (pts.size() == 9 ? "corners" : "ends and rims")
                << ") is outside it. Allowed: a region inside the mesh (bounds "
                << bb.min() << " .. " << bb.max() << " m)" << exit(FatalIOError);
        }
    }
}


Foam::demRateInjection::demRateInjection
(
    const fvMesh& mesh,
    const dictionary& cloudDict,
    const word& cloudName,
    const std::vector<dem::speciesParams>& species,
    const dem::demSystem& s
)
:
    mesh_(mesh),
    dict_(cloudDict.subDict("injection")),
    cloudName_(cloudName),
    insertion_(),
    insertedAtWrite_(0),
    failedAtWrite_(0)
{
    const dictionary& d = dict_;
    checkDemKeywords
    (
        d,
        {"region", "species", "rate", "start", "end", "velocity", "seed", "maxAttempts"},
        "demCloud " + cloudName_ + " injection", false
    );

    dem::rateInsertionSettings set;
    set.region = readRegion(d.subDict("region"));
    const dictionary& sd = d.subDict("species");
    scalar rMin = GREAT;
    for (const entry& e : sd)
    {
        const auto it = std::find_if
        (
            species.begin(), species.end(),
            [&](const dem::speciesParams& p) { return p.name == e.keyword(); }
        );
        if (it == species.end())
        {
            FatalIOErrorInFunction(sd)
                << "Unknown species '" << e.keyword() << "' in the injection 'species';"
                << " allowed (defined in 'species'):";
            for (const auto& p : species) FatalIOError << ' ' << p.name.c_str();
            FatalIOError << exit(FatalIOError);
        }
        set.species.push_back(int(it - species.begin()));
        set.fractions.push_back(readPositiveScalar(sd, e.keyword()));
        rMin = min(rMin, 0.5*it->dMin());
    }
    if (set.species.empty())
    {
        FatalIOErrorInFunction(sd)
            << "Keyword 'species' of the injection is empty: allowed one or more "
            << "<species name> <number fraction>; entries" << exit(FatalIOError);
    }
    set.rate = readPositiveScalar(d, "rate");
    set.start = d.getOrDefault<scalar>("start", 0);
    set.end = d.get<scalar>("end");
    if (!(set.end > set.start))
    {
        FatalIOErrorInFunction(d)
            << "Keyword 'end' = " << set.end << " is out of range: allowed range ("
            << set.start << ", inf) (after 'start' = " << set.start << ")"
            << exit(FatalIOError);
    }
    set.velocity = toVec3(d.getOrDefault<vector>("velocity", Zero));
    const label seed = d.getOrDefault<label>("seed", 1);
    set.seed = std::uint64_t(std::uint32_t(seed));
    set.maxAttempts = d.getOrDefault<label>("maxAttempts", 20);
    if (set.maxAttempts < 1)
    {
        FatalIOErrorInFunction(d)
            << "Keyword 'maxAttempts' = " << set.maxAttempts << " is out of range: "
            << "allowed range [1, inf)" << exit(FatalIOError);
    }

    // the state at the start time (written by a previous run)
    const Time& time = mesh_.time();
    IOobject io
    (
        "demInjection", time.timeName(), "uniform", mesh_,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    const bool found = io.typeHeaderOk<IOdictionary>(true);
    if (returnReduce(found, orOp<bool>()) != returnReduce(found, andOp<bool>()))
    {
        FatalErrorInFunction
            << "uniform/demInjection at time " << time.timeName() << " exists on some "
            << "processors only: copy it from processor0 to the others" << exit(FatalError);
    }
    label processed = 0, inserted = 0, failed = 0;
    if (found)
    {
        const IOdictionary state(io);
        processed = state.get<label>("processed");
        inserted = state.get<label>("inserted");
        failed = state.get<label>("failed");
        set.idBase = std::uint64_t(state.get<label>("idBase"));
    }
    else
    {
        label maxId = -1;
        const dem::demParticles& P = s.particles();
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            if (!P.ghost[i]) maxId = max(maxId, label(dem::origIdOf(P.id[i])));
        }
        reduce(maxId, maxOp<label>());
        set.idBase = std::uint64_t(maxId + 1);
    }

    try
    {
        insertion_.reset(new dem::demRateInsertion(set, s.species()));
        if (!found)
        {
            // nothing is inserted for the time before the start
            processed = label(insertion_->dueBy(time.value()));
        }
        insertion_->setState(processed, inserted, failed);
    }
    catch (const dem::parameterError& err)
    {
        FatalIOErrorInFunction(d) << err.what() << exit(FatalIOError);
    }
    insertedAtWrite_ = inserted;
    failedAtWrite_ = failed;
    checkRegionInMesh(d.subDict("region"), rMin);

    Info<< "demCloud " << cloudName_ << ": injection of " << set.rate
        << " particles/s over [" << set.start << ", " << set.end << "] s ("
        << label(insertion_->dueBy(set.end)) << " in all), velocity "
        << toVector(set.velocity) << ", seed " << seed << ", maxAttempts "
        << set.maxAttempts << ", origIds from " << label(set.idBase) << "; "
        << (found ? "state read: " : "no state at the start time: ")
        << processed << " handled, " << inserted << " inserted, " << failed
        << " failed" << (found || processed == 0 ? "" : " (due before the start time: skipped)")
        << endl;
}


void Foam::demRateInjection::inject
(
    dem::demSystem& s,
    demProcessorExchange* exchange
)
{
    dem::demRateInsertion& ins = *insertion_;
    const long first = ins.processed();
    const long last = std::max(first, ins.dueBy(mesh_.time().value()));
    if (last == first) return;

    const std::vector<dem::insertionCandidate> c = ins.candidates(first, last);
    std::vector<unsigned char> blocked(c.size(), dem::demRateInsertion::unknown);

    // Mark the candidates idx: blocked by a particle or a wall here, else the
    // points found in the local cells; one reduction over the processors
    auto mark = [&](const std::vector<std::size_t>& idx)
    {
        std::vector<dem::insertionCandidate> sub(idx.size());
        for (std::size_t j = 0; j < idx.size(); ++j) sub[j] = c[idx[j]];
        std::vector<unsigned char> local;
        dem::demRateInsertion::markBlocked(s, sub, local);
        labelList code(sub.size(), Zero);
        forAll(code, j)
        {
            const dem::insertionCandidate& q = sub[std::size_t(j)];
            code[j] = local[std::size_t(j)] ? blockedBit : foundPoints(q.x, 0.5*q.d);
        }
        if (Pstream::parRun())
        {
            Pstream::listCombineGather(code, bitOrEqOp<label>());
            Pstream::listCombineScatter(code);
        }
        forAll(code, j)
        {
            blocked[idx[std::size_t(j)]] =
                (code[j] & blockedBit) || (code[j] & allFound) != allFound ? 1 : 0;
        }
    };

    // the first attempts of all, then (rarely) every other attempt of the
    // requests from the first one that needs them: the same choice as with
    // every candidate marked, at a twentieth of the cost
    dem::demRateInsertion::eventResult r;
    r.requested = last - first;
    std::vector<std::size_t> idx;
    for (std::size_t n = 0; n < c.size(); ++n)
    {
        if (c[n].attempt == 0) idx.push_back(n);
    }
    mark(idx);
    std::size_t stop = 0;
    std::vector<std::size_t> chosen = dem::demRateInsertion::choose
    (
        c, blocked, s.settings().periodic, r.failed, stop
    );
    if (stop < c.size())
    {
        idx.clear();
        for (std::size_t n = stop; n < c.size(); ++n)
        {
            if (blocked[n] == dem::demRateInsertion::unknown) idx.push_back(n);
        }
        mark(idx);
        chosen = dem::demRateInsertion::choose
        (
            c, blocked, s.settings().periodic, r.failed, stop
        );
    }
    r.inserted = long(chosen.size());

    // the owner: the lowest processor whose cells hold the centre
    labelList owner(chosen.size(), Pstream::myProcNo());
    if (Pstream::parRun())
    {
        forAll(owner, j)
        {
            const dem::vec3& x = c[chosen[j]].x;
            if (mesh_.findCell(toVector(x), polyMesh::CELL_TETS) < 0)
            {
                owner[j] = Pstream::nProcs();
            }
        }
        Pstream::listCombineGather(owner, minEqOp<label>());
        Pstream::listCombineScatter(owner);
    }
    scalar mass = 0, idSum = 0, idSqSum = 0;
    forAll(owner, j)
    {
        const dem::insertionCandidate& q = c[chosen[j]];
        if (owner[j] == Pstream::myProcNo()) ins.add(s, q);
        mass += ins.mass(s.species(), q);
        const scalar id = scalar(dem::origIdOf(ins.idOf(q.index)));
        idSum += id;
        idSqSum += id*id;
    }
    if (exchange && chosen.size())
    {
        exchange->addToInventory(label(chosen.size()), mass, idSum, idSqSum);
    }
    ins.record(r);
}


void Foam::demRateInjection::write()
{
    const dem::demRateInsertion& ins = *insertion_;
    const Time& time = mesh_.time();
    IOdictionary state
    (
        IOobject
        (
            "demInjection", time.timeName(), "uniform", mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        )
    );
    state.note() = "rate-based injection of cloud " + cloudName_ + " (demRateInjection.H)";
    state.add("processed", label(ins.processed()));
    state.add("inserted", label(ins.inserted()));
    state.add("failed", label(ins.failed()));
    state.add("idBase", label(ins.settings().idBase));
    state.regIOobject::write();

    const label dueNow = label(ins.dueBy(time.value()));
    Info<< "demCloud " << cloudName_ << ": injection inserted " << ins.inserted()
        << " of " << ins.processed() << " requested (" << ins.failed() << " failed";
    if (ins.failed() > failedAtWrite_)
    {
        Info<< ", " << ins.failed() - failedAtWrite_ << " since the last write: no free"
            << " position in " << ins.settings().maxAttempts << " attempts";
    }
    Info<< ") by t = " << time.timeName();
    if (dueNow < label(ins.dueBy(ins.settings().end)))
    {
        Info<< ", " << label(ins.dueBy(ins.settings().end)) - dueNow << " to come";
    }
    Info<< endl;
    insertedAtWrite_ = label(ins.inserted());
    failedAtWrite_ = label(ins.failed());
}
