/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Rolling resistance as plain structs with an inline static torque(),
    dispatched once per contact list like the contact laws (rollingNone
    compiles to nothing: a case without rolling resistance pays nothing).

    wr is the rolling part of the relative angular velocity of a with respect
    to b (or the wall), w_a - w_b without its component along n; wrd the same
    from the predicted end-of-step spins. The torque acts on a, -torque on b.
    Mmax = muR R* Fn+ is the largest rolling torque (Fn+ = max(Fn, 0)).

    rollingConstantTorque (Zhou et al. 1999; model A of Ai et al. 2011):
        M = -Mmax wrd/|wrd|, capped at Irel |wrd|/dt so that it stops a
        relative rotation within a step but never reverses it
        (Irel = (1/I_a + 1/I_b)^-1). A sphere on a slope steeper than the
        limit rolls with the analytic deceleration; on a gentler slope it
        creeps at a speed of order g dt (use epsd for static heaps).
    rollingEPSD (elastic-plastic spring-dashpot, model C of Ai et al. 2011):
        spring  Mk <- Mk - k_r wr dt,  k_r = 2.25 muR^2 kn R*^2, |Mk| <= Mmax
        damper  Md = -C_r wrd,  C_r = 2 zeta_r sqrt(I_r k_r), off while the
                spring is at Mmax (fully mobilised)
        I_r = (1/(I_a + m_a r_a^2) + 1/(I_b + m_b r_b^2))^-1 (wall: I + m r^2)
        The stored spring torque Mk is the contact's rolling history.
\*---------------------------------------------------------------------------*/
#ifndef demRollingModels_H
#define demRollingModels_H

#include "demContactModels.H"
#include "demSpecies.H"
#include "demTypes.H"

#include <cmath>

namespace Foam
{
namespace dem
{

//- Inertias of a contact seen by the rolling models
struct rollingInertia
{
    double Irel;   //!< (1/I_a + 1/I_b)^-1: the spin inertia of the pair
    double Ir;     //!< rolling inertia of Ai et al. (EPSD damping)
};

struct rollingNone
{
    static constexpr bool active = false;
    static constexpr bool hasHistory = false;

    [[gnu::always_inline]] static inline vec3 torque
    (
        const pairParams&, const vec3&, const vec3&, const vec3&, double,
        double, double, const rollingInertia&, double, vec3&
    )
    {
        return vec3::Zero();
    }
};

struct rollingConstantTorque
{
    static constexpr bool active = true;
    static constexpr bool hasHistory = false;

    [[gnu::always_inline]] static inline vec3 torque
    (
        const pairParams& p, const vec3& /*n*/, const vec3& /*wr*/, const vec3& wrd,
        double FnPos, double /*kn*/, double rEff, const rollingInertia& I, double dt,
        vec3& /*hist*/
    )
    {
        const double w = wrd.norm();
        if (!(w > 0)) return vec3::Zero();
        // (dt = 0: the first evaluation, no step to limit)
        const double Mmax = p.muR*rEff*FnPos;
        const double M = dt > 0 ? std::min(Mmax, I.Irel*w/dt) : Mmax;
        return (-M/w)*wrd;
    }
};

struct rollingEPSD
{
    static constexpr bool active = true;
    static constexpr bool hasHistory = true;

    [[gnu::always_inline]] static inline vec3 torque
    (
        const pairParams& p, const vec3& n, const vec3& wr, const vec3& wrd,
        double FnPos, double kn, double rEff, const rollingInertia& I, double dt,
        vec3& hist
    )
    {
        rotateIntoTangentPlane(hist, n);
        const double kr = p.kRollFactor*kn*rEff*rEff;
        hist -= (kr*dt)*wr;
        const double Mmax = p.muR*rEff*FnPos;
        const double M2 = hist.squaredNorm();
        if (M2 >= Mmax*Mmax)
        {
            // fully mobilised: the spring at the limit, no damping
            hist *= M2 > 0 ? Mmax/std::sqrt(M2) : 0.0;
            return hist;
        }
        vec3 M = hist - (2*p.rollDampRatio*std::sqrt(I.Ir*kr))*wrd;
        const double Mt2 = M.squaredNorm();
        if (Mt2 > Mmax*Mmax) M *= Mmax/std::sqrt(Mt2);
        return M;
    }
};

//- Call f(model{}) with the struct of the selected rolling model
template<class F>
inline void dispatchRollingModel(rollingModelType t, F&& f)
{
    switch (t)
    {
        case rollingModelType::none: f(rollingNone{}); break;
        case rollingModelType::constantTorque: f(rollingConstantTorque{}); break;
        case rollingModelType::epsd: f(rollingEPSD{}); break;
    }
}

} // namespace dem
} // namespace Foam

#endif
