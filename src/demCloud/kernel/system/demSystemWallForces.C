/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demSystem: particle-wall contact forces (planes, cylinders, triangulated
    surfaces with face/edge/vertex contacts counted once)
\*---------------------------------------------------------------------------*/
#include "demSystem.H"
#include "demErrors.H"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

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

void Foam::dem::demSystem::wallPassed
(
    std::uint32_t i, int kind, std::uint32_t w, double dist
) const
{
    const demParticles& P = particles_;
    std::ostringstream os;
    os  << "the centre of particle " << P.id[i] << " (origProc " << origProcOf(P.id[i])
        << ", origId " << origIdOf(P.id[i]) << ") at (" << P.x[i].transpose()
        << ") reached " << (kind == 1 ? "plane" : "cylinder") << " wall " << w
        << " in DEM step " << step_ << " at t = " << toString(time_) << ": overlap "
        << toString(P.radius[i] - dist) << " m, not below its radius "
        << toString(P.radius[i]) << " m, at " << toString(P.v[i].norm())
        << " m/s. The contact is too soft for that impact (allowed: overlap < radius; "
        << "raise the wall's and the species' kn or E) or the time step too large; "
        << "further on the wall would let the particle through";
    throw numericalError(os.str(), P.id[i], step_);
}

template<class Model, class Roll>
void Foam::dem::demSystem::wallLoop(double dtHist)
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
            if (dist <= 0)
            {
                // the centre on or behind the wall: a little further and the
                // particle leaves the candidates, then the domain, unseen
                wallPassed(s.p, kind, s.w, dist);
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

void Foam::dem::demSystem::wallForces(double dtHist)
{
    dispatchContactModel(model_, [&](auto model)
    {
        using M = decltype(model);
        dispatchRollingModel(rolling_, [&](auto roll)
        {
            wallLoop<M, decltype(roll)>(dtHist);
        });
    });
}
