/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demSystem: one velocity-Verlet sub-step (half kick with the exact drag
    factor, drift, list rebuild and parallel hooks, forces, half kick, NaN/Inf
    check)
\*---------------------------------------------------------------------------*/
#include "demSystem.H"
#include "demErrors.H"

#include <cmath>
#include <limits>
#include <sstream>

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

// kickFactor(h, m, beta) from the memo when (beta, m) are those it holds
// (the same function of the same numbers: the same bits); the memo's h is
// checked by the caller
inline double memoKickFactor
(
    Foam::dem::kickFactorMemo& e, double h, double m, double beta
)
{
    if (e.beta != beta || e.m != m)
    {
        e.beta = beta;
        e.m = m;
        e.k = kickFactor(h, m, beta);
    }
    return e.k;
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

// true if some particle (ghosts included) feels a fluid drag or torque: the
// kicks then take the exact drag factor; without, the passes below skip the
// drag terms in loops of their own (the same arithmetic, so the same bits).
// A NaN coefficient counts as none, as in kick(); max() vectorises.
bool anyFluidDrag(const Foam::dem::demParticles& P)
{
    const std::size_t N = P.size();
    const double* __restrict b = P.dragCoeff.data();
    const double* __restrict br = P.rotDragCoeff.data();
    double mb = 0, mbr = 0;
    for (std::size_t i = 0; i < N; ++i)
    {
        mb = b[i] > mb ? b[i] : mb;
        mbr = br[i] > mbr ? br[i] : mbr;
    }
    return mb > 0 || mbr > 0;
}

// The first half kick and the drift of the owned particles, with the end-of-
// step velocities predicted from the old forces (used by the dashpots; ghosts
// keep theirs). Returns the largest squared displacement since the last build
// (when tracked), or stops at the first particle that would move more than its
// radius: its index in tooFast (N when none). Raw pointers: stores through
// P's vectors would otherwise make the compiler reload every data pointer.
template<bool Drag>
double halfKickDrift
(
    Foam::dem::demParticles& P, Foam::dem::vec3* __restrict vEnd,
    Foam::dem::vec3* __restrict wEnd, const Foam::dem::vec3* __restrict x0,
    Foam::dem::kickFactorMemo* __restrict kv0, Foam::dem::kickFactorMemo* __restrict kw0,
    bool track, double h, double dt, std::size_t& tooFast
)
{
    using Foam::dem::vec3;
    const std::size_t N = P.size();
    vec3* __restrict x = P.x.data();
    vec3* __restrict v = P.v.data();
    vec3* __restrict w = P.omega.data();
    const vec3* __restrict f = P.f.data();
    const vec3* __restrict t = P.torque.data();
    const double* __restrict m = P.mass.data();
    const double* __restrict I = P.inertia.data();
    const double* __restrict r = P.radius.data();
    const unsigned char* __restrict ghost = P.ghost.data();
    double maxDisp2 = 0;
    tooFast = N;
    for (std::size_t i = 0; i < N; ++i)
    {
        if (ghost[i])
        {
            vEnd[i] = v[i];
            wEnd[i] = w[i];
            continue;
        }
        // one factor per particle for the kick and the prediction
        const double kv = Drag
            ? memoKickFactor(kv0[i], h, m[i], P.dragCoeff[i]) : kickFactor(h, m[i], 0.0);
        const double kw = Drag
            ? memoKickFactor(kw0[i], h, I[i], P.rotDragCoeff[i]) : kickFactor(h, I[i], 0.0);
        if (Drag)
        {
            const vec3 dv = kick(P, i, kv);
            const vec3 dw = spinKick(P, i, kw);
            v[i] += dv;
            w[i] += dw;
            if (P.dragCoeff[i] > 0)
            {
                // the drag's share of the kick; the prediction from the
                // half-kicked velocity (a stiff particle does not overshoot)
                P.dragImpulse[i] += m[i]*dv - h*f[i];
                vEnd[i] = v[i] + kick(P, i, kv);
            }
            else
            {
                vEnd[i] = v[i] + dv;
            }
            wEnd[i] = P.rotDragCoeff[i] > 0
                ? vec3(w[i] + spinKick(P, i, kw)) : vec3(w[i] + dw);
        }
        else
        {
            const vec3 dv(kv*f[i]);
            const vec3 dw(kw*t[i]);
            v[i] += dv;
            w[i] += dw;
            vEnd[i] = v[i] + dv;
            wEnd[i] = w[i] + dw;
        }
        const vec3 dx = dt*v[i];
        if (std::isgreater(dx.squaredNorm(), r[i]*r[i]))
        {
            tooFast = i;
            return maxDisp2;
        }
        x[i] += dx;
        if (track)
        {
            const double d2 = (x[i] - x0[i]).squaredNorm();
            maxDisp2 = std::isgreater(d2, maxDisp2) ? d2 : maxDisp2;
        }
    }
    return maxDisp2;
}

// The end-of-step velocities of every particle (ghosts included) predicted
// again after the exchange: ghosts carry their owner's half-kicked velocity
// and old force, so the same expression as on the owner gives bit-identical
// dashpots. ghostsOnly: between the exchange's rebuilds only the ghosts were
// refreshed; the owned particles keep halfKickDrift's predictions (the same
// expressions, so the same bits)
template<bool Drag>
void predictEnd
(
    const Foam::dem::demParticles& P, Foam::dem::vec3* __restrict vEnd,
    Foam::dem::vec3* __restrict wEnd, Foam::dem::kickFactorMemo* __restrict kv0,
    Foam::dem::kickFactorMemo* __restrict kw0, double h, bool ghostsOnly
)
{
    using Foam::dem::vec3;
    const std::size_t M = P.size();
    const vec3* __restrict v = P.v.data();
    const vec3* __restrict w = P.omega.data();
    const vec3* __restrict f = P.f.data();
    const vec3* __restrict t = P.torque.data();
    const double* __restrict m = P.mass.data();
    const double* __restrict I = P.inertia.data();
    const unsigned char* __restrict ghost = P.ghost.data();
    for (std::size_t i = 0; i < M; ++i)
    {
        if (ghostsOnly && !ghost[i]) continue;
        if (Drag)
        {
            vEnd[i] = v[i] + kick(P, i, memoKickFactor(kv0[i], h, m[i], P.dragCoeff[i]));
            wEnd[i] = w[i]
                + spinKick(P, i, memoKickFactor(kw0[i], h, I[i], P.rotDragCoeff[i]));
        }
        else
        {
            vEnd[i] = v[i] + vec3(kickFactor(h, m[i], 0.0)*f[i]);
            wEnd[i] = w[i] + vec3(kickFactor(h, I[i], 0.0)*t[i]);
        }
    }
}

// The second half kick of the owned particles; true if a state is not finite
// (checked only when asked)
template<bool Drag>
bool halfKick
(
    Foam::dem::demParticles& P, Foam::dem::kickFactorMemo* __restrict kv0,
    Foam::dem::kickFactorMemo* __restrict kw0, double h, bool checkFinite
)
{
    using Foam::dem::vec3;
    const std::size_t N = P.size();
    const vec3* __restrict x = P.x.data();
    vec3* __restrict v = P.v.data();
    vec3* __restrict w = P.omega.data();
    const vec3* __restrict f = P.f.data();
    const vec3* __restrict t = P.torque.data();
    const double* __restrict m = P.mass.data();
    const double* __restrict I = P.inertia.data();
    const unsigned char* __restrict ghost = P.ghost.data();
    bool bad = false;
    for (std::size_t i = 0; i < N; ++i)
    {
        if (ghost[i]) continue;
        if (Drag)
        {
            const vec3 dv = kick(P, i, memoKickFactor(kv0[i], h, m[i], P.dragCoeff[i]));
            if (P.dragCoeff[i] > 0)
            {
                P.dragImpulse[i] += m[i]*dv - h*f[i];
            }
            v[i] += dv;
            w[i] += spinKick(P, i, memoKickFactor(kw0[i], h, I[i], P.rotDragCoeff[i]));
        }
        else
        {
            v[i] += vec3(kickFactor(h, m[i], 0.0)*f[i]);
            w[i] += vec3(kickFactor(h, I[i], 0.0)*t[i]);
        }
        if (checkFinite)
        {
            bad = bad || !std::isfinite(v[i].squaredNorm() + w[i].squaredNorm()
                + x[i].squaredNorm());
        }
    }
    return bad;
}

} // namespace

void Foam::dem::demSystem::substep()
{
    demParticles& P = particles_;
    const std::size_t N = P.size();
    const double h = 0.5*dtSub_;
    const double dt = dtSub_;
    vEnd_.resize(N);
    wEnd_.resize(N);
    const bool track = !needRebuild_ && x0_.size() == N;
    const bool drag = anyFluidDrag(P);
    // the memo holds factors of one half step; an entry whose (beta, m) differ
    // from its particle's (another particle after a migration) is recomputed
    const auto sizeKickMemo = [&]()
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        if (kickH_ != h)
        {
            kickV_.clear();
            kickW_.clear();
            kickH_ = h;
        }
        kickV_.resize(P.size(), kickFactorMemo{nan, nan, 0});
        kickW_.resize(P.size(), kickFactorMemo{nan, nan, 0});
    };
    if (drag) sizeKickMemo();
    std::size_t tooFast = N;
    const double maxDisp2 = drag
        ? halfKickDrift<true>(P, vEnd_.data(), wEnd_.data(), x0_.data(), kickV_.data(),
            kickW_.data(), track, h, dt, tooFast)
        : halfKickDrift<false>(P, vEnd_.data(), wEnd_.data(), x0_.data(), nullptr, nullptr,
            track, h, dt, tooFast);
    if (tooFast < N)
    {
        const std::size_t i = tooFast;
        const vec3 dx = dt*P.v[i];
        std::ostringstream os;
        os  << "particle " << P.id[i] << " moved " << toString(dx.norm())
            << " m in DEM step " << step_ << ", more than its radius " << toString(P.radius[i])
            << " m: the time step is too large for its velocity " << toString(P.v[i].norm())
            << " m/s (contacts could be tunnelled)";
        throw numericalError(os.str(), P.id[i], step_);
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
    bool rebuilt = false;
    if (needBuild || needRebuild_ || x0_.size() != P.size())
    {
        rebuild();
        rebuilt = true;
    }
    if (exchange_ || vEnd_.size() != P.size())
    {
        // particles migrated / ghosts refreshed: predict again (f, torque
        // travel with the particles); between rebuilds the ghosts only
        const bool ghostsOnly = exchange_ && !needBuild && !rebuilt && vEnd_.size() == P.size();
        vEnd_.resize(P.size());
        wEnd_.resize(P.size());
        if (drag || anyFluidDrag(P))
        {
            sizeKickMemo();
            predictEnd<true>(P, vEnd_.data(), wEnd_.data(), kickV_.data(), kickW_.data(), h,
                ghostsOnly);
        }
        else
        {
            predictEnd<false>(P, vEnd_.data(), wEnd_.data(), nullptr, nullptr, h, ghostsOnly);
        }
    }
    computeForces(dt);
    // the coupling sets drag only between steps, but migrated particles carry theirs
    const bool dragEnd = drag || (exchange_ && anyFluidDrag(P));
    if (dragEnd) sizeKickMemo();
    const bool bad = dragEnd
        ? halfKick<true>(P, kickV_.data(), kickW_.data(), h, settings_.checkFinite)
        : halfKick<false>(P, nullptr, nullptr, h, settings_.checkFinite);
    const std::size_t Nend = P.size();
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
