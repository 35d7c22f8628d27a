/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Contact laws as plain structs with an inline static evaluate(); the system
    dispatches once per contact list on the selected model (dispatchContactModel)
    so that the per-pair maths is inlined (no virtual call per pair).

    Conventions: n is the unit normal pointing from partner b to particle a,
    delta > 0 the overlap, vrel the velocity of a's contact point relative to
    b's at mid-step (it advances the spring), vdamp the same at the end of
    the step (predicted, used by the dashpots: keeps restitution second
    order in dt), hist the tangential spring displacement of a relative to b (in the
    tangent plane). The returned force acts on a; b gets its opposite.

    linearSpringDashpot (paper Eq. 6-8):
        Fn = kn delta - eta_n vn,  eta_n = 2 beta sqrt(m* kn)
        Ft = -kt dt - eta_t vt,    eta_t = 2 beta sqrt(m* kt)
        kt |dt| > mu Fn+  ->  dt scaled to kt |dt| = mu Fn+, Ft = -kt dt
        |Ft| > mu Fn+     ->  Ft scaled to mu Fn+ (spring kept)
        (Fn+ = max(Fn, 0); with clipNormalForce Fn itself is max(Fn, 0))
    hertzMindlin (Hertz normal, Mindlin no-slip tangential, Tsuji damping):
        Sn = 2 E* sqrt(R* delta), Fn = 2/3 Sn delta - 2 sqrt(5/6) beta sqrt(Sn m*) vn
        St = 8 G* sqrt(R* delta), Ft = -St dt - 2 sqrt(5/6) beta sqrt(St m*) vt
\*---------------------------------------------------------------------------*/
#ifndef demContactModels_H
#define demContactModels_H

#include "demTypes.H"
#include "demSpecies.H"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace Foam
{
namespace dem
{

enum class contactModelType
{
    linearSpringDashpot,
    hertzMindlin
};

//- Name -> model (throws parameterError naming the allowed names)
contactModelType contactModelFromName(const std::string& name);
std::string contactModelName(contactModelType t);
std::vector<std::string> contactModelNames();

//- What a law returns for one contact (fields the caller does not read are
//  optimised away: the structs are inlined)
struct contactForce
{
    vec3 F;          //!< total force on a
    vec3 Ft;         //!< tangential part
    double Fn;       //!< normal force (after clipping, if on)
    double kn;       //!< normal tangent stiffness dFn/ddelta (rolling spring)
    bool slip;       //!< Coulomb slider active
};

//- Rotate a stored spring (displacement or torque) into the current tangent
//  plane, keeping its length (a spring below 1e-140 is dropped: avoids
//  denormal arithmetic)
[[gnu::always_inline]] inline void rotateIntoTangentPlane(vec3& hist, const vec3& n)
{
    const double h2 = hist.squaredNorm();
    if (h2 < 1e-280)
    {
        hist.setZero();
    }
    else
    {
        vec3 hp = hist - n*n.dot(hist);
        const double hp2 = hp.squaredNorm();
        hist = hp2 > 0 ? vec3(hp*std::sqrt(h2/hp2)) : vec3::Zero();
    }
}

//- The tangential spring's step, shared by both laws: the stored
//  displacement rotated into the current tangent plane, then the tangential
//  displacement of the step (vt dt) added. A function of the geometry and the
//  kinematics only, so the pair loop can take it in a pass of its own.
[[gnu::always_inline]] inline void advanceSpring
(
    vec3& hist, const vec3& n, const vec3& vt, double dt
)
{
    rotateIntoTangentPlane(hist, n);
    hist += vt*dt;
}

//- The tangential velocity of the contact point (normal part removed)
[[gnu::always_inline]] inline vec3 tangentialPart(const vec3& vrel, const vec3& n)
{
    return vrel - vrel.dot(n)*n;
}

//- Tangential force from the advanced spring (spring + Coulomb slider),
//  shared by both laws
//
//  The spring alone is truncated to the Coulomb limit mu Fn+ (Fn+ = max(Fn, 0)):
//  the stored displacement never takes the dashpot in, so that a spring
//  stiffening while loading (Mindlin: k_t ~ sqrt(delta)) cannot turn the
//  friction along the slip. Sticking, the spring and dashpot act together,
//  capped at mu Fn+ as well.
[[gnu::always_inline]] inline vec3 slidingLimitedForce
(
    double kt, double etaT, double mu, double FnPos, const vec3& vtd, vec3& hist,
    bool& slip
)
{
    const double FtMax = mu*FnPos;
    const vec3 Fs = -kt*hist;
    const double Fs2 = Fs.squaredNorm();
    if (Fs2 > FtMax*FtMax)
    {
        // sliding: the spring truncated to the slider's force
        slip = true;
        const double s = FtMax/std::sqrt(Fs2);
        hist *= s;
        return Fs*s;
    }
    vec3 Ft = Fs - etaT*vtd;
    const double Ft2 = Ft.squaredNorm();
    slip = Ft2 > FtMax*FtMax;
    if (slip)
    {
        Ft *= FtMax/std::sqrt(Ft2);
    }
    return Ft;
}

//- Normal force after the optional clip at zero
[[gnu::always_inline]] inline double clippedNormal(double Fn, bool clip)
{
    return clip && Fn < 0 ? 0.0 : Fn;
}

struct linearSpringDashpot
{
    static constexpr const char* typeName = "linearSpringDashpot";

    //- The roots of the law that need only the overlap and the pair's
    //  constants (the pair loop takes them in its geometry pass)
    struct prelude { double sm; };

    [[gnu::always_inline]] static inline prelude prepare
    (
        double /*delta*/, double mEff, double /*rEff*/
    )
    {
        return {std::sqrt(mEff)};
    }

    [[gnu::always_inline]] static inline contactForce evaluate
    (
        const pairParams& p, double delta, const vec3& n, const vec3& vrel,
        const vec3& vdamp, double mEff, double rEff, double dt, vec3& hist
    )
    {
        return evaluate(p, prepare(delta, mEff, rEff), delta, n, vrel, vdamp, dt, hist);
    }

    [[gnu::always_inline]] static inline contactForce evaluate
    (
        const pairParams& p, const prelude& q, double delta, const vec3& n,
        const vec3& vrel, const vec3& vdamp, double dt, vec3& hist
    )
    {
        advanceSpring(hist, n, tangentialPart(vrel, n), dt);
        return evaluateAdvanced(p, q, delta, n, vdamp, hist);
    }

    //- The law, given the spring advanced by advanceSpring
    [[gnu::always_inline]] static inline contactForce evaluateAdvanced
    (
        const pairParams& p, const prelude& q, double delta, const vec3& n,
        const vec3& vdamp, vec3& hist
    )
    {
        contactForce c;
        const double sm = q.sm;
        const double vnd = vdamp.dot(n);
        c.Fn = clippedNormal(p.kn*delta - p.etaNFactor*sm*vnd, p.clipFn);
        c.kn = p.kn;
        const vec3 vtd = vdamp - vnd*n;
        c.Ft = slidingLimitedForce(p.kt, p.etaTFactor*sm, p.mu, std::max(c.Fn, 0.0), vtd,
            hist, c.slip);
        c.F = c.Fn*n + c.Ft;
        return c;
    }
};

struct hertzMindlin
{
    static constexpr const char* typeName = "hertzMindlin";

    //- sqrt(R* delta) and, for the dashpots of both springs, sqrt(S m*) from
    //  one root: sqrt(a m*)
    struct prelude { double a; double sam; };

    [[gnu::always_inline]] static inline prelude prepare
    (
        double delta, double mEff, double rEff
    )
    {
        const double a = std::sqrt(rEff*delta);
        return {a, std::sqrt(a*mEff)};
    }

    [[gnu::always_inline]] static inline contactForce evaluate
    (
        const pairParams& p, double delta, const vec3& n, const vec3& vrel,
        const vec3& vdamp, double mEff, double rEff, double dt, vec3& hist
    )
    {
        return evaluate(p, prepare(delta, mEff, rEff), delta, n, vrel, vdamp, dt, hist);
    }

    [[gnu::always_inline]] static inline contactForce evaluate
    (
        const pairParams& p, const prelude& q, double delta, const vec3& n,
        const vec3& vrel, const vec3& vdamp, double dt, vec3& hist
    )
    {
        advanceSpring(hist, n, tangentialPart(vrel, n), dt);
        return evaluateAdvanced(p, q, delta, n, vdamp, hist);
    }

    //- The law, given the spring advanced by advanceSpring
    [[gnu::always_inline]] static inline contactForce evaluateAdvanced
    (
        const pairParams& p, const prelude& q, double delta, const vec3& n,
        const vec3& vdamp, vec3& hist
    )
    {
        contactForce c;
        const double a = q.a;
        const double Sn = 2*p.Estar*a;
        const double St = 8*p.Gstar*a;
        const double sam = q.sam;
        const double gn = p.hertzDampN*sam;
        const double gt = p.hertzDampT*sam;
        const double vnd = vdamp.dot(n);
        c.Fn = clippedNormal((2.0/3.0)*Sn*delta - gn*vnd, p.clipFn);
        c.kn = Sn;
        const vec3 vtd = vdamp - vnd*n;
        c.Ft = slidingLimitedForce(St, gt, p.mu, std::max(c.Fn, 0.0), vtd, hist, c.slip);
        c.F = c.Fn*n + c.Ft;
        return c;
    }
};

//- Call f(model{}) with the struct of the selected model (once per list)
template<class F>
inline void dispatchContactModel(contactModelType t, F&& f)
{
    switch (t)
    {
        case contactModelType::linearSpringDashpot: f(linearSpringDashpot{}); break;
        case contactModelType::hertzMindlin: f(hertzMindlin{}); break;
    }
}

//- Analytic linear spring-dashpot contact duration and restitution
double linearContactDuration(double kn, double etaN, double mEff);

//- Hertz maximum overlap at impact speed v (Johnson 1985, 11.4):
//  delta_max = (15 m* v^2/(16 E* sqrt(R*)))^(2/5)
double hertzMaxOverlap(double Estar, double rEff, double mEff, double v);

//- Hertz elastic contact duration at impact speed v (Johnson 1985):
//  t_c = 2.94328 delta_max/v = 2.86827 (m*^2/(R* E*^2 v))^(1/5)
double hertzContactDuration(double Estar, double rEff, double mEff, double v);

} // namespace dem
} // namespace Foam

#endif
