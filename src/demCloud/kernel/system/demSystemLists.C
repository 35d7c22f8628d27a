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
} // namespace

void Foam::dem::demSystem::rebuild()
{
    demParticles& P = particles_;
    const std::size_t N = P.size();
    if (settings_.periodic.any())
    {
        for (std::size_t i = 0; i < N; ++i) settings_.periodic.wrap(P.x[i]);
    }

    // optional storage reordering along a Morton curve (locality)
    if (settings_.reorderInterval > 0 && N > 1
     && nRebuilds_ % std::size_t(settings_.reorderInterval) == 0)
    {
        double rmax = 0;
        for (double r : P.radius) rmax = std::max(rmax, r);
        const std::vector<std::size_t> perm = spatialOrder(P, 2*rmax + skin_);
        P.reorder(perm);
        for (std::vector<vec3>* a : {&vEnd_, &wEnd_})
        {
            if (a->size() != N) continue;
            std::vector<vec3> b(N);
            for (std::size_t i = 0; i < N; ++i) b[i] = (*a)[perm[i]];
            a->swap(b);
        }
    }

    // springs of the old list, sorted by (id_a, id_b), to find them again
    const bool rollHist = rolling_ == rollingModelType::epsd;
    std::vector<std::pair<std::pair<particleId, particleId>, contactSprings>> old;
    old.reserve(pairs_.size() + pendingPairs_.size());
    bool increasing = true;
    for (std::size_t s = 0; s < pairs_.size(); ++s)
    {
        if (!pairs_[s].hasHist) continue;
        contactSprings c;
        c.t = pairHist_[s];
        c.r = rollHist ? pairRoll_[s] : vec3::Zero();
        c.has = 3;
        increasing = increasing && (old.empty() || old.back().first < pairKeys_[s]);
        old.emplace_back(pairKeys_[s], c);
    }
    // the ordered list (deterministicSum) is already sorted with one entry
    // per key, which the merge would leave as it is
    if (!increasing || !pendingPairs_.empty())
    {
        for (const auto& pp : pendingPairs_) old.push_back(pp);
        pendingPairs_.clear();
        mergeSprings(old);
    }

    search_.build(P, skin_, settings_.periodic, pairs_, settings_.deterministicSum);
    const std::size_t np = pairs_.size();
    pairKeys_.resize(np);
    pairHist_.resize(np);
    pairRoll_.assign(rollHist ? np : 0, vec3::Zero());
    pairConst_.resize(np);
    // the new list's keys increase too when it is ordered: a cursor that only
    // moves forward finds them, else a binary search
    std::size_t cursor = 0;
    for (std::size_t s = 0; s < np; ++s)
    {
        // the pair loop's expressions, evaluated once per build: the same bits
        const std::uint32_t a = pairs_[s].a, b = pairs_[s].b;
        pairConst_[s].mEff = P.mass[a]*P.mass[b]/(P.mass[a] + P.mass[b]);
        pairConst_[s].rEff = P.radius[a]*P.radius[b]/(P.radius[a] + P.radius[b]);
        const std::pair<particleId, particleId> key(P.id[a], P.id[b]);
        const bool forward = s == 0 || pairKeys_[s - 1] < key;
        pairKeys_[s] = key;
        if (old.empty()) continue;
        if (forward)
        {
            while (cursor < old.size() && old[cursor].first < key) ++cursor;
        }
        else
        {
            cursor = std::size_t(std::lower_bound(old.begin(), old.end(), key,
                [](const auto& u, const std::pair<particleId, particleId>& k)
                { return u.first < k; }) - old.begin());
        }
        if (cursor < old.size() && old[cursor].first == key)
        {
            pairs_[s].hasHist = 1;
            pairHist_[s] = old[cursor].second.t;
            if (rollHist) pairRoll_[s] = old[cursor].second.r;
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
        std::size_t k = 0;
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
                    while (k < oldKeys.size() && oldKeys[k] < key) ++k;
                    if (k < oldKeys.size() && oldKeys[k] == key)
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
    std::size_t kTri = 0;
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
                while (kTri < oldTriKeys.size() && oldTriKeys[kTri] < key) ++kTri;
                triHist_.push_back
                (
                    kTri < oldTriKeys.size() && oldTriKeys[kTri] == key
                  ? oldTriHist[kTri] : triHistory()
                );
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
