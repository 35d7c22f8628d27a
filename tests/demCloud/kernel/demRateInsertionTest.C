/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Rate-based insertion (demRateInsertion, no mesh): the count follows the
    rate at any event times, no overlaps with particles, walls or each
    other, failures counted, bitwise determinism (also across different
    event splits), species fractions, the cylinder region, the body force of
    a new particle, bad input.
\*---------------------------------------------------------------------------*/
#include "demTestScenes.H"
#include "demRateInsertion.H"
#include "demErrors.H"

#include <gtest/gtest.h>
#include <cmath>
#include <map>

using namespace demTest;

namespace
{

demSpeciesTable twoSpecies()
{
    demSpeciesTable t;
    speciesParams a = glass(0.004);
    a.name = "small";
    speciesParams b = glass(0.006);
    b.name = "large";
    b.density = 1200;
    t.addSpecies(a);
    t.addSpecies(b);
    t.addWallMaterial(steel());
    return t;
}

rateInsertionSettings boxSettings()
{
    rateInsertionSettings s;
    s.region.type = insertionRegion::shape::box;
    s.region.lo = vec3(0, 0, 0);
    s.region.hi = vec3(0.05, 0.05, 0.05);
    s.species = {0, 1};
    s.fractions = {0.5, 0.5};
    s.rate = 1000;
    s.start = 0.1;
    s.end = 0.5;
    s.seed = 7;
    s.maxAttempts = 20;
    s.idBase = 1000;
    return s;
}

demSettings gravitySettings()
{
    demSettings s;
    s.gravity = vec3(0, 0, -9.81);
    s.autoSubStep = true;
    return s;
}

//- Every pair of particles and every particle against the planes
void expectNoOverlap(const demSystem& s, double tol = 0)
{
    const demParticles& P = s.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        for (std::size_t j = i + 1; j < P.size(); ++j)
        {
            const double gap = (P.x[i] - P.x[j]).norm() - P.radius[i] - P.radius[j];
            ASSERT_GE(gap, -tol) << "particles " << P.id[i] << " and " << P.id[j];
        }
        vec3 n;
        for (const demPlaneWall& w : s.walls().planes)
        {
            ASSERT_GE(w.distance(P.x[i], n) - P.radius[i], -tol) << "particle " << P.id[i];
        }
    }
}

//- Particles by id: (species, diameter, position)
std::map<particleId, std::tuple<int, double, vec3>> byId(const demSystem& s)
{
    std::map<particleId, std::tuple<int, double, vec3>> m;
    const demParticles& P = s.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        m[P.id[i]] = std::make_tuple(P.species[i], 2*P.radius[i], P.x[i]);
    }
    return m;
}

} // namespace


TEST(DemRateInsertion, CountFollowsTheRateAtAnyEventTimes)
{
    const demSpeciesTable table = twoSpecies();
    demRateInsertion ins(boxSettings(), table);
    EXPECT_EQ(ins.dueBy(0.0), 0);
    EXPECT_EQ(ins.dueBy(0.1), 0);
    EXPECT_EQ(ins.dueBy(0.1005), 0);
    EXPECT_EQ(ins.dueBy(0.101), 1);
    EXPECT_EQ(ins.dueBy(0.3), 200);        // 1000*(0.3 - 0.1), round-off kept
    EXPECT_EQ(ins.dueBy(0.30000000000000004), 200);
    EXPECT_EQ(ins.dueBy(0.3 - 1e-15), 200);
    EXPECT_EQ(ins.dueBy(0.5), 400);
    EXPECT_EQ(ins.dueBy(7.0), 400);        // nothing after 'end'

    // a sparse box: no placement fails
    rateInsertionSettings set = boxSettings();
    set.region.hi = vec3(0.1, 0.1, 0.1);
    demRateInsertion ins2(set, table);
    demSystem s(table, gravitySettings());
    double t = 0.09;
    long last = 0;
    // irregular event times: the count after each is floor(rate (t - start))
    for (int e = 0; t < 0.55; ++e)
    {
        t += 0.0007 + 0.0031*((e*7919) % 13)/13.0;
        const auto r = ins2.insertDue(s, t);
        const long due = ins2.dueBy(t);
        ASSERT_EQ(r.requested, due - last);
        ASSERT_EQ(r.failed, 0);
        ASSERT_EQ(long(s.particles().size()), due);
        ASSERT_EQ(ins2.processed(), due);
        ASSERT_EQ(ins2.inserted(), due);
        if (t >= 0.1)
        {
            ASSERT_LE(std::abs(double(due) - 1000*(std::min(t, 0.5) - 0.1)), 1.0);
        }
        last = due;
    }
    EXPECT_EQ(long(s.particles().size()), 400);
    // unique ids from idBase on
    std::map<particleId, int> ids;
    for (particleId id : s.particles().id) ++ids[id];
    EXPECT_EQ(ids.size(), 400u);
    EXPECT_EQ(ids.begin()->first, makeParticleId(0, 1000));
    EXPECT_EQ(ids.rbegin()->first, makeParticleId(0, 1399));
    expectNoOverlap(s);
}


TEST(DemRateInsertion, NoOverlapWithParticlesWallsOrEachOtherAndFailuresCounted)
{
    const demSpeciesTable table = twoSpecies();
    rateInsertionSettings set = boxSettings();
    // a small box, many particles: it fills up and placements fail
    set.region.hi = vec3(0.03, 0.03, 0.03);
    set.rate = 20000;
    set.start = 0;
    set.end = 0.1;
    set.maxAttempts = 10;
    demSystem fresh(table, gravitySettings());
    // walls through the region: the floor at z = 0.01 and a side wall
    fresh.walls().addPlane(vec3(0, 0, 0.01), vec3(0, 0, 1), 0);
    fresh.walls().addPlane(vec3(0.025, 0, 0), vec3(-1, 0, 0), 0);
    // a cylinder (particles inside) whose surface crosses the region
    fresh.walls().addCylinder(vec3(0, 0, 0), vec3(0, 0, 1), 0.028, true, 0);
    // particles already there (ids below idBase)
    const std::vector<vec3> initial
    {
        vec3(0.005, 0.005, 0.015), vec3(0.015, 0.005, 0.015), vec3(0.005, 0.015, 0.015),
        vec3(0.015, 0.015, 0.02), vec3(0.01, 0.01, 0.025)
    };
    for (std::size_t i = 0; i < initial.size(); ++i)
    {
        fresh.addParticle(makeParticleId(0, i), 1, 0.006, initial[i]);
    }
    demRateInsertion ins(set, table);
    long requested = 0, inserted = 0, failed = 0;
    for (double t = 0.01; t < 0.1001; t += 0.01)
    {
        const auto r = ins.insertDue(fresh, t);
        requested += r.requested;
        inserted += r.inserted;
        failed += r.failed;
        ASSERT_EQ(r.requested, r.inserted + r.failed);
    }
    EXPECT_EQ(requested, 2000);
    EXPECT_GT(failed, 0);                 // the box is full
    EXPECT_GT(inserted, 50);
    EXPECT_EQ(ins.inserted(), inserted);
    EXPECT_EQ(ins.failed(), failed);
    EXPECT_EQ(long(fresh.particles().size()), 5 + inserted);
    expectNoOverlap(fresh);
    // the cylinder (inside, radius 0.028)
    const demParticles& P = fresh.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const double rho = std::hypot(P.x[i][0], P.x[i][1]);
        EXPECT_LE(rho + P.radius[i], 0.028);
        EXPECT_GE(P.x[i][2] - P.radius[i], 0.01);
    }
}


TEST(DemRateInsertion, BitwiseDeterministicAndIndependentOfTheEventSplit)
{
    const demSpeciesTable table = twoSpecies();
    rateInsertionSettings set = boxSettings();
    set.rate = 5000;       // dense enough that candidates meet each other
    auto run = [&](const std::vector<double>& times)
    {
        demSystem s(table, gravitySettings());
        demRateInsertion ins(set, table);
        for (double t : times) ins.insertDue(s, t);
        EXPECT_EQ(ins.processed(), ins.dueBy(times.back()));
        return byId(s);
    };
    std::vector<double> many;
    for (double t = 0.1; t < 0.3; t += 0.0013) many.push_back(t);
    many.push_back(0.3);
    const auto a = run({0.3});
    const auto b = run({0.3});
    const auto c = run(many);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(a.size(), 500u);
    // identical bits, and the same with other event times (the particles
    // did not move in between)
    EXPECT_TRUE(a == b);
    EXPECT_TRUE(a == c);

    // another seed: other positions
    set.seed = 8;
    const auto d = run({0.3});
    EXPECT_FALSE(a == d);
}


TEST(DemRateInsertion, MarkingTheFirstAttemptsFirstGivesTheSameChoice)
{
    // what a parallel event does: mark the first attempts, choose, mark the
    // rest from where the choice stopped, choose again
    const demSpeciesTable table = twoSpecies();
    rateInsertionSettings set = boxSettings();
    set.region.hi = vec3(0.03, 0.03, 0.03);
    set.rate = 5000;
    set.maxAttempts = 8;
    demRateInsertion ins(set, table);
    demSystem s(table, gravitySettings());
    s.walls().addPlane(vec3(0, 0, 0.004), vec3(0, 0, 1), 0);
    const std::vector<insertionCandidate> c = ins.candidates(0, 300);
    std::vector<unsigned char> all;
    demRateInsertion::markBlocked(s, c, all);
    long failedAll = 0;
    std::size_t stop = 0;
    const auto reference = demRateInsertion::choose(c, all, s.settings().periodic, failedAll, stop);
    EXPECT_EQ(stop, c.size());
    EXPECT_GT(failedAll, 0);

    std::vector<unsigned char> lazy(c.size(), demRateInsertion::unknown);
    for (std::size_t n = 0; n < c.size(); ++n)
    {
        if (c[n].attempt == 0) lazy[n] = all[n];
    }
    long failed = 0;
    auto partial = demRateInsertion::choose(c, lazy, s.settings().periodic, failed, stop);
    ASSERT_LT(stop, c.size());
    EXPECT_LT(partial.size(), reference.size());
    for (std::size_t n = 0; n < partial.size(); ++n) EXPECT_EQ(partial[n], reference[n]);
    for (std::size_t n = stop; n < c.size(); ++n) lazy[n] = all[n];
    const auto chosen = demRateInsertion::choose(c, lazy, s.settings().periodic, failed, stop);
    EXPECT_EQ(stop, c.size());
    EXPECT_EQ(chosen, reference);
    EXPECT_EQ(failed, failedAll);
}


TEST(DemRateInsertion, SpeciesFollowTheirNumberFractions)
{
    const demSpeciesTable table = twoSpecies();
    rateInsertionSettings set = boxSettings();
    set.fractions = {3, 7};     // normalised: 0.3, 0.7
    demRateInsertion ins(set, table);
    int nSmall = 0;
    for (long k = 0; k < 1000; ++k)
    {
        nSmall += ins.speciesOf(k) == 0;
        // within two particles of the share at every count
        ASSERT_LE(std::abs(nSmall - 0.3*(k + 1)), 2.0) << "after " << k + 1;
    }
    EXPECT_EQ(ins.diameterOf(0), ins.speciesOf(0) == 0 ? 0.004 : 0.006);
}


TEST(DemRateInsertion, CylinderRegionAndTheBodyForceOfNewParticles)
{
    const demSpeciesTable table = twoSpecies();
    rateInsertionSettings set = boxSettings();
    set.region.type = insertionRegion::shape::cylinder;
    set.region.p1 = vec3(0.01, 0.02, 0.0);
    set.region.p2 = vec3(0.01, 0.06, 0.06);
    set.region.radius = 0.03;
    set.velocity = vec3(0.1, 0, -0.5);
    demSystem s(table, gravitySettings());
    demRateInsertion ins(set, table);
    ins.insertDue(s, 0.25);
    const demParticles& P = s.particles();
    ASSERT_EQ(long(P.size()), 150);
    const vec3 a = (set.region.p2 - set.region.p1).normalized();
    const double L = (set.region.p2 - set.region.p1).norm();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const vec3 d = P.x[i] - set.region.p1;
        const double z = d.dot(a);
        EXPECT_GE(z, P.radius[i] - 1e-15);
        EXPECT_LE(z, L - P.radius[i] + 1e-15);
        EXPECT_LE((d - z*a).norm(), set.region.radius - P.radius[i] + 1e-15);
        EXPECT_EQ(P.v[i], set.velocity);
        // the first half kick sees gravity
        EXPECT_EQ(P.f[i], vec3(P.mass[i]*s.settings().gravity));
    }
    expectNoOverlap(s);

    // and the particle then falls freely: v = v0 + g t after n steps
    s.initialise(1e-5);
    for (int n = 0; n < 100; ++n) s.step();
    bool alone = false;
    for (std::size_t i = 0; i < P.size() && !alone; ++i)
    {
        // a particle without contacts
        bool touches = false;
        for (std::size_t j = 0; j < P.size() && !touches; ++j)
        {
            touches = j != i && (P.x[i] - P.x[j]).norm() < P.radius[i] + P.radius[j] + 1e-3;
        }
        if (touches) continue;
        alone = true;
        const vec3 expected = set.velocity + 1e-3*s.settings().gravity;
        EXPECT_NEAR((P.v[i] - expected).norm(), 0, 1e-12);
    }
    EXPECT_TRUE(alone);
}


TEST(DemRateInsertion, BadInputIsRefusedWithKeywordAndRange)
{
    const demSpeciesTable table = twoSpecies();
    auto refused = [&](rateInsertionSettings s, const std::string& keyword)
    {
        try
        {
            demRateInsertion ins(s, table);
        }
        catch (const parameterError& e)
        {
            EXPECT_EQ(e.keyword(), keyword) << e.what();
            EXPECT_FALSE(e.allowed().empty());
            return true;
        }
        return false;
    };
    rateInsertionSettings s = boxSettings();
    s.rate = -1;
    EXPECT_TRUE(refused(s, "rate"));
    s = boxSettings();
    s.rate = 0;
    EXPECT_TRUE(refused(s, "rate"));
    s = boxSettings();
    s.end = s.start;
    EXPECT_TRUE(refused(s, "end"));
    s = boxSettings();
    s.species = {0, 5};
    EXPECT_TRUE(refused(s, "species"));
    s = boxSettings();
    s.fractions = {0.5, -0.5};
    EXPECT_TRUE(refused(s, "large"));
    s = boxSettings();
    s.maxAttempts = 0;
    EXPECT_TRUE(refused(s, "maxAttempts"));
    s = boxSettings();
    s.region.hi = vec3(0.05, 0.005, 0.05);     // thinner than the large ones
    EXPECT_TRUE(refused(s, "region"));
    s = boxSettings();
    s.region.hi = vec3(0.05, -0.01, 0.05);
    EXPECT_TRUE(refused(s, "max"));
    s = boxSettings();
    s.region.type = insertionRegion::shape::cylinder;
    s.region.p1 = s.region.p2 = vec3(0, 0, 0);
    s.region.radius = 0.1;
    EXPECT_TRUE(refused(s, "p2"));
}
