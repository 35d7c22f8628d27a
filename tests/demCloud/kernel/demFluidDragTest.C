/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The particle side of the fluid drag F = beta (u - v): each half kick
    integrates it exactly for a frozen force and fluid velocity, so that a
    particle settles on the analytic exponential for any beta dt/m (response
    times far below the DEM step included), never overshoots the fluid
    velocity, and the accumulated drag impulse is the momentum the drag gave.
\*---------------------------------------------------------------------------*/
#include "demTestScenes.H"

#include <gtest/gtest.h>
#include <cmath>

using namespace demTest;

namespace
{

struct dragScene
{
    demSpeciesTable table;
    demSettings settings;
    double d = 0.002, rhoP = 2000, rhoF = 1000;

    dragScene()
    {
        speciesParams s = glass(d);
        s.density = rhoP;
        table.addSpecies(s);
        table.addWallMaterial(steel());
        settings.fluidDensity = rhoF;
        settings.gravity = vec3(0, 0, -9.81);
    }
    double mass() const { return rhoP*pi/6*d*d*d; }
    double buoyantWeight() const { return (rhoP - rhoF)*pi/6*d*d*d*9.81; }
};

} // namespace

TEST(DemFluidDrag, SettlingFollowsTheExponentialForAnyResponseTime)
{
    // m dv/dt = -W_b - beta v from rest: v = -W_b/beta (1 - exp(-beta t/m)),
    // exact up to rounding because gravity and u are constant over a kick
    for (const double ratio : {0.01, 1.0, 100.0, 1e4})    // beta dt / m
    {
        dragScene s;
        demSystem sys(s.table, s.settings);
        sys.addParticle(1, 0, s.d, vec3(0, 0, 1));
        const double m = s.mass(), dt = 1e-5, beta = ratio*m/dt;
        sys.particles().dragCoeff[0] = beta;
        sys.initialise(dt);
        const double vt = s.buoyantWeight()/beta;
        for (int k = 1; k <= 200; ++k)
        {
            sys.step();
            const double t = k*dt;
            const double exact = -vt*(-std::expm1(-beta*t/m));
            ASSERT_NEAR(sys.particles().v[0][2], exact, 1e-11*vt) << "beta dt/m " << ratio << ", step " << k;
            // monotone: never faster than the terminal velocity
            ASSERT_LE(-sys.particles().v[0][2], vt*(1 + 1e-12));
        }
    }
}

TEST(DemFluidDrag, StiffDragCarriesTheParticleWithTheFluidWithoutOvershoot)
{
    // a response time 1e4 times below the DEM step: after one step the
    // particle moves with the fluid (plus its settling velocity), and it
    // stays there instead of oscillating about it
    dragScene s;
    s.settings.gravity = vec3::Zero();
    demSystem sys(s.table, s.settings);
    sys.addParticle(1, 0, s.d, vec3(0, 0, 1), vec3(-3, 0, 0));
    const double dt = 1e-5, beta = 1e4*s.mass()/dt;
    sys.particles().dragCoeff[0] = beta;
    sys.particles().uFluid[0] = vec3(2, 0.5, 0);
    sys.initialise(dt);
    double prevGap = 5;
    for (int k = 0; k < 50; ++k)
    {
        sys.step();
        const double gap = (sys.particles().v[0] - sys.particles().uFluid[0]).norm();
        EXPECT_LE(gap, prevGap);
        prevGap = gap;
        EXPECT_LT(sys.particles().v[0][0], 2 + 1e-12);  // no overshoot past u
    }
    EXPECT_LT(prevGap, 1e-12);
}

TEST(DemFluidDrag, DragImpulseIsTheMomentumTheDragGave)
{
    // m (v - v0) = J_drag + W_b t for a free particle in a cross flow
    dragScene s;
    demSystem sys(s.table, s.settings);
    const vec3 v0(0.1, -0.2, 0.3);
    sys.addParticle(1, 0, s.d, vec3(0, 0, 1), v0);
    const double m = s.mass(), dt = 1e-5;
    sys.particles().dragCoeff[0] = 0.3*m/dt;
    sys.particles().uFluid[0] = vec3(0.5, 0, 0);
    sys.initialise(dt);
    const int n = 300;
    for (int k = 0; k < n; ++k) sys.step();
    const vec3 weight(0, 0, -s.buoyantWeight());
    const vec3 balance = m*(sys.particles().v[0] - v0) - sys.particles().dragImpulse[0] - weight*(n*dt);
    EXPECT_LT(balance.norm(), 1e-12*m);
    // the drag pulled the particle along the flow
    EXPECT_GT(sys.particles().dragImpulse[0][0], 0);
}

TEST(DemFluidDrag, StiffDragInABedOnAWallStaysBounded)
{
    // a stack of particles with a response time 100 times below the DEM
    // step, pushed onto a floor by a downward flow: with the drag that stiff
    // the bed creeps (overdamped, time scale beta/kn) and no particle ever
    // moves much faster than the flow; contacts stay bounded
    dragScene s;
    demSystem sys(s.table, s.settings);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    rng r;
    int id = 0;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            for (int k = 0; k < 4; ++k)
            {
                sys.addParticle(++id, 0, s.d,
                    vec3(i*0.0021 + 1e-5*r(), j*0.0021 + 1e-5*r(), (0.001 + k*0.002)*(1 - 1e-4)));
            }
    demSpeciesTable built = s.table;
    built.build();
    const double dt = analyseStability(built, sys.model(), 10).dtMax;
    const double beta = 100*s.mass()/dt, uDown = 1e-3;
    for (std::size_t p = 0; p < sys.particles().size(); ++p)
    {
        sys.particles().dragCoeff[p] = beta;
        sys.particles().uFluid[p] = vec3(0, 0, -uDown);
    }
    sys.initialise(dt);
    const double vLimit = uDown + s.buoyantWeight()/beta;
    double vMax = 0;
    for (int k = 0; k < 4000; ++k)
    {
        sys.step();
        for (const vec3& v : sys.particles().v) vMax = std::max(vMax, v.norm());
    }
    // the flow plus what the contacts from above add, never an overshoot
    EXPECT_LT(vMax, 1.01*vLimit);
    double zMin = 1;
    for (const vec3& x : sys.particles().x) zMin = std::min(zMin, x[2]);
    // pressed onto the floor, with an overlap below 5 % of the radius
    EXPECT_GT(zMin, 0.95*s.d/2);
    EXPECT_LT(zMin, s.d/2);
}

TEST(DemFluidDrag, FluidTorqueSpinsTheParticleDownExactlyForAnyResponseTime)
{
    // I dw/dt = beta_r (W - w): w = W + (w0 - W) exp(-beta_r t/I)
    for (const double ratio : {0.01, 1.0, 1e4})    // beta_r dt / I
    {
        dragScene s;
        s.settings.gravity = vec3::Zero();
        demSystem sys(s.table, s.settings);
        sys.addParticle(1, 0, s.d, vec3(0, 0, 1), vec3::Zero(), vec3(0, 0, 50));
        const double dt = 1e-5, I = sys.particles().inertia[0], beta = ratio*I/dt;
        const vec3 W(0, 3, -10);
        sys.particles().rotDragCoeff[0] = beta;
        sys.particles().omegaFluid[0] = W;
        sys.initialise(dt);
        for (int k = 1; k <= 100; ++k)
        {
            sys.step();
            const double decay = std::exp(-beta*k*dt/I);
            const vec3 exact = W + (vec3(0, 0, 50) - W)*decay;
            ASSERT_LT((sys.particles().omega[0] - exact).norm(), 1e-10*60) << ratio << " " << k;
        }
    }
}
