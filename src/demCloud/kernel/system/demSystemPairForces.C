/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demSystem: particle-particle contact forces (the pair list loop) and the
    deterministic gather of each particle's pair forces in partner-id order
\*---------------------------------------------------------------------------*/
#include "demSystem.H"
#include "demErrors.H"

#include <algorithm>
#include <cmath>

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

template<class Model, class Roll, int Phase>
void Foam::dem::demSystem::pairLoop(double dtHist)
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
    // phase 1 sums into the next step's arrays: the forces of the last step
    // stay in P.f, P.torque until the exchange says the step goes on
    vec3* __restrict f = Phase == 1 ? fNext_.data() : P.f.data();
    vec3* __restrict t = Phase == 1 ? tNext_.data() : P.torque.data();
    const std::vector<pairParams>& table = table_.pairs();
    const std::size_t nS = std::size_t(table_.nSpecies());
    const bool periodic = settings_.periodic.any();
    const vec3 L = settings_.periodic.length();

    vec3* __restrict hist = pairHist_.data();
    vec3* __restrict rollHist = Roll::hasHistory ? pairRoll_.data() : nullptr;
    const double* __restrict inertia = P.inertia.data();
    const unsigned char* __restrict ghost = P.ghost.data();
    const std::size_t np = pairs_.size();
    demPairSlot* __restrict slots = pairs_.data();
    const pairConstants* __restrict pc = pairConst_.data();
    const std::uint8_t* __restrict phase = Phase ? pairPhase_.data() : nullptr;
    pairShare* __restrict shares = Phase ? pairShares_.data() : nullptr;
    const std::uint32_t* __restrict later = Phase ? pairsAfterExchange_.data() : nullptr;
    // In blocks of slots (the partners' data stays in L1 between the passes):
    // pass 1, the distance filter, lists the block's slots in contact without
    // a branch on the (unpredictable) outcome, and an open contact loses its
    // spring; pass 2 evaluates the law and scatters over those, in list order
    constexpr std::size_t block = 256;
    if (touching_.size() < 2*block) touching_.resize(2*block);
    std::uint32_t* __restrict touching = touching_.data();
    std::uint32_t* __restrict opened = touching + block;
    std::size_t nContacts = 0;
    // x_a - x_b (b's periodic image): one expression for both passes
    const auto separation = [&](const demPairSlot& s) __attribute__((always_inline)) -> vec3
    {
        vec3 d = x[s.a] - x[s.b];
        if (periodic)
        {
            d -= vec3(s.shift[0]*L[0], s.shift[1]*L[1], s.shift[2]*L[2]);
        }
        return d;
    };
    // The contact of slot k (in contact): its spring(s) updated, what it
    // adds to a (b receives -F, -M and its own r tn)
    const auto contact = [&](std::size_t k, std::uint32_t a, std::uint32_t b)
        __attribute__((always_inline)) -> pairShare
    {
        demPairSlot& s = slots[k];
        const vec3 d = separation(s);   // as in the filter: the same bits
        const double R = r[a] + r[b];
        const double d2 = d.squaredNorm();
        const double dist = std::sqrt(d2);
        const vec3 n = dist > 0 ? vec3(d/dist) : vec3::UnitX();
        const double delta = R - dist;
        const vec3 vrel = v[a] - v[b] - (r[a]*w[a] + r[b]*w[b]).cross(n);
        const vec3 vd = ve[a] - ve[b] - (r[a]*we[a] + r[b]*we[b]).cross(n);
        const pairParams& pp = table[std::size_t(sp[a])*nS + std::size_t(sp[b])];
        const double mEff = pc[k].mEff;
        const double rEff = pc[k].rEff;
        vec3 h = s.hasHist ? hist[k] : vec3::Zero();
        const contactForce c = Model::evaluate(pp, delta, n, vrel, vd, mEff, rEff, dtHist, h);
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
        if (Phase == 0 && recordContacts_ && !ghost[a] && (!ghost[b] || P.id[a] < P.id[b])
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
        return pairShare{c.F, vec3(n.cross(c.Ft)), M};
    };
    // scatter in list order: with the ordered list (deterministicSum) each
    // particle receives its contacts in increasing partner id
    const auto addToA = [&](std::uint32_t a, const pairShare& c) __attribute__((always_inline))
    {
        f[a] += c.F;
        t[a] -= r[a]*c.tn;
        if (Roll::active) t[a] += c.M;
    };
    const auto addToB = [&](std::uint32_t b, const pairShare& c) __attribute__((always_inline))
    {
        f[b] -= c.F;
        t[b] -= r[b]*c.tn;
        if (Roll::active) t[b] -= c.M;
    };
    const auto addToBoth = [&](std::uint32_t a, std::uint32_t b, const pairShare& c)
        __attribute__((always_inline))
    {
        f[a] += c.F;
        f[b] -= c.F;
        t[a] -= r[a]*c.tn;
        t[b] -= r[b]*c.tn;
        if (Roll::active)
        {
            t[a] += c.M;
            t[b] -= c.M;
        }
    };
    if constexpr (Phase == 2)
    {
        // after the ghosts' state arrived: the slots with a ghost or two
        // boundary particles, and the boundary ends' shares kept by phase 1,
        // in list order (each boundary particle's whole sum is made here)
        const std::size_t nl = pairsAfterExchange_.size();
        for (std::size_t j = 0; j < nl; ++j)
        {
            const std::size_t k = later[j];
            demPairSlot& s = slots[k];
            const std::uint8_t c = phase[k];
            if (c == phaseAfter)
            {
                const vec3 d = separation(s);
                const double R = r[s.a] + r[s.b];
                const bool inContact = std::isless(d.squaredNorm(), R*R);
                s.hasHist &= std::uint8_t(inContact);
                if (!inContact) continue;
                ++nContacts;
                const std::uint32_t a = s.a, b = s.b;
                const pairShare sh = contact(k, a, b);
                addToBoth(a, b, sh);
            }
            else if (s.hasHist)
            {
                if (c == phaseKeepA) addToA(s.a, shares[j]);
                else addToB(s.b, shares[j]);
            }
        }
        nContacts_ += nContacts;
        return;
    }
    std::size_t cursor = 0;   // phase 1: position of the next kept share
    for (std::size_t k0 = 0; k0 < np; k0 += block)
    {
        const std::size_t k1 = std::min(np, k0 + block);
        std::size_t nc = 0;
        std::size_t no = 0;
        for (std::size_t k = k0; k < k1; ++k)
        {
            demPairSlot& s = slots[k];
            const std::uint32_t a = s.a, b = s.b;
            const vec3 d = separation(s);
            const double R = r[a] + r[b];
            const bool inContact = std::isless(d.squaredNorm(), R*R);
            if constexpr (Phase == 1)
            {
                // the slots left to phase 2 are not touched (their ghost is
                // not up to date); a spring that opens is noted, to be undone
                // if the step turns out to rebuild
                const bool mine = phase[k] != phaseAfter;
                const bool opens = s.hasHist && !inContact && mine;
                opened[no] = std::uint32_t(k);
                no += opens;
                s.hasHist &= std::uint8_t(inContact || !mine);
                touching[nc] = std::uint32_t(k);
                nc += inContact && mine;
            }
            else
            {
                s.hasHist &= std::uint8_t(inContact);
                touching[nc] = std::uint32_t(k);
                nc += inContact;
            }
        }
        nContacts += nc;
        if constexpr (Phase == 1)
        {
            specOpened_.insert(specOpened_.end(), opened, opened + no);
        }
        for (std::size_t j = 0; j < nc; ++j)
        {
            const std::size_t k = touching[j];
            const std::uint32_t a = slots[k].a, b = slots[k].b;
            if constexpr (Phase == 1)
            {
                specSaved_.push_back(savedSpring{std::uint32_t(k), slots[k].hasHist, hist[k],
                    Roll::hasHistory ? rollHist[k] : vec3::Zero()});
            }
            const pairShare sh = contact(k, a, b);
            if constexpr (Phase == 1)
            {
                if (phase[k] != phaseBoth)
                {
                    // one end is a boundary particle: its share waits for phase 2
                    while (later[cursor] != k) ++cursor;
                    shares[cursor] = sh;
                    if (phase[k] == phaseKeepA) addToB(b, sh);
                    else addToA(a, sh);
                    continue;
                }
            }
            addToBoth(a, b, sh);
        }
    }
    nContacts_ = nContacts;
}

template<int Phase>
void Foam::dem::demSystem::pairForcesPhase(double dtHist)
{
    dispatchContactModel(model_, [&](auto model)
    {
        using M = decltype(model);
        dispatchRollingModel(rolling_, [&](auto roll)
        {
            pairLoop<M, decltype(roll), Phase>(dtHist);
        });
    });
}

void Foam::dem::demSystem::pairForces(double dtHist)
{
    pairForcesPhase<0>(dtHist);
}

// * * * * * * * * * * * * Split around the exchange  * * * * * * * * * * * //

void Foam::dem::demSystem::classifyPairsForOverlap()
{
    const demParticles& P = particles_;
    const std::size_t np = pairs_.size();
    pairPhase_.assign(np, phaseBoth);
    pairsAfterExchange_.clear();
    const unsigned char* ghost = P.ghost.data();
    std::vector<std::uint8_t> boundary(P.size(), 0);
    for (const demPairSlot& s : pairs_)
    {
        if (ghost[s.a]) boundary[s.b] = 1;
        if (ghost[s.b]) boundary[s.a] = 1;
    }
    for (std::size_t k = 0; k < np; ++k)
    {
        const std::uint32_t a = pairs_[k].a, b = pairs_[k].b;
        std::uint8_t c = phaseBoth;
        if (ghost[a] || ghost[b] || (boundary[a] && boundary[b])) c = phaseAfter;
        else if (boundary[a]) c = phaseKeepA;
        else if (boundary[b]) c = phaseKeepB;
        pairPhase_[k] = c;
        if (c != phaseBoth) pairsAfterExchange_.push_back(std::uint32_t(k));
    }
    pairShares_.resize(pairsAfterExchange_.size());
}

void Foam::dem::demSystem::forcesBeforeExchange(double dtHist)
{
    demParticles& P = particles_;
    const std::size_t N = P.size();
    const vec3 g = settings_.gravity;
    const double rhoF = settings_.fluidDensity;
    // into fNext_, tNext_: P.f, P.torque keep the last step's forces, which
    // migrating particles take along if the step rebuilds after all
    fNext_.resize(N);
    tNext_.resize(N);
    for (std::size_t i = 0; i < N; ++i)
    {
        if (P.ghost[i]) continue;   // a ghost's force arrives with its state
        const double r = P.radius[i];
        const double mB = P.mass[i] - rhoF*(4.0/3.0)*pi*r*r*r;   // as computeForces
        fNext_[i] = mB*g + P.fExt[i];
        tNext_[i] = P.tExt[i];
    }
    specSaved_.clear();
    specOpened_.clear();
    pairForcesPhase<1>(dtHist);
}

void Foam::dem::demSystem::commitForcesBeforeExchange()
{
    particles_.f.swap(fNext_);
    particles_.torque.swap(tNext_);
}

void Foam::dem::demSystem::forcesAfterExchange(double dtHist)
{
    demParticles& P = particles_;
    const std::size_t N = P.size();
    const vec3 g = settings_.gravity;
    const double rhoF = settings_.fluidDensity;
    for (std::size_t i = 0; i < N; ++i)
    {
        if (!P.ghost[i]) continue;
        const double r = P.radius[i];
        const double mB = P.mass[i] - rhoF*(4.0/3.0)*pi*r*r*r;
        P.f[i] = mB*g + P.fExt[i];
        P.torque[i] = P.tExt[i];
    }
    pairForcesPhase<2>(dtHist);
    wallForces(dtHist);
}

void Foam::dem::demSystem::undoForcesBeforeExchange()
{
    const bool roll = rolling_ == rollingModelType::epsd;
    for (const savedSpring& e : specSaved_)
    {
        pairs_[e.k].hasHist = e.has;
        pairHist_[e.k] = e.hist;
        if (roll) pairRoll_[e.k] = e.roll;
    }
    for (const std::uint32_t k : specOpened_) pairs_[k].hasHist = 1;
    specSaved_.clear();
    specOpened_.clear();
}
