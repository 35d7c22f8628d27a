/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demSystem.H"
#include "demErrors.H"

#include <algorithm>
#include <map>
#include <cmath>
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * * * * Settings  * * * * * * * * * * * * * * * //

void Foam::dem::demSettings::validate() const
{
    contactModelFromName(contactModel);
    if (!isFinite(gravity))
    {
        throw parameterError("gravity", "non-finite vector", "finite vector", "DEM settings");
    }
    if (!std::isfinite(skin) || skin < 0)
    {
        throw parameterError("skin", skin, "[0, inf) (0: skinFactor times the largest diameter)",
            "DEM settings");
    }
    if (skin <= 0 && (!std::isfinite(skinFactor) || !(skinFactor > 0)))
    {
        throw parameterError("skinFactor", skinFactor, "> 0 (or give skin > 0)", "DEM settings");
    }
    if (!std::isfinite(timeStepRatio) || !(timeStepRatio >= 1))
    {
        throw parameterError("timeStepRatio", timeStepRatio, "[1, inf)", "DEM settings");
    }
    if (!std::isfinite(fluidDensity) || !(fluidDensity >= 0))
    {
        throw parameterError("fluidDensity", fluidDensity, ">= 0", "DEM settings");
    }
    if (!std::isfinite(coordinationNumber) || !(coordinationNumber >= 1))
    {
        throw parameterError("coordinationNumber", coordinationNumber, "[1, inf)", "DEM settings");
    }
    if (!std::isfinite(maxInitialOverlap) || !(maxInitialOverlap > 0))
    {
        throw parameterError("maxInitialOverlap", maxInitialOverlap, "> 0", "DEM settings");
    }
    for (int k = 0; k < 3; ++k)
    {
        if (periodic.periodic[k] && !(periodic.hi[k] > periodic.lo[k]))
        {
            throw parameterError("periodic box", periodic.hi[k] - periodic.lo[k],
                "hi > lo", "DEM settings, direction " + std::to_string(k));
        }
    }
}

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

Foam::dem::demSystem::demSystem
(
    const demSpeciesTable& table,
    const demSettings& settings
)
:
    table_(table),
    settings_(settings),
    model_(contactModelFromName(settings.contactModel)),
    rolling_(table.options().rolling)
{
    settings_.validate();
    if (table_.nSpecies() == 0)
    {
        throw parameterError("species", "none", "at least one species", "DEM settings");
    }
    table_.build();
}

// * * * * * * * * * * * * * * * * Particles * * * * * * * * * * * * * * * //

std::size_t Foam::dem::demSystem::addParticle
(
    particleId id, int s, double d, const vec3& x, const vec3& v,
    const vec3& omega, bool ghost
)
{
    if (s < 0 || s >= table_.nSpecies())
    {
        throw parameterError("species", double(s),
            "[0, " + std::to_string(table_.nSpecies()) + ")", "particle");
    }
    if (!std::isfinite(d) || !(d > 0))
    {
        throw parameterError("diameter", d, "> 0", "particle");
    }
    needRebuild_ = true;
    return particles_.add(id, s, 0.5*d, table_.species(s).density, x, v, omega, ghost);
}

void Foam::dem::demSystem::removeParticle(std::size_t i)
{
    particles_.remove(i);
    needRebuild_ = true;
}

void Foam::dem::demSystem::sortById()
{
    std::vector<std::size_t> perm(particles_.size());
    for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
    std::sort(perm.begin(), perm.end(),
        [&](std::size_t i, std::size_t j) { return particles_.id[i] < particles_.id[j]; });
    particles_.reorder(perm);
    needRebuild_ = true;
}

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
    for (std::size_t s = 0; s < pairs_.size(); ++s)
    {
        if (!pairs_[s].hasHist) continue;
        contactSprings c;
        c.t = pairHist_[s];
        c.r = rollHist ? pairRoll_[s] : vec3::Zero();
        c.has = 3;
        old.emplace_back(pairKeys_[s], c);
    }
    for (const auto& pp : pendingPairs_) old.push_back(pp);
    pendingPairs_.clear();
    mergeSprings(old);

    search_.build(P, skin_, settings_.periodic, pairs_);
    const std::size_t np = pairs_.size();
    pairKeys_.resize(np);
    pairHist_.resize(np);
    pairRoll_.assign(rollHist ? np : 0, vec3::Zero());
    for (std::size_t s = 0; s < np; ++s)
    {
        const std::pair<particleId, particleId> key(P.id[pairs_[s].a], P.id[pairs_[s].b]);
        pairKeys_[s] = key;
        if (old.empty()) continue;
        const auto it = std::lower_bound(old.begin(), old.end(), key,
            [](const auto& u, const std::pair<particleId, particleId>& k) { return u.first < k; });
        if (it != old.end() && it->first == key)
        {
            pairs_[s].hasHist = 1;
            pairHist_[s] = it->second.t;
            if (rollHist) pairRoll_[s] = it->second.r;
        }
    }

    // pair ends of every particle, ordered by partner id (deterministic sum)
    incStart_.assign(N + 1, 0);
    for (const demPairSlot& sl : pairs_)
    {
        ++incStart_[sl.a + 1];
        ++incStart_[sl.b + 1];
    }
    for (std::size_t i = 0; i < N; ++i) incStart_[i + 1] += incStart_[i];
    inc_.resize(2*np);
    {
        std::vector<std::uint32_t> pos(incStart_.begin(), incStart_.end() - 1);
        for (std::size_t s = 0; s < np; ++s)
        {
            inc_[pos[pairs_[s].a]++] = std::uint32_t(s << 1);
            inc_[pos[pairs_[s].b]++] = std::uint32_t(s << 1 | 1);
        }
    }
    auto partnerId = [&](std::uint32_t e)
    {
        const demPairSlot& sl = pairs_[e >> 1];
        return P.id[(e & 1) ? sl.a : sl.b];
    };
    for (std::size_t i = 0; i < N; ++i)
    {
        std::sort(inc_.begin() + incStart_[i], inc_.begin() + incStart_[i + 1],
            [&](std::uint32_t u, std::uint32_t w) { return partnerId(u) < partnerId(w); });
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

// * * * * * * * * * * * * * * * * Forces  * * * * * * * * * * * * * * * * //

bool Foam::dem::demSystem::recorded(particleId a, particleId b) const
{
    if (recordOnly_.empty()) return true;
    return std::binary_search(recordOnly_.begin(), recordOnly_.end(), a)
        || std::binary_search(recordOnly_.begin(), recordOnly_.end(), b);
}

void Foam::dem::demSystem::setContactRecording(bool on, std::vector<particleId> only)
{
    recordContacts_ = on;
    std::sort(only.begin(), only.end());
    recordOnly_ = std::move(only);
    records_.clear();
}

template<class Model, class Roll, bool Gather>
void Foam::dem::demSystem::pairForces(double dtHist)
{
    demParticles& P = particles_;
    const vec3* __restrict x = P.x.data();
    const vec3* __restrict v = P.v.data();
    const vec3* __restrict w = P.omega.data();
    const vec3* __restrict ve = vEnd_.data();
    const vec3* __restrict we = wEnd_.data();
    const double* __restrict r = P.radius.data();
    const double* __restrict m = P.mass.data();
    const int* __restrict sp = P.species.data();
    vec3* __restrict f = P.f.data();
    vec3* __restrict t = P.torque.data();
    const std::vector<pairParams>& table = table_.pairs();
    const std::size_t nS = std::size_t(table_.nSpecies());
    const bool periodic = settings_.periodic.any();
    const vec3 L = settings_.periodic.length();

    vec3* __restrict hist = pairHist_.data();
    vec3* __restrict rollHist = Roll::hasHistory ? pairRoll_.data() : nullptr;
    const double* __restrict inertia = P.inertia.data();
    const unsigned char* __restrict ghost = P.ghost.data();
    contactF_.clear();
    contactG_.clear();
    contactM_.clear();
    std::size_t nc = 0;
    const std::size_t np = pairs_.size();
    for (std::size_t k = 0; k < np; ++k)
    {
        demPairSlot& s = pairs_[k];
        const std::uint32_t a = s.a, b = s.b;
        vec3 d = x[a] - x[b];
        if (periodic)
        {
            d -= vec3(s.shift[0]*L[0], s.shift[1]*L[1], s.shift[2]*L[2]);
        }
        const double R = r[a] + r[b];
        const double d2 = d.squaredNorm();
        if (!std::isless(d2, R*R))
        {
            if (s.hasHist) s.hasHist = 0;   // contact open: spring removed
            continue;
        }
        const double dist = std::sqrt(d2);
        const vec3 n = dist > 0 ? vec3(d/dist) : vec3::UnitX();
        const double delta = R - dist;
        const vec3 vrel = v[a] - v[b] - (r[a]*w[a] + r[b]*w[b]).cross(n);
        const vec3 vd = ve[a] - ve[b] - (r[a]*we[a] + r[b]*we[b]).cross(n);
        const pairParams& pp = table[std::size_t(sp[a])*nS + std::size_t(sp[b])];
        const double mEff = m[a]*m[b]/(m[a] + m[b]);
        const double rEff = r[a]*r[b]/R;
        vec3 h = s.hasHist ? hist[k] : vec3::Zero();
        const contactForce c = Model::evaluate(pp, delta, n, vrel, vd, mEff, rEff, dtHist, h);
        const vec3& F = c.F;
        hist[k] = h;
        vec3 M = vec3::Zero();
        if (Roll::active)
        {
            // rolling part of the relative spin (torsion about n excluded)
            const vec3 wr0 = w[a] - w[b];
            const vec3 wrd0 = we[a] - we[b];
            const vec3 wr = wr0 - wr0.dot(n)*n;
            const vec3 wrd = wrd0 - wrd0.dot(n)*n;
            const double Ia = inertia[a], Ib = inertia[b];
            const double Ja = Ia + m[a]*r[a]*r[a], Jb = Ib + m[b]*r[b]*r[b];
            const rollingInertia I{Ia*Ib/(Ia + Ib), Ja*Jb/(Ja + Jb)};
            vec3 rh = vec3::Zero();
            if (Roll::hasHistory && s.hasHist) rh = rollHist[k];
            M = Roll::torque(pp, n, wr, wrd, std::max(c.Fn, 0.0), c.kn, rEff, I, dtHist, rh);
            if (Roll::hasHistory) rollHist[k] = rh;
        }
        s.hasHist = 1;
        if (recordContacts_ && !ghost[a] && (!ghost[b] || P.id[a] < P.id[b])
         && recorded(P.id[a], P.id[b]))
        {
            contactRecord rec;
            rec.a = P.id[a];
            rec.b = P.id[b];
            rec.overlap = delta;
            rec.normal = n;
            rec.point = x[a] - (r[a] - 0.5*delta)*n;
            rec.Fn = c.Fn;
            rec.Ft = c.Ft;
            rec.rollingTorque = M;
            rec.slip = c.slip;
            records_.push_back(rec);
        }
        if (Gather)
        {
            s.contact = std::uint32_t(nc);
            contactF_.push_back(F);
            contactG_.push_back(n.cross(c.Ft));
            if (Roll::active) contactM_.push_back(M);
        }
        else
        {
            const vec3 tn = n.cross(c.Ft);
            f[a] += F;
            f[b] -= F;
            t[a] -= r[a]*tn;
            t[b] -= r[b]*tn;
            if (Roll::active)
            {
                t[a] += M;
                t[b] -= M;
            }
        }
        ++nc;
    }
    nContacts_ = nc;
    if (!Gather) return;

    // gather: each particle adds its contacts in increasing partner id
    const std::size_t N = P.size();
    const vec3* __restrict cF = contactF_.data();
    const vec3* __restrict cG = contactG_.data();
    const vec3* __restrict cM = contactM_.data();
    const std::uint32_t* __restrict inc = inc_.data();
    const demPairSlot* __restrict slots = pairs_.data();
    for (std::size_t i = 0; i < N; ++i)
    {
        vec3 fi = f[i], ti = t[i];
        const double ri = r[i];
        for (std::uint32_t q = incStart_[i]; q < incStart_[i + 1]; ++q)
        {
            const std::uint32_t e = inc[q];
            const demPairSlot& sl = slots[e >> 1];
            if (!sl.hasHist) continue;
            if (e & 1) fi -= cF[sl.contact];
            else fi += cF[sl.contact];
            ti -= ri*cG[sl.contact];
            if (Roll::active)
            {
                if (e & 1) ti -= cM[sl.contact];
                else ti += cM[sl.contact];
            }
        }
        f[i] = fi;
        t[i] = ti;
    }
}

namespace
{
// One particle-wall contact: forces and torques on particle i; the record
// of it if rec is not null
template<class Model, class Roll>
inline void wallContact
(
    Foam::dem::demParticles& P, const std::vector<Foam::dem::vec3>& vEnd,
    const std::vector<Foam::dem::vec3>& wEnd, std::uint32_t i, double dist,
    const Foam::dem::vec3& n,
    const Foam::dem::demWallMotion& motion, const Foam::dem::pairParams& pp,
    double dtHist, Foam::dem::vec3& hist, Foam::dem::vec3& roll,
    Foam::dem::contactRecord* rec
)
{
    using namespace Foam::dem;
    const double r = P.radius[i];
    const double delta = r - dist;
    const vec3 cp = P.x[i] - dist*n;
    const vec3 vw = motion.velocityAt(cp);
    const vec3 vrel = P.v[i] - r*P.omega[i].cross(n) - vw;
    const vec3 vd = vEnd[i] - r*wEnd[i].cross(n) - vw;
    const contactForce c = Model::evaluate(pp, delta, n, vrel, vd, P.mass[i], r, dtHist, hist);
    P.f[i] += c.F;
    P.torque[i] -= r*n.cross(c.Ft);
    vec3 M = vec3::Zero();
    if (Roll::active)
    {
        // spin relative to the wall's own rotation (a drum rolls the bed)
        const vec3 wr0 = P.omega[i] - motion.Omega;
        const vec3 wrd0 = wEnd[i] - motion.Omega;
        const vec3 wr = wr0 - wr0.dot(n)*n;
        const vec3 wrd = wrd0 - wrd0.dot(n)*n;
        const double I = P.inertia[i];
        const rollingInertia In{I, I + P.mass[i]*r*r};
        M = Roll::torque(pp, n, wr, wrd, std::max(c.Fn, 0.0), c.kn, r, In, dtHist, roll);
        P.torque[i] += M;
    }
    if (rec)
    {
        rec->a = P.id[i];
        rec->overlap = delta;
        rec->normal = n;
        rec->point = cp;
        rec->Fn = c.Fn;
        rec->Ft = c.Ft;
        rec->rollingTorque = M;
        rec->slip = c.slip;
    }
}
} // namespace

template<class Model, class Roll>
void Foam::dem::demSystem::wallForces(double dtHist)
{
    demParticles& P = particles_;
    std::size_t nc = 0;
    // the record of a contact being evaluated, or null
    auto recordFor = [&](std::uint32_t i, int kind, std::uint32_t w) -> contactRecord*
    {
        if (!recordContacts_ || !recorded(P.id[i], P.id[i])) return nullptr;
        records_.emplace_back();
        records_.back().kind = kind;
        records_.back().wall = w;
        return &records_.back();
    };
    // analytic walls (planes, cylinders): one slot per candidate contact
    auto analytic = [&](std::vector<wallSlot>& slots, const auto& walls, int kind)
    {
        for (wallSlot& s : slots)
        {
            const auto& W = walls[s.w];
            vec3 n;
            const double dist = W.distance(P.x[s.p], n);
            if (dist >= P.radius[s.p])
            {
                s.hist.setZero();
                if (Roll::hasHistory) s.roll.setZero();
                continue;
            }
            wallContact<Model, Roll>(P, vEnd_, wEnd_, s.p, dist, n, W.motion,
                table_.wallPair(W.material, P.species[s.p]), dtHist, s.hist, s.roll,
                recordFor(s.p, kind, s.w));
            ++nc;
        }
    };
    analytic(planeSlots_, walls_.planes, 1);
    analytic(cylSlots_, walls_.cylinders, 2);

    // triangulated surfaces: face/edge/vertex without double counting
    struct hit
    {
        std::uint64_t key; triFeature feat; std::uint32_t tri; double dist; vec3 n;
    };
    std::vector<hit> hits, accepted;
    for (std::size_t e = 0; e + 1 < triCandStart_.size(); ++e)
    {
        const std::uint32_t i = triCandParticle_[e];
        const demTriSurface& S = walls_.surfaces[triCandSurface_[e]];
        const vec3& xi = P.x[i];
        const double ri = P.radius[i];
        hits.clear();
        for (std::uint32_t q = triCandStart_[e]; q < triCandStart_[e + 1]; ++q)
        {
            hit h;
            h.tri = triCand_[q];
            const vec3 c = S.closestPoint(h.tri, xi, h.feat, h.key);
            const vec3 d = xi - c;
            h.dist = d.norm();
            if (h.dist >= ri) continue;
            if (h.dist > 0)
            {
                h.n = d/h.dist;
            }
            else
            {
                const auto& T = S.triangles[h.tri];
                h.n = (S.points[T[1]] - S.points[T[0]]).cross(S.points[T[2]] - S.points[T[0]]).normalized();
            }
            hits.push_back(h);
        }
        if (hits.empty())
        {
            triHist_[e].n = 0;   // contacts opened: histories removed
            continue;
        }
        // faces first, then edges, then vertices; within a kind by key
        std::sort(hits.begin(), hits.end(), [](const hit& u, const hit& w)
        {
            return u.feat != w.feat ? u.feat < w.feat : u.key < w.key;
        });
        accepted.clear();
        auto triHas = [&](std::uint32_t t, int vtx)
        {
            const auto& T = S.triangles[t];
            return T[0] == vtx || T[1] == vtx || T[2] == vtx;
        };
        for (const hit& h : hits)
        {
            bool keep = true;
            if (h.feat != triFeature::face)
            {
                int v0, v1;
                if (h.feat == triFeature::edge)
                {
                    v0 = int((h.key >> 31) & 0x7FFFFFFFull);
                    v1 = int(h.key & 0x7FFFFFFFull);
                }
                else
                {
                    v0 = v1 = int(h.key & 0x7FFFFFFFull);
                }
                for (const hit& a : accepted)
                {
                    if (a.key == h.key) { keep = false; break; }
                    if (a.feat == triFeature::face && triHas(a.tri, v0) && triHas(a.tri, v1))
                    {
                        keep = false; break;
                    }
                    if (h.feat == triFeature::vertex && a.feat == triFeature::edge)
                    {
                        const int e0 = int((a.key >> 31) & 0x7FFFFFFFull);
                        const int e1 = int(a.key & 0x7FFFFFFFull);
                        if (e0 == v0 || e1 == v0) { keep = false; break; }
                    }
                }
            }
            if (keep) accepted.push_back(h);
        }
        triHistory& th = triHist_[e];
        triHistory next;
        for (const hit& h : accepted)
        {
            if (next.n == maxTriContacts) break;
            vec3 hist = vec3::Zero(), roll = vec3::Zero();
            for (int q = 0; q < th.n; ++q)
            {
                if (th.key[q] == h.key)
                {
                    hist = th.hist[q];
                    if (Roll::hasHistory) roll = th.roll[q];
                    break;
                }
            }
            wallContact<Model, Roll>(P, vEnd_, wEnd_, i, h.dist, h.n, S.motion,
                table_.wallPair(S.material, P.species[i]), dtHist, hist, roll,
                recordFor(i, 3, triCandSurface_[e]));
            next.key[next.n] = h.key;
            next.hist[next.n] = hist;
            next.roll[next.n] = roll;
            ++next.n;
            ++nc;
        }
        th = next;
    }
    nWallContacts_ = nc;
}

void Foam::dem::demSystem::computeForces(double dtHist)
{
    demParticles& P = particles_;
    const std::size_t N = P.size();
    const vec3 g = settings_.gravity;
    const double rhoF = settings_.fluidDensity;
    for (std::size_t i = 0; i < N; ++i)
    {
        const double r = P.radius[i];
        const double mB = P.mass[i] - rhoF*(4.0/3.0)*pi*r*r*r;  // buoyancy hook
        // the fluid drag is not in f: the kicks integrate it (driftKick)
        P.f[i] = mB*g + P.fExt[i];
        P.torque[i] = P.tExt[i];
    }
    // predicted end-of-step velocities (set by substep; mid-step = end here
    // for the first evaluation and for ghosts)
    if (recordContacts_) records_.clear();
    dispatchContactModel(model_, [&](auto model)
    {
        using M = decltype(model);
        dispatchRollingModel(rolling_, [&](auto roll)
        {
            using R = decltype(roll);
            if (settings_.deterministicSum)
            {
                pairForces<M, R, true>(dtHist);
            }
            else
            {
                pairForces<M, R, false>(dtHist);
            }
            wallForces<M, R>(dtHist);
        });
    });
}

// * * * * * * * * * * * * * * * * Stepping  * * * * * * * * * * * * * * * //

void Foam::dem::demSystem::checkInitialOverlaps() const
{
    const demParticles& P = particles_;
    const bool periodic = settings_.periodic.any();
    const vec3 L = settings_.periodic.length();
    for (const demPairSlot& s : pairs_)
    {
        vec3 d = P.x[s.a] - P.x[s.b];
        if (periodic) d -= vec3(s.shift[0]*L[0], s.shift[1]*L[1], s.shift[2]*L[2]);
        const double delta = P.radius[s.a] + P.radius[s.b] - d.norm();
        const double rmin = std::min(P.radius[s.a], P.radius[s.b]);
        if (delta > settings_.maxInitialOverlap*rmin)
        {
            std::ostringstream os;
            os  << "initial overlap of particles " << P.id[s.a] << " and " << P.id[s.b]
                << " is " << toString(delta/rmin) << " of the smaller radius (allowed: "
                << "maxInitialOverlap = " << toString(settings_.maxInitialOverlap)
                << "); the insertion would fling them apart";
            throw numericalError(os.str(), P.id[s.a], 0);
        }
    }
    auto checkWall = [&](const auto& walls, const std::vector<wallSlot>& slots)
    {
        for (const wallSlot& s : slots)
        {
            vec3 n;
            const double delta = P.radius[s.p] - walls[s.w].distance(P.x[s.p], n);
            if (delta > settings_.maxInitialOverlap*P.radius[s.p])
            {
                std::ostringstream os;
                os  << "initial overlap of particle " << P.id[s.p] << " with a wall is "
                    << toString(delta/P.radius[s.p]) << " of its radius (allowed: "
                    << "maxInitialOverlap = " << toString(settings_.maxInitialOverlap) << ")";
                throw numericalError(os.str(), P.id[s.p], 0);
            }
        }
    };
    checkWall(walls_.planes, planeSlots_);
    checkWall(walls_.cylinders, cylSlots_);
}

const Foam::dem::stabilityReport& Foam::dem::demSystem::initialise
(
    double dt,
    bool restartForces
)
{
    double dmax = 0;
    for (int s = 0; s < table_.nSpecies(); ++s) dmax = std::max(dmax, table_.species(s).dMax());
    for (double r : particles_.radius) dmax = std::max(dmax, 2*r);
    skin_ = settings_.skin > 0 ? settings_.skin : settings_.skinFactor*dmax;

    std::vector<int> mats;
    for (const auto& w : walls_.planes) mats.push_back(w.material);
    for (const auto& w : walls_.cylinders) mats.push_back(w.material);
    for (const auto& w : walls_.surfaces) mats.push_back(w.material);
    for (int m : mats)
    {
        if (m < 0 || m >= table_.nWallMaterials())
        {
            throw parameterError("material", double(m),
                "[0, " + std::to_string(table_.nWallMaterials()) + ")", "wall");
        }
    }
    report_ = analyseStability(table_, model_, settings_.timeStepRatio,
        mats.empty() ? std::vector<int>{-1} : mats, settings_.coordinationNumber);
    checkTimeStep(report_, dt, settings_.autoSubStep);
    dt_ = dt;
    dtSub_ = dt/report_.nSubSteps;

    for (std::size_t i = 0; i < particles_.size(); ++i)
    {
        if (!isFinite(particles_.x[i]) || !isFinite(particles_.v[i])
         || !isFinite(particles_.omega[i]))
        {
            throw numericalError("non-finite initial state of particle "
                + std::to_string(particles_.id[i]), particles_.id[i], 0);
        }
    }
    // parallel: migrate and receive the ghosts before the first forces
    if (exchange_)
    {
        exchange_->rebuild(*this);
    }
    rebuild();
    vEnd_ = particles_.v;
    wEnd_ = particles_.omega;
    // a restart continues with the written forces; its overlaps are the
    // contacts of the run, not a bad insertion
    if (!restartForces)
    {
        checkInitialOverlaps();
        computeForces(0);
    }
    initialised_ = true;
    return report_;
}

void Foam::dem::demSystem::setTimeStep(double dt)
{
    checkTimeStep(report_, dt, settings_.autoSubStep);
    dt_ = dt;
    dtSub_ = dt/report_.nSubSteps;
}

namespace
{

// The velocity change of a half kick of length h for a particle with the
// force f (frozen) and the drag beta (u - v): k (f + beta (u - v)) with
// k = (1 - exp(-beta h/m))/beta, the exact solution of m dv/dt = f + beta
// (u - v). Stable and monotone for any beta h/m (a stiff particle reaches
// u + f/beta within the kick); k = h/m without drag, which keeps the plain
// velocity Verlet bit for bit.
inline double kickFactor(double h, double m, double beta)
{
    return beta > 0 ? -std::expm1(-beta*h/m)/beta : h/m;
}

// k (f + beta (u - v)) with the factor k of this particle's half kick
inline Foam::dem::vec3 kick
(
    const Foam::dem::demParticles& P, std::size_t i, double k
)
{
    return P.dragCoeff[i] > 0
      ? Foam::dem::vec3(k*(P.f[i] + P.dragCoeff[i]*(P.uFluid[i] - P.v[i])))
      : Foam::dem::vec3(k*P.f[i]);
}

// the same for the spin with the fluid torque beta_r (omegaFluid - omega)
inline Foam::dem::vec3 spinKick
(
    const Foam::dem::demParticles& P, std::size_t i, double k
)
{
    return P.rotDragCoeff[i] > 0
      ? Foam::dem::vec3(k*(P.torque[i] + P.rotDragCoeff[i]*(P.omegaFluid[i] - P.omega[i])))
      : Foam::dem::vec3(k*P.torque[i]);
}

} // namespace

void Foam::dem::demSystem::substep()
{
    demParticles& P = particles_;
    const std::size_t N = P.size();
    const double h = 0.5*dtSub_;
    const double dt = dtSub_;
    double maxDisp2 = 0;
    vEnd_.resize(N);
    wEnd_.resize(N);
    const bool track = !needRebuild_ && x0_.size() == N;
    // half kick, drift, and the end-of-step velocity predicted with the old
    // forces (used by the dashpots), in one pass
    for (std::size_t i = 0; i < N; ++i)
    {
        if (P.ghost[i])
        {
            vEnd_[i] = P.v[i];
            wEnd_[i] = P.omega[i];
            continue;
        }
        // one factor per particle for the kick and the prediction
        const double kv = kickFactor(h, P.mass[i], P.dragCoeff[i]);
        const double kw = kickFactor(h, P.inertia[i], P.rotDragCoeff[i]);
        const vec3 dv = kick(P, i, kv);
        const vec3 dw = spinKick(P, i, kw);
        P.v[i] += dv;
        P.omega[i] += dw;
        if (P.dragCoeff[i] > 0)
        {
            // the drag's share of the kick; the prediction from the
            // half-kicked velocity (a stiff particle does not overshoot)
            P.dragImpulse[i] += P.mass[i]*dv - h*P.f[i];
            vEnd_[i] = P.v[i] + kick(P, i, kv);
        }
        else
        {
            vEnd_[i] = P.v[i] + dv;
        }
        wEnd_[i] = P.rotDragCoeff[i] > 0 ? vec3(P.omega[i] + spinKick(P, i, kw)) : vec3(P.omega[i] + dw);
        const vec3 dx = dt*P.v[i];
        const double r = P.radius[i];
        if (std::isgreater(dx.squaredNorm(), r*r))
        {
            std::ostringstream os;
            os  << "particle " << P.id[i] << " moved " << toString(dx.norm())
                << " m in DEM step " << step_ << ", more than its radius " << toString(r)
                << " m: the time step is too large for its velocity " << toString(P.v[i].norm())
                << " m/s (contacts could be tunnelled)";
            throw numericalError(os.str(), P.id[i], step_);
        }
        P.x[i] += dx;
        if (track)
        {
            const double d2 = (P.x[i] - x0_[i]).squaredNorm();
            maxDisp2 = std::isgreater(d2, maxDisp2) ? d2 : maxDisp2;
        }
    }
    bool needBuild = !track || 4*maxDisp2 > skin_*skin_;
    if (exchange_)
    {
        needBuild = exchange_->globalRebuild(needBuild);
        if (needBuild)
        {
            exchange_->rebuild(*this);
        }
        else
        {
            exchange_->update(*this);
        }
    }
    if (needBuild || needRebuild_ || x0_.size() != P.size())
    {
        rebuild();
    }
    if (exchange_ || vEnd_.size() != P.size())
    {
        // particles migrated / ghosts refreshed: predict again (f, torque
        // travel with the particles)
        const std::size_t M = P.size();
        vEnd_.resize(M);
        wEnd_.resize(M);
        // ghosts carry their owner's half-kicked velocity and old force:
        // the same expression as on the owner gives bit-identical dashpots
        for (std::size_t i = 0; i < M; ++i)
        {
            vEnd_[i] = P.v[i] + kick(P, i, kickFactor(h, P.mass[i], P.dragCoeff[i]));
            wEnd_[i] = P.omega[i] + spinKick(P, i, kickFactor(h, P.inertia[i], P.rotDragCoeff[i]));
        }
    }
    computeForces(dt);
    bool bad = false;
    const std::size_t Nend = P.size();
    for (std::size_t i = 0; i < Nend; ++i)
    {
        if (P.ghost[i]) continue;
        const vec3 dv = kick(P, i, kickFactor(h, P.mass[i], P.dragCoeff[i]));
        if (P.dragCoeff[i] > 0)
        {
            P.dragImpulse[i] += P.mass[i]*dv - h*P.f[i];
        }
        P.v[i] += dv;
        P.omega[i] += spinKick(P, i, kickFactor(h, P.inertia[i], P.rotDragCoeff[i]));
        if (settings_.checkFinite)
        {
            bad = bad || !std::isfinite(P.v[i].squaredNorm() + P.omega[i].squaredNorm()
                + P.x[i].squaredNorm());
        }
    }
    if (bad)
    {
        for (std::size_t i = 0; i < Nend; ++i)
        {
            if (P.ghost[i]) continue;
            const char* what = !isFinite(P.x[i]) ? "position"
                : !isFinite(P.v[i]) ? "velocity"
                : !isFinite(P.omega[i]) ? "angular velocity" : nullptr;
            if (what)
            {
                std::ostringstream os;
                os  << "non-finite " << what << " of particle " << P.id[i]
                    << " (origProc " << origProcOf(P.id[i]) << ", origId " << origIdOf(P.id[i])
                    << ") in DEM step " << step_ << " at t = " << toString(time_ + dt)
                    << " s (force " << P.f[i].transpose() << ")";
                throw numericalError(os.str(), P.id[i], step_);
            }
        }
    }
    ++step_;
    time_ += dt;
}

void Foam::dem::demSystem::redistribute()
{
    if (!initialised_)
    {
        throw parameterError("initialise", "not called", "call initialise(dt) first", "demSystem");
    }
    if (exchange_)
    {
        exchange_->rebuild(*this);
    }
    rebuild();
}

void Foam::dem::demSystem::step()
{
    if (!initialised_)
    {
        throw parameterError("initialise", "not called", "call initialise(dt) first", "demSystem");
    }
    for (int k = 0; k < report_.nSubSteps; ++k) substep();
}

void Foam::dem::demSystem::advance(double deltaT)
{
    if (!initialised_)
    {
        throw parameterError("initialise", "not called", "call initialise(dt) first", "demSystem");
    }
    if (!std::isfinite(deltaT) || !(deltaT > 0)) throw parameterError("deltaT", deltaT, "> 0", "advance");
    const double dtMax = dt_/report_.nSubSteps;
    const long n = std::max(1L, long(std::ceil(deltaT/dtMax*(1 - 1e-12))));
    const double saved = dtSub_;
    dtSub_ = deltaT/double(n);
    for (long k = 0; k < n; ++k) substep();
    dtSub_ = saved;
}

double Foam::dem::demSystem::kineticEnergy() const
{
    const demParticles& P = particles_;
    double e = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.ghost[i]) continue;
        e += 0.5*P.mass[i]*P.v[i].squaredNorm() + 0.5*P.inertia[i]*P.omega[i].squaredNorm();
    }
    return e;
}

std::size_t Foam::dem::demSystem::memoryBytes() const
{
    return particles_.memoryBytes()
        + pairs_.capacity()*sizeof(demPairSlot)
        + (pairHist_.capacity() + pairRoll_.capacity() + contactM_.capacity())*sizeof(vec3)
        + (incStart_.capacity() + inc_.capacity())*sizeof(std::uint32_t)
        + (contactF_.capacity() + contactG_.capacity())*sizeof(vec3)
        + triHist_.capacity()*sizeof(triHistory)
        + pairKeys_.capacity()*sizeof(pairKeys_[0])
        + (planeSlots_.capacity() + cylSlots_.capacity())*sizeof(wallSlot)
        + (planeKeys_.capacity() + cylKeys_.capacity())*sizeof(planeKeys_[0])
        + x0_.capacity()*sizeof(vec3)
        + search_.memoryBytes()
        + (triCand_.capacity() + triCandStart_.capacity() + triCandParticle_.capacity()
          + triCandSurface_.capacity())*sizeof(std::uint32_t);
}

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
