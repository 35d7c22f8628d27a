/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Single-scene runs with analytic answers, shared by the unit tests (which
    assert on the errors) and the verification driver (which tabulates error
    against wall-clock time over a range of time steps).

    dtFraction: the time step is t_c/dtFraction (t_c of the scene's pair).
\*---------------------------------------------------------------------------*/
#ifndef demVerificationCases_H
#define demVerificationCases_H

#include "demContactModels.H"

#include <string>
#include <vector>

namespace Foam
{
namespace dem
{
namespace verification
{

struct result
{
    std::string name;      //!< quantity, e.g. "restitution"
    double measured = 0;
    double analytic = 0;
    double error = 0;      //!< |measured - analytic|/|analytic| (or absolute)
    double seconds = 0;    //!< wall-clock of the run
    long steps = 0;
    double dt = 0;
};

//- Normal impact on a plane: restitution and contact duration
std::vector<result> normalImpactWall(contactModelType m, double e, double dtFraction);

//- Head-on impact of two equal particles: restitution and contact duration
std::vector<result> normalImpactPair(contactModelType m, double e, double dtFraction);

//- Oblique impact on a plane (e = 1, kt/kn = 2/7, linear model);
//  ratio = v_t/v_n of the contact point before impact.
//  Sticking (ratio <= 3.5 mu): v_c' = -v_c; sliding (ratio >= 7 mu):
//  v_t' = v_t - 2 mu v_n, omega' = 5 mu v_n/r. Results: tangential
//  restitution of the contact point and rebound spin.
std::vector<result> obliqueImpactWall(double ratio, double mu, double dtFraction);

//- Particle resting on a plane: overlap = m g/kn; column of n particles:
//  overlap between k and k+1 = (n-k-1) m g/kn (worst error over the column)
std::vector<result> restingColumn(int n, double dtFraction);

//- Free fall for time T: z = z0 + v0 T - g T^2/2 (no contact)
std::vector<result> freeFall(double dtFraction);

//- Sphere on an incline of angle alpha (deg): rolling without slipping,
//  a = 5/7 g sin(alpha), when mu >= 2/7 tan(alpha); else sliding
//  a = g (sin - mu cos)
std::vector<result> incline(double alphaDeg, double mu, double dtFraction);

//- Elastic (e = 1) gas of particles in a box: relative energy drift
std::vector<result> elasticGasEnergy(contactModelType m, double dtFraction, int nSide);

} // namespace verification
} // namespace dem
} // namespace Foam

#endif
