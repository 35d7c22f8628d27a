/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Walls: moving-surface plane (belt), rotating drum (cylinder with a
    surface velocity, geometry fixed), triangulated surfaces (face / edge /
    vertex without double counting), periodic crossing and contacts across
    the periodic boundary.
\*---------------------------------------------------------------------------*/
#include "demTestScenes.H"

#include <gtest/gtest.h>
#include <cmath>

using namespace demTest;

namespace
{
demSpeciesTable table(double mu = 0.5, double e = 0.5)
{
    demSpeciesTable t;
    speciesParams s = glass();
    s.friction = mu;
    s.restitution = e;
    s.kn = 1e4;
    t.addSpecies(s);
    wallMaterial w = steel();
    w.friction = mu;
    w.restitution = e;
    w.kn = 1e4;
    t.addWallMaterial(w);
    return t;
}

//- Flat square [-1,1]^2 * h at z = 0 split into n x n x 2 triangles
demTriSurface flatGrid(int n, double h)
{
    demTriSurface s;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            s.points.push_back(vec3(h*(-1 + 2.0*i/n), h*(-1 + 2.0*j/n), 0));
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
            const int p0 = j*(n + 1) + i, p1 = p0 + 1, p2 = p0 + n + 1, p3 = p2 + 1;
            s.triangles.push_back({{p0, p1, p3}});
            s.triangles.push_back({{p0, p3, p2}});
        }
    return s;
}

vec3 restingForce(bool tri, const vec3& where)
{
    demSettings set;
    set.gravity = vec3::Zero();
    demSystem sys(table(), set);
    if (tri)
    {
        sys.walls().addSurface(flatGrid(4, 0.02));
    }
    else
    {
        sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    }
    sys.addParticle(1, 0, 0.01, where + vec3(0, 0, 0.005 - 1e-4));
    sys.initialise(1e-6);
    EXPECT_LE(sys.nWallContacts(), 1u);
    return sys.particles().f[0];
}
} // namespace

TEST(DemWalls, TriangulatedFlatSurfaceEqualsPlane)
{
    const vec3 plane = restingForce(false, vec3::Zero());
    EXPECT_NEAR(plane[2], 1e4*1e-4, 1e-9);
    // over a face, over an interior edge, over a vertex shared by 6 triangles
    for (const vec3& where : {vec3(0.003, -0.002, 0), vec3(0.005, 0.0049, 0),
        vec3(0.01, 0.0, 0), vec3(0, 0, 0)})
    {
        const vec3 f = restingForce(true, where);
        EXPECT_NEAR((f - plane).norm(), 0.0, 1e-9*plane.norm()) << where.transpose();
    }
}

TEST(DemWalls, TriangulatedConvexEdgeAndConcaveCorner)
{
    // outside the outer edge x = 0.02 of the flat grid: one edge contact
    demSettings set;
    set.gravity = vec3::Zero();
    {
        demSystem sys(table(), set);
        sys.walls().addSurface(flatGrid(4, 0.02));
        const double s = (0.005 - 1e-4)/std::sqrt(2.0);
        sys.addParticle(1, 0, 0.01, vec3(0.02 + s, 0.003, s));
        sys.initialise(1e-6);
        EXPECT_EQ(sys.nWallContacts(), 1u);
        const vec3 f = sys.particles().f[0];
        EXPECT_NEAR(f.norm(), 1.0, 1e-6);
        EXPECT_NEAR(f[0], f[2], 1e-9);
    }
    {
        // concave corner: floor + vertical wall at x = 0.02, both faces count
        demTriSurface s = flatGrid(2, 0.02);
        const int b = int(s.points.size());
        s.points.push_back(vec3(0.02, -0.02, 0));
        s.points.push_back(vec3(0.02, 0.02, 0));
        s.points.push_back(vec3(0.02, 0.02, 0.04));
        s.points.push_back(vec3(0.02, -0.02, 0.04));
        s.triangles.push_back({{b, b + 1, b + 2}});
        s.triangles.push_back({{b, b + 2, b + 3}});
        demSystem sys(table(), set);
        sys.walls().addSurface(s);
        sys.addParticle(1, 0, 0.01, vec3(0.02 - 0.0049, 0.001, 0.0049));
        sys.initialise(1e-6);
        EXPECT_EQ(sys.nWallContacts(), 2u);
        EXPECT_NEAR(sys.particles().f[0][0], -1.0, 1e-6);
        EXPECT_NEAR(sys.particles().f[0][2], 1.0, 1e-6);
    }
}

TEST(DemWalls, MovingBeltDragsParticleToRolling)
{
    demSettings set;
    demSystem sys(table(0.5), set);
    demWallMotion belt;
    belt.U = vec3(0.2, 0, 0);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0, belt);
    const double m = 2500*M_PI*1e-6/6;
    sys.addParticle(1, 0, 0.01, vec3(0, 0, 0.005 - m*9.81/1e4));
    sys.initialise(1e-5);
    for (int k = 0; k < 20000; ++k) sys.step();
    const auto& P = sys.particles();
    const double vc = P.v[0][0] - 0.005*P.omega[0][1];
    EXPECT_NEAR(vc, 0.2, 2e-3);
    // angular momentum about the contact point is conserved: v = 2/7 U
    EXPECT_NEAR(P.v[0][0], 2.0/7.0*0.2, 2e-3);
}

TEST(DemWalls, RotatingDrumSurfaceVelocityWithoutMovingGeometry)
{
    demSettings set;
    demSystem sys(table(0.8), set);
    demWallMotion rot;
    rot.Omega = vec3(0, 2.0, 0);   // rotation about the y axis
    const double R = 0.05;
    sys.walls().addCylinder(vec3::Zero(), vec3::UnitY(), R, true, 0, rot);
    const double m = 2500*M_PI*1e-6/6;
    sys.addParticle(1, 0, 0.01, vec3(0, 0, -R + 0.005 - m*9.81/1e4));
    sys.initialise(1e-5);
    double maxSlip = 0;
    for (int k = 0; k < 30000; ++k)
    {
        sys.step();
        if (k > 10000 && sys.nWallContacts() == 1)
        {
            const auto& P = sys.particles();
            const vec3 n = -P.x[0].normalized();           // wall -> particle
            const vec3 c = P.x[0] - 0.005*n;               // contact point (approx)
            const vec3 vw = rot.Omega.cross(c);
            const vec3 vp = P.v[0] - 0.005*P.omega[0].cross(n);
            const vec3 slip = (vp - vw) - (vp - vw).dot(n)*n;
            maxSlip = std::max(maxSlip, slip.norm());
        }
    }
    EXPECT_LT(maxSlip, 0.02*2.0*R);
    EXPECT_EQ(sys.walls().cylinders[0].origin, vec3::Zero());
    EXPECT_GT(sys.particles().x[0][0], 0.0);   // dragged up the rising side
}

TEST(DemWalls, FiniteCylinderAndOutsideContact)
{
    demCylinderWall c;
    c.radius = 0.1;
    c.inside = false;
    c.axialMin = 0;
    c.axialMax = 1;
    vec3 n;
    EXPECT_NEAR(c.distance(vec3(0.15, 0, 0.5), n), 0.05, 1e-15);
    EXPECT_NEAR(n[0], 1.0, 1e-15);
    EXPECT_TRUE(std::isinf(c.distance(vec3(0.15, 0, 1.5), n)));
    demWalls w;
    EXPECT_THROW(w.addCylinder(vec3::Zero(), vec3::Zero(), 1, true, 0), parameterError);
    EXPECT_THROW(w.addCylinder(vec3::Zero(), vec3::UnitZ(), -1, true, 0), parameterError);
    demTriSurface bad;
    bad.points = {vec3::Zero(), vec3::UnitX()};
    bad.triangles = {{{0, 1, 2}}};
    EXPECT_THROW(w.addSurface(bad), parameterError);
}

TEST(DemWalls, PeriodicCrossingKeepsVelocityAndCrossSection)
{
    demSettings set;
    set.gravity = vec3::Zero();
    set.periodic.periodic = {{false, false, true}};
    set.periodic.lo = vec3(0, 0, 0);
    set.periodic.hi = vec3(0, 0, 0.1);
    demSystem sys(table(), set);
    sys.addParticle(1, 0, 0.01, vec3(0.003, -0.002, 0.095), vec3(0.01, 0, 1.0));
    sys.initialise(5e-5);
    for (int k = 0; k < 400; ++k) sys.step();
    const auto& P = sys.particles();
    EXPECT_GE(P.x[0][2], -0.011);       // wrapped (within a skin of the box)
    EXPECT_LT(P.x[0][2], 0.1);
    EXPECT_DOUBLE_EQ(P.v[0][2], 1.0);
    EXPECT_NEAR(P.x[0][0], 0.003 + 0.01*sys.time(), 1e-12);
    EXPECT_DOUBLE_EQ(P.x[0][1], -0.002);
}

TEST(DemWalls, ContactAcrossPeriodicBoundary)
{
    auto force = [](bool periodic)
    {
        demSettings set;
        set.gravity = vec3::Zero();
        if (periodic)
        {
            set.periodic.periodic = {{true, false, false}};
            set.periodic.lo = vec3(0, 0, 0);
            set.periodic.hi = vec3(0.1, 0, 0);
        }
        demSystem sys(table(), set);
        // 2 sits across x = 0.1 (its image is at 0.1098): overlap 1e-4
        const double x2 = periodic ? 0.0098 : 0.1098;
        sys.addParticle(1, 0, 0.01, vec3(0.0999, 0, 0), vec3(0.05, 0, 0));
        sys.addParticle(2, 0, 0.01, vec3(x2, 0.0005, 0), vec3(-0.05, 0, 0));
        sys.initialise(1e-6);
        return sys.particles().f[0];
    };
    const vec3 a = force(true), b = force(false);
    EXPECT_GT(a.norm(), 0.0);
    EXPECT_NEAR((a - b).norm(), 0.0, 1e-9*b.norm());
}
