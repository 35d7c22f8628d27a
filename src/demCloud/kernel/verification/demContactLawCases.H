/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Scenes of the contact-law benchmark set (docs/verification/contactLaws.md):
    friction in sliding and spinning impacts, damped Hertz restitution,
    rolling resistance. Shared by the unit tests (which assert on the errors)
    and the verification driver (error against run time over dt = t_c/N).

    The sphere (d 0.01 m, 2500 kg/m3, E 5e7 Pa, nu 0.3; linear kn 1e5 N/m)
    meets a rigid plane z = 0.
\*---------------------------------------------------------------------------*/
#ifndef demContactLawCases_H
#define demContactLawCases_H

#include "demVerificationCases.H"

namespace Foam
{
namespace dem
{
namespace verification
{

//- Oblique impact in gross sliding (v_t = 4 v_n, back-spin 'spin' v_n/r):
//  friction impulse over the repulsive normal impulse (= mu), over the net
//  normal impulse (= mu with clipNormalForce), the worst sign of
//  F_t . v_slip over the steps (must be <= 0: friction opposes the slip) and
//  the number of steps with the wrong sign
std::vector<result> slidingImpact
(
    contactModelType m, double e, double mu, double spin, bool clip, double dtFraction
);

//- Oblique impact of two unequal spheres (d and d/2, same material) in gross
//  sliding, the small one spinning: the same friction measures as
//  slidingImpact (over the repulsive impulse, worst cos, wrong-sign steps)
//  plus the pair's linear momentum error (exact) and angular momentum error
//  (of order delta/(r1 + r2): the lever arm is the radius, not r - delta/2)
std::vector<result> unequalSpheresImpact(contactModelType m, double e, double mu, double dtFraction);

//- Normal impact on a rigid plane with damping: restitution against the
//  model's numerically converged value (dt = t_c/4000) and against e
//  (clip: with clipNormalForce, which raises the restitution above e)
std::vector<result> dampedRestitution
(
    contactModelType m, double e, double dtFraction, bool clip = false
);

//- A sphere rolling at v0 = 0.1 m/s on a plane with rolling resistance muR:
//  the distance to rest against v0^2/(2 a), a = 5/7 muR g, and the time to
//  rest against v0/a (constantTorque exactly; epsd after its elastic wind-up)
std::vector<result> rollingToRest(rollingModelType r, double muR, double dtFraction);

//- A sphere on an incline of alpha degrees with rolling resistance muR:
//  tan(alpha) > muR: rolls with a = 5/7 g (sin - muR cos) (distance after
//  0.2 s); tan(alpha) < muR (epsd): stays (displacement after 0.2 s / d)
std::vector<result> rollingIncline(rollingModelType r, double alphaDeg, double muR, double dtFraction);

//- Angle of repose [deg] of a heap of 400 spheres (d 2 mm +- 10 %) released
//  from a cylinder onto a rough floor, with rolling resistance muR (epsd)
std::vector<result> heapAngle(double muR);

} // namespace verification
} // namespace dem
} // namespace Foam

#endif
