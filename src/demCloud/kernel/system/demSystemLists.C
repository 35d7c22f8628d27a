/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demSystem: list building (pair list, wall and surface candidates) and
    contact history (springs kept across builds, imported after a migration or
    a restart, exported per particle)
\*---------------------------------------------------------------------------*/
#include "demSystem.H"
#include "demErrors.H"

#include <algorithm>
#include <array>
#include <map>

// * * * * * * * * * * * * * * * * Search  * * * * * * * * * * * * * * * * //

namespace
{
// Sort springs by key and merge the entries of one key: per spring (t, r)
// the first entry that sets it wins (the current list before imports)
template<class Key>
void mergeSprings(std::vector<std::pair<Key, Foam::dem::contactSprings>>& v)
{
    std::stable_sort(v.begin(), v.end(),
        [](const auto& u, const auto& w) { return u.first < w.first; });
    std::size_t out = 0;
    for (std::size_t k = 0; k < v.size(); ++k)
    {
        if (out > 0 && v[out - 1].first == v[k].first)
        {
            auto& m = v[out - 1].second;
            const auto& e = v[k].second;
            if (!(m.has & 1) && (e.has & 1)) { m.t = e.t; m.has |= 1; }
            if (!(m.has & 2) && (e.has & 2)) { m.r = e.r; m.has |= 2; }
            continue;
        }
        v[out++] = v[k];
    }
    v.resize(out);
}

// The key of a pair in the ordered list's walk: (key, id) of the row's
// particle, then of the partner (the list increases in it)
struct walkKey
{
    std::uint32_t ko;
    Foam::dem::particleId io;
    std::uint32_t kp;
    Foam::dem::particleId ip;

    static walkKey of(std::uint32_t ka, Foam::dem::particleId ia, std::uint32_t kb,
        Foam::dem::particleId ib)
    {
        const bool aFirst = ka < kb || (ka == kb && ia < ib);
        return aFirst ? walkKey{ka, ia, kb, ib} : walkKey{kb, ib, ka, ia};
    }
    bool operator<(const walkKey& w) const
    {
        if (ko != w.ko) return ko < w.ko;
        if (io != w.io) return io < w.io;
        if (kp != w.kp) return kp < w.kp;
        return ip < w.ip;
    }
    bool operator==(const walkKey& w) const
    {
        return ko == w.ko && io == w.io && kp == w.kp && ip == w.ip;
    }
};

// Finds keys of a new list among those of the old one: a cursor that only
// moves forward while both increase (the usual case), else a binary search
// (over the old keys themselves, or over their sorted permutation when they
// do not increase, e.g. wall contacts walked in a spatial order)
template<class Key>
class keyFinder
{
    const std::vector<Key>& keys_;
    std::vector<std::uint32_t> sorted_;
    bool increasing_ = true;
    bool searching_ = false;
    std::size_t cursor_ = 0;
    bool started_ = false;   //!< lastKey_ holds the key of the last find
    Key lastKey_{};

public:
    static constexpr std::size_t none = std::size_t(-1);

    explicit keyFinder(const std::vector<Key>& keys)
    :
        keys_(keys)
    {
        for (std::size_t k = 1; k < keys.size() && increasing_; ++k)
        {
            increasing_ = keys[k - 1] < keys[k];
        }
        if (!increasing_)
        {
            sorted_.resize(keys.size());
            for (std::size_t k = 0; k < keys.size(); ++k) sorted_[k] = std::uint32_t(k);
            std::sort(sorted_.begin(), sorted_.end(),
                [&](std::uint32_t i, std::uint32_t j) { return keys[i] < keys[j]; });
        }
    }

    std::size_t find(const Key& key)
    {
        const std::size_t n = keys_.size();
        if (increasing_)
        {
            // the cursor while the new keys increase; once they do not, a
            // binary search for every key (a cursor sent back and forth
            // would cost the length of the list each time)
            if (started_ && !(lastKey_ < key)) searching_ = true;
            started_ = true;
            lastKey_ = key;
            if (searching_)
            {
                const std::size_t k =
                    std::size_t(std::lower_bound(keys_.begin(), keys_.end(), key) - keys_.begin());
                return k < n && keys_[k] == key ? k : none;
            }
            while (cursor_ < n && keys_[cursor_] < key) ++cursor_;
            return cursor_ < n && keys_[cursor_] == key ? cursor_ : none;
        }
        const auto it = std::lower_bound(sorted_.begin(), sorted_.end(), key,
            [&](std::uint32_t i, const Key& k) { return keys_[i] < k; });
        return it != sorted_.end() && keys_[*it] == key ? *it : none;
    }
};
} // namespace

void Foam::dem::demSystem::rebuild()
{
    demParticles& P = particles_;
    const std::size_t N = P.size();
    if (settings_.periodic.any())
    {
        for (std::size_t i = 0; i < N; ++i) settings_.periodic.wrap(P.x[i]);
    }

    // the storage in the sums' order (spatial keys): the walk reads memory in
    // order. With an exchange the processor exchange sorts the own particles
    // itself, before it adds the ghosts (it keeps their storage indices)
    if (settings_.spatialSumOrder && !exchange_ && N > 1) sortByOrderKey();

    // optional storage reordering along a Morton curve (locality)
    if (settings_.reorderInterval > 0 && N > 1
     && nRebuilds_ % std::size_t(settings_.reorderInterval) == 0)
    {
        double rmax = 0;
        for (double r : P.radius) rmax = std::max(rmax, r);
        reorderStorage(spatialOrder(P, 2*rmax + skin_));
    }

    // Springs of the old list, to find them again. The ordered list walks
    // in increasing walk key, so its springs are already sorted by it with
    // one entry per key; after new order keys, imports, or with the
    // unordered list: by (id_a, id_b), sorted and merged with the imports
    const bool rollHist = rolling_ == rollingModelType::epsd;
    std::vector<walkKey> oldWalk;
    std::vector<contactSprings> oldWalkSprings;
    std::vector<std::pair<std::pair<particleId, particleId>, contactSprings>> old;
    const auto springsOf = [&](std::size_t s)
    {
        return contactSprings{pairHist_[s], rollHist ? pairRoll_[s] : vec3::Zero(), 3};
    };
    bool byWalk = settings_.deterministicSum && !keysChanged_ && pendingPairs_.empty();
    if (byWalk)
    {
        // one allocation each, not a doubling series (a copy per doubling,
        // and fresh pages the system must map at every build)
        std::size_t n = 0;
        for (const demPairSlot& s : pairs_) n += s.hasHist;
        oldWalk.reserve(n);
        oldWalkSprings.reserve(n);
    }
    for (std::size_t s = 0; s < pairs_.size() && byWalk; ++s)
    {
        if (!pairs_[s].hasHist) continue;
        const walkKey w = walkKey::of(pairOrderKeys_[s][0], pairKeys_[s].first,
            pairOrderKeys_[s][1], pairKeys_[s].second);
        byWalk = oldWalk.empty() || oldWalk.back() < w;
        oldWalk.push_back(w);
        oldWalkSprings.push_back(springsOf(s));
    }
    if (!byWalk)
    {
        oldWalk.clear();
        oldWalkSprings.clear();
        old.reserve(pairs_.size() + pendingPairs_.size());
        for (std::size_t s = 0; s < pairs_.size(); ++s)
        {
            if (pairs_[s].hasHist) old.emplace_back(pairKeys_[s], springsOf(s));
        }
        for (const auto& pp : pendingPairs_) old.push_back(pp);
        pendingPairs_.clear();
        mergeSprings(old);
    }
    keysChanged_ = false;

    search_.build(P, skin_, settings_.periodic, pairs_, settings_.deterministicSum);
    const std::size_t np = pairs_.size();
    // the slot-indexed arrays grow to the count and an eighth, not by
    // resize's doubling (up to twice the memory, depending on where the
    // count falls): the memory the kernel keeps follows the list
    const auto fitSlots = [](auto& v, std::size_t n)
    {
        if (v.capacity() < n) v.reserve(n + n/8);
        v.resize(n);
    };
    fitSlots(pairKeys_, np);
    fitSlots(pairOrderKeys_, np);
    fitSlots(pairHist_, np);
    fitSlots(pairRoll_, rollHist ? np : 0);
    std::fill(pairRoll_.begin(), pairRoll_.end(), vec3::Zero());
    fitSlots(pairConst_, np);
    std::vector<std::pair<particleId, particleId>> oldIds;
    if (!byWalk)
    {
        oldIds.resize(old.size());
        for (std::size_t k = 0; k < old.size(); ++k) oldIds[k] = old[k].first;
    }
    keyFinder<walkKey> walkFinder(oldWalk);
    keyFinder<std::pair<particleId, particleId>> idFinder(oldIds);
    for (std::size_t s = 0; s < np; ++s)
    {
        // the pair loop's expressions, evaluated once per build: the same bits
        const std::uint32_t a = pairs_[s].a, b = pairs_[s].b;
        pairConst_[s].mEff = P.mass[a]*P.mass[b]/(P.mass[a] + P.mass[b]);
        pairConst_[s].rEff = P.radius[a]*P.radius[b]/(P.radius[a] + P.radius[b]);
        const std::pair<particleId, particleId> key(P.id[a], P.id[b]);
        pairKeys_[s] = key;
        pairOrderKeys_[s] = {{P.orderKey[a], P.orderKey[b]}};
        const contactSprings* c = nullptr;
        if (byWalk)
        {
            if (oldWalk.empty()) continue;
            const std::size_t k = walkFinder.find
            (
                walkKey::of(P.orderKey[a], key.first, P.orderKey[b], key.second)
            );
            if (k != keyFinder<walkKey>::none) c = &oldWalkSprings[k];
        }
        else
        {
            if (old.empty()) continue;
            const std::size_t k = idFinder.find(key);
            if (k != keyFinder<std::pair<particleId, particleId>>::none) c = &old[k].second;
        }
        if (c)
        {
            pairs_[s].hasHist = 1;
            pairHist_[s] = c->t;
            if (rollHist) pairRoll_[s] = c->r;
        }
    }

    buildWallCandidates();

    x0_ = P.x;
    needRebuild_ = false;
    ++nRebuilds_;
}

void Foam::dem::demSystem::buildWallCandidates()
{
    const demParticles& P = particles_;
    const auto& order = search_.idOrder();
    double rmax = 0;
    for (double r : P.radius) rmax = std::max(rmax, r);

    auto buildList = [&](auto& walls, std::vector<wallSlot>& slots,
        std::vector<std::pair<std::uint32_t, particleId>>& keys,
        std::vector<std::pair<std::pair<std::uint32_t, particleId>, contactSprings>>& pending)
    {
        std::vector<wallSlot> old;
        old.swap(slots);
        std::vector<std::pair<std::uint32_t, particleId>> oldKeys;
        oldKeys.swap(keys);
        if (!pending.empty())
        {
            std::vector<std::pair<std::pair<std::uint32_t, particleId>, contactSprings>> all;
            for (std::size_t q = 0; q < old.size(); ++q)
            {
                all.emplace_back(oldKeys[q], contactSprings{old[q].hist, old[q].roll, 3});
            }
            for (const auto& pp : pending) all.push_back(pp);
            pending.clear();
            mergeSprings(all);
            old.clear();
            oldKeys.clear();
            for (const auto& a : all)
            {
                old.push_back(wallSlot{0, a.first.first, a.second.t, a.second.r});
                oldKeys.push_back(a.first);
            }
        }
        keyFinder<std::pair<std::uint32_t, particleId>> finder(oldKeys);
        for (std::uint32_t w = 0; w < walls.size(); ++w)
        {
            for (const std::uint32_t i : order)
            {
                if (P.ghost[i]) continue;
                vec3 n;
                const double dist = walls[w].distance(P.x[i], n);
                if (dist < P.radius[i] + skin_ && dist > -P.radius[i])
                {
                    const std::pair<std::uint32_t, particleId> key(w, P.id[i]);
                    wallSlot sl{i, w, vec3::Zero(), vec3::Zero()};
                    const std::size_t k = oldKeys.empty() ? finder.none : finder.find(key);
                    if (k != finder.none)
                    {
                        sl.hist = old[k].hist;
                        sl.roll = old[k].roll;
                    }
                    slots.push_back(sl);
                    keys.push_back(key);
                }
            }
        }
    };
    buildList(walls_.planes, planeSlots_, planeKeys_, pendingPlanes_);
    buildList(walls_.cylinders, cylSlots_, cylKeys_, pendingCyls_);

    // triangulated surfaces: bin the triangles, candidates per particle
    std::vector<triHistory> oldTriHist;
    oldTriHist.swap(triHist_);
    std::vector<std::pair<std::uint32_t, particleId>> oldTriKeys;
    oldTriKeys.swap(triKeys_);
    if (!pendingTri_.empty())
    {
        std::map<std::pair<std::uint32_t, particleId>, triHistory> all;
        for (std::size_t q = 0; q < oldTriKeys.size(); ++q) all[oldTriKeys[q]] = oldTriHist[q];
        for (const auto& pt : pendingTri_)
        {
            triHistory& th = all[pt.first];
            const contactSprings& c = pt.second.second;
            int q = 0;
            while (q < th.n && th.key[q] != pt.second.first) ++q;
            if (q == th.n)
            {
                if (th.n == maxTriContacts) continue;
                th.key[q] = pt.second.first;
                th.hist[q] = vec3::Zero();
                th.roll[q] = vec3::Zero();
                ++th.n;
            }
            // a spring already there (zero: not set) is kept
            if ((c.has & 1) && th.hist[q].squaredNorm() == 0) th.hist[q] = c.t;
            if ((c.has & 2) && th.roll[q].squaredNorm() == 0) th.roll[q] = c.r;
        }
        pendingTri_.clear();
        oldTriKeys.clear();
        oldTriHist.clear();
        for (const auto& kv : all)
        {
            oldTriKeys.push_back(kv.first);
            oldTriHist.push_back(kv.second);
        }
    }
    keyFinder<std::pair<std::uint32_t, particleId>> triFinder(oldTriKeys);
    triCandStart_.assign(1, 0);
    triCandParticle_.clear();
    triCandSurface_.clear();
    triCand_.clear();
    const double reach = rmax + skin_;
    for (std::uint32_t s = 0; s < walls_.surfaces.size(); ++s)
    {
        const demTriSurface& S = walls_.surfaces[s];
        if (S.triangles.empty()) continue;
        vec3 lo = S.points[S.triangles[0][0]], hi = lo;
        for (const auto& t : S.triangles)
            for (int q = 0; q < 3; ++q)
            {
                lo = lo.cwiseMin(S.points[t[q]]);
                hi = hi.cwiseMax(S.points[t[q]]);
            }
        lo.array() -= reach;
        hi.array() += reach;
        double h = std::max(2*reach, 1e-12);
        std::array<int, 3> nb;
        for (int iter = 0; iter < 64; ++iter)
        {
            double tot = 1;
            for (int q = 0; q < 3; ++q)
            {
                nb[q] = std::max(1, int(std::floor((hi[q] - lo[q])/h)));
                tot *= nb[q];
            }
            if (tot <= std::max(64.0, 8.0*double(S.triangles.size()) + 4.0*double(P.size()))) break;
            h *= 1.25;
        }
        vec3 bs;
        for (int q = 0; q < 3; ++q) bs[q] = (hi[q] - lo[q])/nb[q];
        auto binOf = [&](double c, int q)
        {
            return std::min(std::max(int(std::floor((c - lo[q])/bs[q])), 0), nb[q] - 1);
        };
        const std::size_t nbTot = std::size_t(nb[0])*nb[1]*nb[2];
        std::vector<std::vector<std::uint32_t>> bins(nbTot);
        for (std::uint32_t t = 0; t < S.triangles.size(); ++t)
        {
            vec3 tlo = S.points[S.triangles[t][0]], thi = tlo;
            for (int q = 1; q < 3; ++q)
            {
                tlo = tlo.cwiseMin(S.points[S.triangles[t][q]]);
                thi = thi.cwiseMax(S.points[S.triangles[t][q]]);
            }
            int b0[3], b1[3];
            for (int q = 0; q < 3; ++q)
            {
                b0[q] = binOf(tlo[q] - reach, q);
                b1[q] = binOf(thi[q] + reach, q);
            }
            for (int z = b0[2]; z <= b1[2]; ++z)
                for (int y = b0[1]; y <= b1[1]; ++y)
                    for (int x = b0[0]; x <= b1[0]; ++x)
                        bins[(std::size_t(z)*nb[1] + y)*nb[0] + x].push_back(t);
        }
        for (const std::uint32_t i : order)
        {
            if (P.ghost[i]) continue;
            const vec3& xi = P.x[i];
            if ((xi.array() < lo.array()).any() || (xi.array() > hi.array()).any()) continue;
            const auto& bin = bins[(std::size_t(binOf(xi[2], 2))*nb[1] + binOf(xi[1], 1))*nb[0] + binOf(xi[0], 0)];
            const std::size_t before = triCand_.size();
            const double cut = P.radius[i] + skin_;
            for (const std::uint32_t t : bin)
            {
                triFeature f;
                std::uint64_t key;
                const vec3 c = S.closestPoint(t, xi, f, key);
                if ((xi - c).squaredNorm() < cut*cut) triCand_.push_back(t);
            }
            if (triCand_.size() > before)
            {
                triCandParticle_.push_back(i);
                triCandSurface_.push_back(s);
                triCandStart_.push_back(std::uint32_t(triCand_.size()));
                const std::pair<std::uint32_t, particleId> key(s, P.id[i]);
                triKeys_.push_back(key);
                const std::size_t kTri = oldTriKeys.empty() ? triFinder.none : triFinder.find(key);
                triHist_.push_back(kTri != triFinder.none ? oldTriHist[kTri] : triHistory());
            }
        }
    }
}

// * * * * * * * * * * * * * * * * History * * * * * * * * * * * * * * * //

Foam::dem::vec3 Foam::dem::demSystem::pairHistory(particleId ida, particleId idb) const
{
    const particleId lo = std::min(ida, idb), hi = std::max(ida, idb);
    for (std::size_t s = 0; s < pairs_.size(); ++s)
    {
        if (pairKeys_[s].first == lo && pairKeys_[s].second == hi)
        {
            if (!pairs_[s].hasHist) return vec3::Zero();
            return ida == lo ? pairHist_[s] : vec3(-pairHist_[s]);
        }
    }
    return vec3::Zero();
}

void Foam::dem::demSystem::historyByParticle
(
    std::vector<std::vector<historyRecord>>& out
) const
{
    const demParticles& P = particles_;
    out.assign(P.size(), std::vector<historyRecord>());
    for (std::size_t s = 0; s < pairs_.size(); ++s)
    {
        const demPairSlot& sl = pairs_[s];
        if (!sl.hasHist || sl.a >= P.size() || sl.b >= P.size()) continue;
        historyRecord r;
        r.kind = 0;
        r.a = pairKeys_[s].first;
        r.b = pairKeys_[s].second;
        r.hist = pairHist_[s];
        if (P.id[sl.a] == r.a) out[sl.a].push_back(r);
        if (P.id[sl.b] == r.b) out[sl.b].push_back(r);
        if (!pairRoll_.empty())
        {
            r.kind = historyRecord::rollingKind;
            r.hist = pairRoll_[s];
            if (P.id[sl.a] == r.a) out[sl.a].push_back(r);
            if (P.id[sl.b] == r.b) out[sl.b].push_back(r);
        }
    }
    auto walls = [&](const std::vector<wallSlot>& slots, std::int32_t kind)
    {
        for (const wallSlot& sl : slots)
        {
            if (sl.p >= P.size()) continue;
            historyRecord r;
            r.kind = kind;
            r.a = sl.w;
            r.b = 0;
            r.hist = sl.hist;
            if (sl.hist.squaredNorm() != 0) out[sl.p].push_back(r);
            r.kind = kind + historyRecord::rollingKind;
            r.hist = sl.roll;
            if (sl.roll.squaredNorm() != 0) out[sl.p].push_back(r);
        }
    };
    walls(planeSlots_, 1);
    walls(cylSlots_, 2);
    for (std::size_t e = 0; e < triHist_.size(); ++e)
    {
        const std::uint32_t i = triCandParticle_[e];
        if (i >= P.size()) continue;
        const triHistory& th = triHist_[e];
        for (int q = 0; q < th.n; ++q)
        {
            historyRecord r;
            r.kind = 3;
            r.a = triCandSurface_[e];
            r.b = th.key[q];
            r.hist = th.hist[q];
            out[i].push_back(r);
            if (th.roll[q].squaredNorm() != 0)
            {
                r.kind = 3 + historyRecord::rollingKind;
                r.hist = th.roll[q];
                out[i].push_back(r);
            }
        }
    }
}

void Foam::dem::demSystem::importHistory
(
    particleId id,
    const std::vector<historyRecord>& records
)
{
    for (const historyRecord& r : records)
    {
        // kinds 4-7: the rolling springs of the contacts of kinds 0-3
        const bool roll = r.kind >= historyRecord::rollingKind;
        contactSprings c;
        (roll ? c.r : c.t) = r.hist;
        c.has = roll ? 2 : 1;
        switch (roll ? r.kind - historyRecord::rollingKind : r.kind)
        {
            case 0:
                if (r.a != id && r.b != id) break;
                pendingPairs_.push_back({{std::min(r.a, r.b), std::max(r.a, r.b)}, c});
                break;
            case 1:
                pendingPlanes_.push_back({{std::uint32_t(r.a), id}, c});
                break;
            case 2:
                pendingCyls_.push_back({{std::uint32_t(r.a), id}, c});
                break;
            case 3:
                pendingTri_.push_back({{std::uint32_t(r.a), id}, {r.b, c}});
                break;
            default:
                throw parameterError("history kind", double(r.kind), "0 (pair), 1 (plane), "
                    "2 (cylinder), 3 (surface), 4-7 (their rolling springs)", "importHistory");
        }
    }
    needRebuild_ = true;
}
