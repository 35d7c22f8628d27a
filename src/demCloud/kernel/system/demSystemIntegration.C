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
