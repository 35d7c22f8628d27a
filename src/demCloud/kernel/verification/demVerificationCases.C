/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demVerificationCases.H"
#include "demSystem.H"
#include "demVerificationSupport.H"

#include <chrono>
#include <cmath>

namespace
{
using namespace Foam::dem;
using Foam::dem::verification::result;

using namespace Foam::dem::verification::support;
using clk = Foam::dem::verification::support::clock;

demSpeciesTable makeTable(double e, double mu, bool linear)
{
    demSpeciesTable t;
    t.addSpecies(sphere("glass", e, mu, linear));
    wallMaterial w;
    w.name = "steel";
    w.youngsModulus = E0;
    w.poissonRatio = 0.3;
    w.restitution = e;
    w.friction = mu;
    if (linear) w.kn = kn0;
    t.addWallMaterial(w);
    return t;
}

double mass() { return rho0*pi*d0*d0*d0/6; }

//- Analytic contact duration of the scene's pair
double tcOf(const pairParams& p, contactModelType m, double mEff, double rEff, double v)
{
    if (m == contactModelType::linearSpringDashpot)
    {
        return linearContactDuration(p.kn, p.etaNFactor*std::sqrt(mEff), mEff);
    }
    return hertzContactDuration(p.Estar, rEff, mEff, v);
}

//- Track contact start/end from the gap (linear interpolation of crossings)
struct gapTracker
{
    double tStart = -1, tEnd = -1, gPrev = 1, tPrev = 0;
    void update(double t, double g)
    {
        if (gPrev > 0 && g <= 0 && tStart < 0)
        {
            tStart = tPrev + (t - tPrev)*gPrev/(gPrev - g);
        }
        else if (gPrev <= 0 && g > 0 && tStart >= 0 && tEnd < 0)
        {
            tEnd = tPrev + (t - tPrev)*(-gPrev)/(g - gPrev);
        }
        gPrev = g;
        tPrev = t;
    }
};

std::vector<result> impact(contactModelType m, double e, double dtFraction, bool pair)
{
    const bool lin = m == contactModelType::linearSpringDashpot;
    demSpeciesTable t = makeTable(e, 0.0, lin);
    t.build();
    const double v0 = 1.0;
    const double r = 0.5*d0;
    const double mEff = pair ? 0.5*mass() : mass();
    const double rEff = pair ? 0.5*r : r;
    const pairParams& p = pair ? t.pair(0, 0) : t.wallPair(0, 0);
    // Hertz: relative approach speed is 2 v0 for the pair
    const double vImp = pair ? 2*v0 : v0;
    const double tc = tcOf(p, m, mEff, rEff, vImp);
    const double dt = tc/dtFraction;

    demSettings set;
    set.contactModel = contactModelName(m);
    set.gravity = vec3::Zero();
    set.timeStepRatio = 1;
    demSystem sys(t, set);
    const double gap0 = 0.2*v0*dt + 1e-9;
    if (pair)
    {
        sys.addParticle(1, 0, d0, vec3(-r - gap0, 0, 0), vec3(v0, 0, 0));
        sys.addParticle(2, 0, d0, vec3(r + gap0, 0, 0), vec3(-v0, 0, 0));
    }
    else
    {
        sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
        sys.addParticle(1, 0, d0, vec3(0, 0, r + gap0), vec3(0, 0, -v0));
    }
    const auto t0 = clk::now();
    sys.initialise(dt);
    gapTracker g;
    const auto& P = sys.particles();
    auto gap = [&]()
    {
        return pair ? (P.x[1] - P.x[0]).norm() - 2*r : P.x[0][2] - r;
    };
    g.gPrev = gap();
    const long maxSteps = long(10*dtFraction) + 100;
    long n = 0;
    for (; n < maxSteps && g.tEnd < 0; ++n)
    {
        sys.step();
        g.update(sys.time(), gap());
    }
    sys.step();
    ++n;
    const double vOut = pair ? (P.v[1][0] - P.v[0][0])/(2*v0) : P.v[0][2]/v0;
    const double secs = seconds(t0);

    std::vector<result> out(2);
    out[0].name = "restitution";
    out[0].measured = vOut;
    // linear: exact e; Hertz with Tsuji damping: e is the input (approximate)
    out[0].analytic = e;
    out[0].error = rel(vOut, e);
    out[1].name = "contactDuration";
    out[1].measured = g.tEnd - g.tStart;
    out[1].analytic = tc;
    out[1].error = rel(out[1].measured, tc);
    return stamped(out, secs, n, dt);
}
} // namespace

std::vector<Foam::dem::verification::result>
Foam::dem::verification::normalImpactWall(contactModelType m, double e, double dtFraction)
{
    return impact(m, e, dtFraction, false);
}

std::vector<Foam::dem::verification::result>
Foam::dem::verification::normalImpactPair(contactModelType m, double e, double dtFraction)
{
    return impact(m, e, dtFraction, true);
}

std::vector<Foam::dem::verification::result>
Foam::dem::verification::obliqueImpactWall(double ratio, double mu, double dtFraction)
{
    demSpeciesTable t = makeTable(1.0, mu, true);
    pairOverride o;
    o.ktOverKn = 2.0/7.0;
    t.setWallOverride(0, 0, o);
    t.build();
    const double r = 0.5*d0;
    const double m = mass();
    const double tc = linearContactDuration(kn0, 0, m);
    const double dt = tc/dtFraction;
    const double vn = 1.0, vt = ratio*vn;

    demSettings set;
    set.gravity = vec3::Zero();
    set.timeStepRatio = 1;
    demSystem sys(t, set);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    const double gap0 = 0.2*vn*dt + 1e-9;
    sys.addParticle(1, 0, d0, vec3(0, 0, r + gap0), vec3(vt, 0, -vn));
    const auto t0 = clk::now();
    sys.initialise(dt);
    const auto& P = sys.particles();
    long n = 0;
    bool touched = false;
    for (; n < long(20*dtFraction) + 100; ++n)
    {
        sys.step();
        const bool inContact = P.x[0][2] < r;
        touched = touched || inContact;
        if (touched && !inContact) break;
    }
    sys.step();
    ++n;
    const double secs = seconds(t0);
    // contact point velocity v_c = v_x - r omega_y
    const double vc0 = vt;
    const double vc1 = P.v[0][0] - r*P.omega[0][1];
    const double w1 = P.omega[0][1];
    double betaAn, wAn;
    if (ratio <= 3.5*mu)
    {
        betaAn = 1;                          // v_c' = -v_c
        const double J = -2*m*vc0/3.5;       // tangential impulse
        wAn = -r*J/(0.4*m*r*r);
    }
    else
    {
        betaAn = -(1 - 7*mu*vn/vc0);
        wAn = 5*mu*vn/r;
    }
    std::vector<result> out(2);
    out[0].name = "tangentialRestitution";
    out[0].measured = -vc1/vc0;
    out[0].analytic = betaAn;
    out[0].error = std::abs(out[0].measured - betaAn);
    out[1].name = "reboundSpin";
    out[1].measured = w1;
    out[1].analytic = wAn;
    out[1].error = std::abs(w1 - wAn)/std::max(std::abs(wAn), vn/r);
    return stamped(out, secs, n, dt);
}

std::vector<Foam::dem::verification::result>
Foam::dem::verification::restingColumn(int nPart, double dtFraction)
{
    demSpeciesTable t = makeTable(0.3, 0.5, true);
    t.build();
    const double r = 0.5*d0;
    const double m = mass();
    const double g = 9.81;
    const double tc = linearContactDuration(kn0, t.pair(0, 0).etaNFactor*std::sqrt(0.5*m), 0.5*m);
    const double dt = tc/dtFraction;
    demSettings set;
    set.gravity = vec3(0, 0, -g);
    set.timeStepRatio = 1;
    demSystem sys(t, set);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    for (int k = 0; k < nPart; ++k)
    {
        sys.addParticle(particleId(k + 1), 0, d0, vec3(0, 0, r + k*2*r));
    }
    const auto t0 = clk::now();
    sys.initialise(dt);
    // settle: many contact durations (damped)
    const double T = 200*tc*nPart;
    const long n = long(T/dt);
    for (long k = 0; k < n; ++k) sys.step();
    const double secs = seconds(t0);
    const auto& P = sys.particles();
    double worst = 0, meas = 0, an = 0;
    for (int k = 0; k < nPart; ++k)
    {
        const double ovl = k == 0 ? r - P.x[0][2] : 2*r - (P.x[k][2] - P.x[k - 1][2]);
        const double exact = (nPart - k)*m*g/kn0;
        const double err = rel(ovl, exact);
        if (err >= worst)
        {
            worst = err;
            meas = ovl;
            an = exact;
        }
    }
    std::vector<result> out(1);
    out[0].name = nPart == 1 ? "restingOverlap" : "columnOverlap";
    out[0].measured = meas;
    out[0].analytic = an;
    out[0].error = worst;
    return stamped(out, secs, n, dt);
}

std::vector<Foam::dem::verification::result>
Foam::dem::verification::freeFall(double dtFraction)
{
    demSpeciesTable t = makeTable(0.5, 0.5, true);
    t.build();
    const double m = mass();
    const double tc = linearContactDuration(kn0, t.wallPair(0, 0).etaNFactor*std::sqrt(m), m);
    const double dt = tc/dtFraction;
    demSettings set;
    set.gravity = vec3(0, 0, -9.81);
    set.timeStepRatio = 1;
    demSystem sys(t, set);
    const double z0 = 1, v0 = 0.5;
    sys.addParticle(1, 0, d0, vec3(0, 0, z0), vec3(0, 0, v0));
    const auto t0 = clk::now();
    sys.initialise(dt);
    const long n = long(0.05/dt);
    for (long k = 0; k < n; ++k) sys.step();
    const double T = sys.time();
    const double zAn = z0 + v0*T - 0.5*9.81*T*T;
    std::vector<result> out(1);
    out[0].name = "freeFallPosition";
    out[0].measured = sys.particles().x[0][2];
    out[0].analytic = zAn;
    out[0].error = rel(out[0].measured, zAn);
    out[0].seconds = seconds(t0);
    out[0].steps = n;
    out[0].dt = dt;
    return out;
}

std::vector<Foam::dem::verification::result>
Foam::dem::verification::incline(double alphaDeg, double mu, double dtFraction)
{
    demSpeciesTable t = makeTable(0.3, mu, true);
    t.build();
    const double r = 0.5*d0;
    const double m = mass();
    const double g = 9.81;
    const double a = alphaDeg*pi/180;
    const double tc = linearContactDuration(kn0, t.wallPair(0, 0).etaNFactor*std::sqrt(m), m);
    const double dt = tc/dtFraction;
    demSettings set;
    set.gravity = vec3(g*std::sin(a), 0, -g*std::cos(a));   // tilted gravity
    set.timeStepRatio = 1;
    demSystem sys(t, set);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0);
    // start in normal equilibrium
    const double z0 = r - m*g*std::cos(a)/kn0;
    sys.addParticle(1, 0, d0, vec3(0, 0, z0));
    const auto t0 = clk::now();
    sys.initialise(dt);
    const double T = 0.05;
    const long n = long(T/dt);
    for (long k = 0; k < n; ++k) sys.step();
    const double secs = seconds(t0);
    const auto& P = sys.particles();
    const bool rolls = mu >= 2.0/7.0*std::tan(a);
    const double acc = rolls ? 5.0/7.0*g*std::sin(a) : g*(std::sin(a) - mu*std::cos(a));
    const double Tn = sys.time();
    std::vector<result> out(2);
    out[0].name = "inclineDistance";
    out[0].measured = P.x[0][0];
    out[0].analytic = 0.5*acc*Tn*Tn;
    out[0].error = rel(out[0].measured, out[0].analytic);
    // slip velocity at the contact point relative to the particle speed
    const double slip = P.v[0][0] - r*P.omega[0][1];
    out[1].name = "slipVelocity";
    out[1].measured = slip;
    out[1].analytic = rolls ? 0 : (acc - 2.5*mu*g*std::cos(a))*Tn;
    out[1].error = std::abs(slip - out[1].analytic)/std::max(std::abs(acc*Tn), 1e-300);
    return stamped(out, secs, n, dt);
}

std::vector<Foam::dem::verification::result>
Foam::dem::verification::elasticGasEnergy(contactModelType mdl, double dtFraction, int nSide)
{
    const bool lin = mdl == contactModelType::linearSpringDashpot;
    demSpeciesTable t = makeTable(1.0, 0.0, lin);
    t.build();
    const double m = mass();
    const double r = 0.5*d0;
    const double tc = tcOf(t.pair(0, 0), mdl, 0.5*m, 0.5*r, 2.0);
    const double dt = tc/dtFraction;
    demSettings set;
    set.contactModel = contactModelName(mdl);
    set.gravity = vec3::Zero();
    set.timeStepRatio = 1;
    demSystem sys(t, set);
    const double L = nSide*2.5*d0;
    for (int k = 0; k < 3; ++k)
    {
        vec3 nrm = vec3::Zero();
        nrm[k] = 1;
        sys.walls().addPlane(vec3::Zero(), nrm, 0);
        sys.walls().addPlane(L*nrm, -nrm, 0);
    }
    std::uint64_t seed = 12345;
    auto rnd = [&]()
    {
        seed = seed*6364136223846793005ull + 1442695040888963407ull;
        return double(seed >> 11)/double(1ull << 53) - 0.5;
    };
    particleId id = 1;
    for (int i = 0; i < nSide; ++i)
        for (int j = 0; j < nSide; ++j)
            for (int k = 0; k < nSide; ++k)
            {
                const vec3 x = vec3(i + 0.5, j + 0.5, k + 0.5)*2.5*d0;
                sys.addParticle(id++, 0, d0, x, vec3(rnd(), rnd(), rnd()), vec3(rnd(), rnd(), rnd())*100);
            }
    const auto t0 = clk::now();
    sys.initialise(dt);
    const double E0 = sys.kineticEnergy();
    const long n = long(0.2/dt);
    for (long k = 0; k < n; ++k) sys.step();
    // let open contacts finish: measure only when no contact is active
    long extra = 0;
    while ((sys.nContacts() > 0 || sys.nWallContacts() > 0) && extra < 100000)
    {
        sys.step();
        ++extra;
    }
    std::vector<result> out(1);
    out[0].name = "energyDrift";
    out[0].measured = sys.kineticEnergy();
    out[0].analytic = E0;
    out[0].error = rel(out[0].measured, E0);
    out[0].seconds = seconds(t0);
    out[0].steps = n + extra;
    out[0].dt = dt;
    return out;
}
