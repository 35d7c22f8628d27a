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
#include "demPassProfile.H"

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

template<class Model, class Roll>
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
    const std::size_t np = pairs_.size();
    demPairSlot* __restrict slots = pairs_.data();
    const pairConstants* __restrict pc = pairConst_.data();
    // In blocks of slots (the partners' data stays in L1 between the passes):
    // pass 1, the distance filter, lists the block's slots in contact without
    // a branch on the (unpredictable) outcome, and an open contact loses its
    // spring; then the block's contacts go through five short passes: the
    // normal and overlap; the law's roots and the contact points' velocities;
    // the springs' rotation into the tangent plane; the law; the scatter in
    // list order. A contact's whole chain (a root and a division for n, the
    // law's roots, the spring's division and root, the slider's root and
    // division) is much longer than the core's reorder window: split, the
    // independent contacts of a pass overlap. Each value is the same
    // expression as in one pass, so the same bits.
    // the partners of the slots this far ahead (the filter's loads take
    // a few slots each; 32 covers a miss to memory)
    const bool prefetch = P.size() >= settings_.prefetchMinParticles;
    constexpr std::size_t prefetchAhead = 32;
    constexpr std::size_t block = 256;
    if (touching_.size() < block) touching_.resize(block);
    std::uint32_t* __restrict touching = touching_.data();
    // per contact of the block: normal, overlap, relative velocities (mid-step,
    // end of step), the advanced spring, then force, n x Ft and the rolling
    // torque
    vec3 nB[block], vrelB[block], vdB[block], hB[block], FB[block], tnB[block];
    vec3 MB[Roll::active ? block : 1];
    double deltaB[block];
    typename Model::prelude preB[block];
    std::size_t nContacts = 0;
    // x_a - x_b (b's periodic image): one expression for both passes
    const auto separation = [&](const demPairSlot& s) -> vec3
    {
        vec3 d = x[s.a] - x[s.b];
        if (periodic)
        {
            d -= vec3(s.shift[0]*L[0], s.shift[1]*L[1], s.shift[2]*L[2]);
        }
        return d;
    };
    for (std::size_t k0 = 0; k0 < np; k0 += block)
    {
        const std::size_t k1 = std::min(np, k0 + block);
        DEM_PASS_START
        std::size_t nc = 0;
        for (std::size_t k = k0; k < k1; ++k)
        {
            demPairSlot& s = slots[k];
            const std::uint32_t a = s.a, b = s.b;
            const vec3 d = separation(s);
            const double R = r[a] + r[b];
            const bool inContact = std::isless(d.squaredNorm(), R*R);
            // the contact passes read these slot-indexed arrays at the
            // touching slots only, a sparse walk the hardware does not
            // prefetch: start the loads now (no effect on the arithmetic)
            __builtin_prefetch(pc + k);
            __builtin_prefetch(hist + k);
            if (prefetch && k + prefetchAhead < np)
            {
                // a later slot's partner, for this filter pass
                const std::uint32_t bn = slots[k + prefetchAhead].b;
                __builtin_prefetch(x + bn);
                __builtin_prefetch(r + bn);
                __builtin_prefetch(sp + bn);
            }
            s.hasHist &= std::uint8_t(inContact);
            touching[nc] = std::uint32_t(k);
            nc += inContact;
        }
        nContacts += nc;
        DEM_PASS_END(filter)
        // geometry and the relative velocities of the contact points
        for (std::size_t j = 0; j < nc; ++j)
        {
            const demPairSlot& s = slots[touching[j]];
            const std::uint32_t a = s.a, b = s.b;
            const vec3 d = separation(s);   // as in the filter: the same bits
            const double R = r[a] + r[b];
            const double d2 = d.squaredNorm();
            const double dist = std::sqrt(d2);
            const vec3 n = dist > 0 ? vec3(d/dist) : vec3::UnitX();
            const double delta = R - dist;
            nB[j] = n;
            deltaB[j] = delta;
            // the partner's sums, written by the scatter pass below
            __builtin_prefetch(f + b, 1);
            __builtin_prefetch(t + b, 1);
            if (prefetch)
            {
                // and its velocities, read by the next pass
                __builtin_prefetch(v + b);
                __builtin_prefetch(w + b);
                __builtin_prefetch(ve + b);
                __builtin_prefetch(we + b);
            }
        }
        DEM_PASS_END(geometry)
        // the law's roots of the overlap, and the contact points' velocities
        for (std::size_t j = 0; j < nc; ++j)
        {
            const demPairSlot& s = slots[touching[j]];
            const std::uint32_t a = s.a, b = s.b;
            const vec3& n = nB[j];
            const pairConstants& q = pc[touching[j]];
            preB[j] = Model::prepare(deltaB[j], q.mEff, q.rEff);
            vrelB[j] = v[a] - v[b] - (r[a]*w[a] + r[b]*w[b]).cross(n);
            vdB[j] = ve[a] - ve[b] - (r[a]*we[a] + r[b]*we[b]).cross(n);
        }
        DEM_PASS_END(rootsAndVelocities)
        // the springs' step (rotation into the tangent plane: a division and
        // a root before the law's own)
        for (std::size_t j = 0; j < nc; ++j)
        {
            const std::size_t k = touching[j];
            vec3 h = slots[k].hasHist ? hist[k] : vec3::Zero();
            advanceSpring(h, nB[j], tangentialPart(vrelB[j], nB[j]), dtHist);
            hB[j] = h;
        }
        DEM_PASS_END(springs)
        // the law, the rolling torque, the springs and the records
        for (std::size_t j = 0; j < nc; ++j)
        {
            const std::size_t k = touching[j];
            demPairSlot& s = slots[k];
            const std::uint32_t a = s.a, b = s.b;
            const vec3& n = nB[j];
            const double delta = deltaB[j];
            const pairParams& pp = table[std::size_t(sp[a])*nS + std::size_t(sp[b])];
            const double rEff = pc[k].rEff;
            const contactForce c = Model::evaluateAdvanced(pp, preB[j], delta, n, vdB[j], hB[j]);
            hist[k] = hB[j];
            FB[j] = c.F;
            tnB[j] = n.cross(c.Ft);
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
                MB[j] = M;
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
        }
        DEM_PASS_END(law)
        // scatter in list order: with the ordered list (deterministicSum)
        // each particle receives its contacts in increasing partner id
        for (std::size_t j = 0; j < nc; ++j)
        {
            const demPairSlot& s = slots[touching[j]];
            const std::uint32_t a = s.a, b = s.b;
            f[a] += FB[j];
            f[b] -= FB[j];
            t[a] -= r[a]*tnB[j];
            t[b] -= r[b]*tnB[j];
            if (Roll::active)
            {
                t[a] += MB[j];
                t[b] -= MB[j];
            }
        }
        DEM_PASS_END(scatter)
    }
    nContacts_ = nContacts;
    DEM_PASS_COUNT(np, nContacts)
}

void Foam::dem::demSystem::pairForces(double dtHist)
{
    dispatchContactModel(model_, [&](auto model)
    {
        using M = decltype(model);
        dispatchRollingModel(rolling_, [&](auto roll)
        {
            pairLoop<M, decltype(roll)>(dtHist);
        });
    });
}
