/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demContactLawCases.H"
#include "demSystem.H"
#include "demVerificationSupport.H"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace
{
using namespace Foam::dem;
using Foam::dem::verification::result;

using namespace Foam::dem::verification::support;
using clk = Foam::dem::verification::support::clock;
const double g0 = 9.81;

double mass(double d = d0) { return rho0*pi*d*d*d/6; }

result named(const char* name, double measured, double analytic, double error)
{
    result r;
    r.name = name;
    r.measured = measured;
    r.analytic = analytic;
    r.error = error;
    return r;
}

// Friction of a sliding contact over its steps: impulses, and the sign of F_t
// against the slip of the contact points
struct frictionTally
{
    double JnPos = 0, Jt = 0, worst = -1;
    long wrong = 0;

    void add(const contactRecord& c, const vec3& slip, double dt)
    {
        JnPos += std::max(c.Fn, 0.0)*dt;
        Jt += c.Ft.norm()*dt;
        const vec3 vs = slip - slip.dot(c.normal)*c.normal;
        if (vs.norm() > 1e-9 && c.Ft.norm() > 0)
        {
            const double cosA = c.Ft.dot(vs)/(c.Ft.norm()*vs.norm());
            worst = std::max(worst, cosA);
            if (cosA > 1e-12) ++wrong;
        }
    }
    result overRepulsive(double mu) const
    {
        return named("frictionOverRepulsiveImpulse", Jt/JnPos, mu, rel(Jt/JnPos, mu));
    }
    result worstCos() const
    {
        return named("worstCosFrictionSlip", worst, -1, std::abs(worst + 1));
    }
    result wrongSteps() const
    {
        return named("wrongSignSteps", double(wrong), 0, double(wrong));
    }
};

// One species and a rigid wall of the same e, mu, muR
demSpeciesTable sceneTable
(
    contactModelType m, double e, double mu, double muR, const contactOptions& o
)
{
    demSpeciesTable t;
    t.setContactOptions(o);
    speciesParams s = sphere("sphere", e, mu, m == contactModelType::linearSpringDashpot);
    s.rollingFriction = muR;
    t.addSpecies(s);
    wallMaterial w;
    w.name = "rigidPlane";
    w.rigid = true;
    w.restitution = e;
    w.friction = mu;
    w.rollingFriction = muR;
    t.addWallMaterial(w);
    t.build();
    return t;
}

// contact duration of the sphere-plane pair at impact speed v
double tcWall(const demSpeciesTable& t, contactModelType m, double v)
{
    const pairParams& p = t.wallPair(0, 0);
    if (m == contactModelType::linearSpringDashpot)
    {
        const double tc = linearContactDuration(p.kn, p.etaNFactor*std::sqrt(mass()), mass());
        return tc > 0 ? tc : pi*std::sqrt(mass()/p.kn);
    }
    return hertzContactDuration(p.Estar, 0.5*d0, mass(), v);
}

demSettings sceneSettings(contactModelType m, const vec3& g)
{
    demSettings set;
    set.contactModel = contactModelName(m);
    set.gravity = g;
    set.timeStepRatio = 1;
    return set;
}

// Velocity of the normal impact's rebound over the impact speed
double reboundRatio(contactModelType m, double e, double dt, const contactOptions& o, long& steps)
{
    const demSpeciesTable t = sceneTable(m, e, 0, 0, o);
    demSystem sys(t, sceneSettings(m, vec3::Zero()));
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    const double r = 0.5*d0, v0 = 1.0;
    sys.addParticle(1, 0, d0, vec3(0, 0, r + 0.2*v0*dt + 1e-9), vec3(0, 0, -v0));
    sys.initialise(dt);
    const auto& P = sys.particles();
    steps = 0;
    // until the sphere has left the plane and is moving away
    while (!(P.x[0][2] > r + 1e-9 && P.v[0][2] > 0) && steps < 10000000)
    {
        sys.step();
        ++steps;
    }
    return P.v[0][2]/v0;
}
} // namespace


std::vector<result> Foam::dem::verification::slidingImpact
(
    contactModelType m, double e, double mu, double spin, bool clip, double dtFraction
)
{
    contactOptions o;
    o.clipNormalForce = clip;
    const demSpeciesTable t = sceneTable(m, e, mu, 0, o);
    const double r = 0.5*d0, vn = 1.0, vt = 4.0;
    const double dt = tcWall(t, m, vn)/dtFraction;
    demSystem sys(t, sceneSettings(m, vec3::Zero()));
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    // moving along +x with back-spin about -y: the contact point slides faster
    sys.addParticle(1, 0, d0, vec3(0, 0, r + 0.2*vn*dt + 1e-9), vec3(vt, 0, -vn),
        vec3(0, -spin*vn/r, 0));
    const auto t0 = clk::now();
    sys.initialise(dt);
    sys.setContactRecording(true);
    const auto& P = sys.particles();
    const double m0 = mass();
    const vec3 v0 = P.v[0];
    frictionTally f;
    long steps = 0;
    bool touched = false;
    while (steps < 10000000)
    {
        sys.step();
        ++steps;
        for (const contactRecord& c : sys.contactRecords())
        {
            touched = true;
            // slip of the contact point at the end of the step
            f.add(c, P.v[0] - r*P.omega[0].cross(c.normal), dt);
        }
        if (touched && sys.contactRecords().empty() && P.v[0][2] > 0) break;
    }
    const double secs = seconds(t0);
    const double JnNet = m0*(P.v[0][2] - v0[2]);
    const double JtNet = m0*(v0[0] - P.v[0][0]);
    const std::vector<result> out
    {
        f.overRepulsive(mu),
        named("frictionOverNetImpulse", JtNet/JnNet, mu, rel(JtNet/JnNet, mu)),
        f.worstCos(),
        f.wrongSteps()
    };
    return stamped(out, secs, steps, dt);
}


std::vector<result> Foam::dem::verification::unequalSpheresImpact
(
    contactModelType m, double e, double mu, double dtFraction
)
{
    const contactOptions o;
    const demSpeciesTable t = sceneTable(m, e, mu, 0, o);
    const double d1 = d0, d2 = 0.5*d0, r1 = 0.5*d1, r2 = 0.5*d2;
    const double m1 = mass(d1), m2 = mass(d2), mEff = m1*m2/(m1 + m2);
    const double vn = 1.0, vt = 3.0;
    const pairParams& p = t.pair(0, 0);
    const double tc = m == contactModelType::linearSpringDashpot
        ? linearContactDuration(p.kn, p.etaNFactor*std::sqrt(mEff), mEff)
        : hertzContactDuration(p.Estar, r1*r2/(r1 + r2), mEff, vn);
    const double dt = tc/dtFraction;
    demSystem sys(t, sceneSettings(m, vec3::Zero()));
    const double gap = 0.2*vn*dt + 1e-9;
    // sphere 2 approaches along -x and slides along +y, spinning about z
    sys.addParticle(1, 0, d1, vec3::Zero());
    sys.addParticle(2, 0, d2, vec3(r1 + r2 + gap, 0, 0), vec3(-vn, vt, 0), vec3(0, 0, 40));
    const auto t0 = clk::now();
    sys.initialise(dt);
    sys.setContactRecording(true);
    const auto& P = sys.particles();
    auto momentum = [&]()
    {
        vec3 p0 = vec3::Zero(), L = vec3::Zero();
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            p0 += P.mass[i]*P.v[i];
            L += P.mass[i]*P.x[i].cross(P.v[i]) + P.inertia[i]*P.omega[i];
        }
        return std::make_pair(p0, L);
    };
    const auto before = momentum();
    frictionTally f;
    long steps = 0;
    bool touched = false;
    while (steps < 10000000)
    {
        sys.step();
        ++steps;
        for (const contactRecord& c : sys.contactRecords())
        {
            touched = true;
            // slip of a's contact point relative to b's (a: the lower id, sphere 1)
            const std::size_t a = P.id[0] == c.a ? 0 : 1, b = 1 - a;
            f.add(c, P.v[a] - P.v[b] - (P.radius[a]*P.omega[a] + P.radius[b]*P.omega[b]).cross(c.normal), dt);
        }
        if (touched && sys.contactRecords().empty()) break;
    }
    const double secs = seconds(t0);
    const auto after = momentum();
    const double pScale = m2*std::hypot(vn, vt);
    const double dp = (after.first - before.first).norm()/pScale;
    const double dL = (after.second - before.second).norm()/(pScale*(r1 + r2));
    const std::vector<result> out
    {
        f.overRepulsive(mu), f.worstCos(), f.wrongSteps(),
        named("linearMomentumError", dp, 0, dp),
        named("angularMomentumError", dL, 0, dL)
    };
    return stamped(out, secs, steps, dt);
}


std::vector<result> Foam::dem::verification::dampedRestitution
(
    contactModelType m, double e, double dtFraction, bool clip
)
{
    contactOptions o;
    o.clipNormalForce = clip;
    const demSpeciesTable t = sceneTable(m, e, 0, 0, o);
    const double tc = tcWall(t, m, 1.0);
    long steps = 0, refSteps = 0;
    const double ref = reboundRatio(m, e, tc/4000, o, refSteps);
    const auto t0 = clk::now();
    const double measured = reboundRatio(m, e, tc/dtFraction, o, steps);
    const double secs = seconds(t0);
    std::vector<result> out(2);
    out[0].name = "restitutionVsConverged";
    out[0].measured = measured;
    out[0].analytic = ref;
    out[0].error = rel(measured, ref);
    out[1].name = "convergedVsInput";
    out[1].measured = ref;
    out[1].analytic = e;
    out[1].error = rel(ref, e);
    return stamped(out, secs, steps, tc/dtFraction);
}


std::vector<result> Foam::dem::verification::rollingToRest
(
    rollingModelType rm, double muR, double dtFraction
)
{
    contactOptions o;
    o.rolling = rm;
    const auto lin = contactModelType::linearSpringDashpot;
    const demSpeciesTable t = sceneTable(lin, 0.5, 0.5, muR, o);
    const double r = 0.5*d0, v0 = 0.1;
    const double dt = tcWall(t, lin, 1.0)/dtFraction;
    demSystem sys(t, sceneSettings(lin, vec3(0, 0, -g0)));
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    // resting overlap m g/kn: no bounce at the start
    const double z0 = r - mass()*g0/t.wallPair(0, 0).kn;
    sys.addParticle(1, 0, d0, vec3(0, 0, z0), vec3(v0, 0, 0), vec3(0, v0/r, 0));
    const auto t0 = clk::now();
    sys.initialise(dt);
    const double a = 5.0/7.0*muR*g0;
    const double T = v0/a;
    const auto& P = sys.particles();
    double tStop = -1;
    long steps = 0;
    const long n = long(std::ceil(1.5*T/dt));
    for (; steps < n; ++steps)
    {
        sys.step();
        if (tStop < 0 && P.v[0][0] < 1e-3*v0) tStop = sys.time();
    }
    const double secs = seconds(t0);
    std::vector<result> out(2);
    out[0].name = "distanceToRest";
    out[0].measured = P.x[0][0];
    out[0].analytic = v0*v0/(2*a);
    out[0].error = rel(out[0].measured, out[0].analytic);
    out[1].name = "timeToRest";
    out[1].measured = tStop;
    out[1].analytic = T*(1 - 1e-3);   // the time at which v falls below 1e-3 v0
    out[1].error = rel(tStop, out[1].analytic);
    return stamped(out, secs, steps, dt);
}


std::vector<result> Foam::dem::verification::rollingIncline
(
    rollingModelType rm, double alphaDeg, double muR, double dtFraction
)
{
    contactOptions o;
    o.rolling = rm;
    const auto lin = contactModelType::linearSpringDashpot;
    const demSpeciesTable t = sceneTable(lin, 0.5, 0.5, muR, o);
    const double r = 0.5*d0;
    const double al = alphaDeg*pi/180;
    const double dt = tcWall(t, lin, 1.0)/dtFraction;
    // the incline as tilted gravity on the plane z = 0 (downhill: +x)
    demSystem sys(t, sceneSettings(lin, vec3(g0*std::sin(al), 0, -g0*std::cos(al))));
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    const double z0 = r - mass()*g0*std::cos(al)/t.wallPair(0, 0).kn;
    sys.addParticle(1, 0, d0, vec3(0, 0, z0));
    const auto t0 = clk::now();
    sys.initialise(dt);
    const double T = 0.2;
    const long n = long(std::round(T/dt));
    for (long k = 0; k < n; ++k) sys.step();
    const double secs = seconds(t0);
    const double x = sys.particles().x[0][0];
    std::vector<result> out(1);
    if (std::tan(al) > muR)
    {
        const double a = 5.0/7.0*g0*(std::sin(al) - muR*std::cos(al));
        out[0].name = "inclineDistance";
        out[0].measured = x;
        out[0].analytic = 0.5*a*T*T;
        out[0].error = rel(x, out[0].analytic);
    }
    else
    {
        out[0].name = "staticDisplacementOverD";
        out[0].measured = std::abs(x)/d0;
        out[0].analytic = 0;
        out[0].error = out[0].measured;
    }
    return stamped(out, secs, n, dt);
}


std::vector<result> Foam::dem::verification::heapAngle(double muR)
{
    contactOptions o;
    o.rolling = rollingModelType::epsd;
    demSpeciesTable t;
    t.setContactOptions(o);
    speciesParams s;
    s.name = "grain";
    s.diameter = 2e-3;
    s.diameterMin = 1.8e-3;
    s.diameterMax = 2.2e-3;
    s.density = rho0;
    s.youngsModulus = 1e7;
    s.poissonRatio = 0.3;
    s.restitution = 0.5;
    s.friction = 0.5;
    s.rollingFriction = muR;
    s.kn = 2e3;
    t.addSpecies(s);
    wallMaterial w;
    w.name = "floor";
    w.rigid = true;
    w.restitution = 0.5;
    w.friction = 0.5;
    w.rollingFriction = muR;
    w.kn = 2e3;
    t.addWallMaterial(w);
    demSettings set;
    set.gravity = vec3(0, 0, -g0);
    set.autoSubStep = true;
    demSystem sys(t, set);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    const double Rc = 6e-3;
    const int cyl = sys.walls().addCylinder(vec3::Zero(), vec3::UnitZ(), Rc, true, 0);
    // a loose column: rings of spheres, layer over layer
    std::uint64_t seed = 12345;
    auto rnd = [&]() { seed ^= seed << 13; seed ^= seed >> 7; seed ^= seed << 17; return double(seed >> 11)/double(1ull << 53); };
    int id = 0;
    for (int layer = 0; id < 400; ++layer)
    {
        const double z = 1.2e-3 + 2.3e-3*layer;
        const double phase = 0.5*layer;
        const double radii[] = {0, 2.3e-3, 4.6e-3};
        const int counts[] = {1, 6, 12};
        for (int ring = 0; ring < 3 && id < 400; ++ring)
        {
            for (int q = 0; q < counts[ring] && id < 400; ++q)
            {
                const double a = phase + 2*pi*q/counts[ring];
                const double d = 1.8e-3 + 0.4e-3*rnd();
                sys.addParticle(id++, 0, d,
                    vec3(radii[ring]*std::cos(a), radii[ring]*std::sin(a), z));
            }
        }
    }
    const auto t0 = clk::now();
    sys.initialise(2e-5);
    const double dt = 2e-5;
    long steps = 0;
    for (; steps < long(0.5/dt); ++steps) sys.step();        // settle in the tube
    sys.walls().cylinders[cyl].radius = 10;                   // lift the tube
    sys.markModified();
    for (long k = 0; k < long(1.0/dt); ++k, ++steps) sys.step();
    const double secs = seconds(t0);
    // the heap as a cone: height over the radius holding 95 % of the spheres
    const auto& P = sys.particles();
    std::vector<double> rho;
    double H = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        rho.push_back(std::hypot(P.x[i][0], P.x[i][1]));
        H = std::max(H, P.x[i][2] + P.radius[i]);
    }
    std::sort(rho.begin(), rho.end());
    const double R95 = rho[std::size_t(0.95*double(rho.size()))];
    std::vector<result> out(1);
    out[0].name = "angleOfRepose";
    out[0].measured = std::atan(H/R95)*180/pi;
    out[0].analytic = 0;
    out[0].error = 0;
    return stamped(out, secs, steps, dt);
}
