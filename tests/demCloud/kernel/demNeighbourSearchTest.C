/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Linked-cell search against brute force (4:1 sizes, periodic), pair order,
    determinism (storage order, skin, ghost partners), history surviving
    rebuilds and reordering.
\*---------------------------------------------------------------------------*/
#include "demTestScenes.H"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

using namespace demTest;

namespace
{
demParticles randomCloud(std::size_t n, double L, rng& r)
{
    demParticles p;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double rad = r() < 0.3 ? 0.004 : 0.001;     // 4:1 size ratio
        p.add(1000 + (i*7919) % 100003, 0, rad, 1000, vec3(r()*L, r()*L, r()*L));
    }
    return p;
}

std::set<std::pair<particleId, particleId>> brute
(
    const demParticles& p, double skin, const demPeriodicBox& box
)
{
    std::set<std::pair<particleId, particleId>> s;
    const vec3 L = box.length();
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
        {
            vec3 d = p.x[i] - p.x[j];
            for (int k = 0; k < 3; ++k)
            {
                if (box.periodic[k]) d[k] -= L[k]*std::round(d[k]/L[k]);
            }
            const double R = p.radius[i] + p.radius[j] + skin;
            if (d.squaredNorm() < R*R)
            {
                s.insert({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])});
            }
        }
    return s;
}

void compare(bool periodic)
{
    rng r;
    demParticles p = randomCloud(1500, 0.08, r);
    demPeriodicBox box;
    if (periodic)
    {
        box.periodic = {{true, false, true}};
        box.lo = vec3::Zero();
        box.hi = vec3(0.08, 0.08, 0.08);
    }
    const double skin = 0.0005;
    demNeighbourSearch s;
    std::vector<demPairSlot> pairs;
    s.build(p, skin, box, pairs);
    std::set<std::pair<particleId, particleId>> got;
    for (const auto& sl : pairs)
    {
        const std::pair<particleId, particleId> k(p.id[sl.a], p.id[sl.b]);
        EXPECT_LT(k.first, k.second);     // a is the lower stable id
        got.insert(k);
    }
    EXPECT_EQ(got.size(), pairs.size());
    EXPECT_EQ(got, brute(p, skin, box));
}

//- A dense, sheared granular scene; returns the final state keyed by id
std::map<particleId, std::array<double, 9>> runScene
(
    const std::vector<std::size_t>& insertOrder, double skin,
    int nSteps, bool reorderMidway, int reorderInterval = 0, bool deterministic = true,
    std::map<std::pair<particleId, particleId>, vec3>* springs = nullptr,
    long* rebuilds = nullptr,
    std::size_t prefetchFrom = demSettings().prefetchMinParticles,
    int orderKeysEvery = 0
)
{
    demSpeciesTable t;
    speciesParams big = glass(0.004), small = glass(0.001);
    small.name = "small";
    t.addSpecies(big);
    t.addSpecies(small);
    t.addWallMaterial(steel());
    const double a0 = 0.00399;
    demSettings set;
    set.skin = skin;
    set.reorderInterval = reorderInterval;
    set.deterministicSum = deterministic;
    set.prefetchMinParticles = prefetchFrom;
    set.spatialSumOrder = orderKeysEvery > 0;
    set.periodic.periodic = {{true, false, false}};
    set.periodic.lo = vec3::Zero();
    set.periodic.hi = vec3(6*a0, 1, 1);
    demSystem sys(t, set);
    demWallMotion belt;
    belt.U = vec3(0.3, 0, 0);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0, belt);
    rng r;
    std::vector<std::array<double, 7>> pts;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k)
            {
                const bool isBig = (i + j + k) % 3 != 0;
                pts.push_back({{a0*i + 0.002, a0*j, 0.0021 + a0*k, isBig ? 0.0 : 1.0,
                    r() - 0.5, r() - 0.5, r() - 0.5}});
            }
    for (const std::size_t q : insertOrder)
    {
        const auto& a = pts[q % pts.size()];
        sys.addParticle(particleId(q + 1), int(a[3]), a[3] > 0 ? 0.001 : 0.004,
            vec3(a[0], a[1], a[2]), vec3(a[4], a[5], a[6]));
    }
    if (orderKeysEvery > 0) sys.setOrderKeys();
    sys.initialise(2e-6);
    for (int s = 0; s < nSteps; ++s)
    {
        if (orderKeysEvery > 0 && s % orderKeysEvery == 0) sys.setOrderKeys();
        if (reorderMidway && s == nSteps/2)
        {
            std::vector<std::size_t> perm(sys.particles().size());
            for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = perm.size() - 1 - i;
            sys.particles().reorder(perm);
            sys.markModified();
        }
        sys.step();
    }
    std::map<particleId, std::array<double, 9>> out;
    const auto& P = sys.particles();
    if (springs)
    {
        // every pair's tangential spring (zero: none)
        for (std::size_t i = 0; i < P.size(); ++i)
            for (std::size_t j = 0; j < P.size(); ++j)
            {
                if (P.id[i] >= P.id[j]) continue;
                const vec3 h = sys.pairHistory(P.id[i], P.id[j]);
                if (h.squaredNorm() > 0) (*springs)[{P.id[i], P.id[j]}] = h;
            }
    }
    if (rebuilds) *rebuilds = long(sys.nRebuilds());
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        out[P.id[i]] = {{P.x[i][0], P.x[i][1], P.x[i][2], P.v[i][0], P.v[i][1], P.v[i][2],
            P.omega[i][0], P.omega[i][1], P.omega[i][2]}};
    }
    return out;
}

bool bitwiseEqual
(
    const std::map<particleId, std::array<double, 9>>& a,
    const std::map<particleId, std::array<double, 9>>& b
)
{
    if (a.size() != b.size()) return false;
    for (const auto& kv : a)
    {
        const auto it = b.find(kv.first);
        if (it == b.end()) return false;
        if (std::memcmp(kv.second.data(), it->second.data(), sizeof(double)*9) != 0) return false;
    }
    return true;
}
//- Every spring of 'ref' exists in 'got' and agrees to 1e-9 relative, the
//  same count, and the largest grew over many steps (one lost at a rebuild
//  would hold a single step's displacement, |v_t| dt < 1e-6 m in runScene)
void expectSameSprings
(
    const std::map<std::pair<particleId, particleId>, vec3>& ref,
    const std::map<std::pair<particleId, particleId>, vec3>& got,
    const char* what
)
{
    ASSERT_GT(ref.size(), 20u);
    EXPECT_EQ(ref.size(), got.size());
    double largest = 0;
    for (const auto& kv : ref)
    {
        largest = std::max(largest, kv.second.norm());
        const auto it = got.find(kv.first);
        ASSERT_TRUE(it != got.end()) << "spring " << kv.first.first << "-"
            << kv.first.second << " lost " << what;
        EXPECT_LT((it->second - kv.second).norm(), 1e-9*kv.second.norm() + 1e-18);
    }
    EXPECT_GT(largest, 5e-6);
}
} // namespace

TEST(DemNeighbourSearch, MatchesBruteForceWithSizeRatio4)
{
    compare(false);
}

TEST(DemNeighbourSearch, MatchesBruteForcePeriodic)
{
    compare(true);
}

TEST(DemNeighbourSearch, PeriodicBoxTooSmallIsRefused)
{
    demParticles p;
    p.add(1, 0, 0.01, 1000, vec3(0.01, 0, 0));
    demPeriodicBox box;
    box.periodic = {{true, false, false}};
    box.hi = vec3(0.05, 0, 0);
    demNeighbourSearch s;
    std::vector<demPairSlot> pairs;
    EXPECT_THROW(s.build(p, 0.001, box, pairs), parameterError);
}

TEST(DemNeighbourSearch, BitwiseIndependentOfStorageOrderAndReordering)
{
    std::vector<std::size_t> fwd(72), rev(72);
    for (std::size_t i = 0; i < 72; ++i)
    {
        fwd[i] = i;
        rev[i] = 71 - i;
    }
    const auto a = runScene(fwd, 0.0004, 2000, false);
    const auto b = runScene(rev, 0.0004, 2000, false);
    const auto c = runScene(fwd, 0.0004, 2000, true);
    const auto m = runScene(fwd, 0.0004, 2000, false, 1);   // Morton reordering
    EXPECT_TRUE(bitwiseEqual(a, b));
    EXPECT_TRUE(bitwiseEqual(a, c));
    EXPECT_TRUE(bitwiseEqual(a, m));
    // the scene moved: tangential histories were exercised
    EXPECT_GT(std::abs(a.begin()->second[3]), 0.0);
}

TEST(DemNeighbourSearch, ScatterModeAgreesWithDeterministicSum)
{
    std::vector<std::size_t> fwd(72);
    for (std::size_t i = 0; i < 72; ++i) fwd[i] = i;
    const auto a = runScene(fwd, 0.0004, 300, false, 0, true);
    const auto b = runScene(fwd, 0.0004, 300, false, 0, false);
    for (const auto& kv : a)
    {
        for (int q = 0; q < 3; ++q)
        {
            EXPECT_NEAR(kv.second[q], b.at(kv.first)[q], 1e-12);
        }
    }
}

TEST(DemNeighbourSearch, SpringsSurviveRebuildsInBothListOrders)
{
    // The rebuild finds the old springs by a forward walk when the list is
    // ordered by (id_a, id_b) and by a search when it is not (scatter mode,
    // reversed storage): with a tiny skin (a rebuild every few steps) both
    // keep every spring of the sheared bed, so the springs agree to round-off
    std::vector<std::size_t> fwd(72), rev(72);
    for (std::size_t i = 0; i < 72; ++i)
    {
        fwd[i] = i;
        rev[i] = 71 - i;
    }
    std::map<std::pair<particleId, particleId>, vec3> ordered, scatter;
    long nOrdered = 0, nScatter = 0;
    // 60 steps: the bed still holds about 40 springs (the particles fly
    // apart later), with a rebuild at every step
    runScene(fwd, 1e-6, 60, false, 0, true, &ordered, &nOrdered);
    runScene(rev, 1e-6, 60, false, 0, false, &scatter, &nScatter);
    EXPECT_GT(nOrdered, 50);
    EXPECT_GT(nScatter, 50);
    expectSameSprings(ordered, scatter, "in scatter mode");
}

TEST(DemNeighbourSearch, PrefetchingLeavesTheBitsAsTheyAre)
{
    // the pair loop's prefetches (on from prefetchMinParticles, here from 0)
    // only start loads: the same bits in both list orders
    std::vector<std::size_t> fwd(72);
    for (std::size_t i = 0; i < 72; ++i) fwd[i] = i;
    for (const bool ordered : {true, false})
    {
        const auto a = runScene(fwd, 0.0004, 600, false, 0, ordered);
        const auto b = runScene(fwd, 0.0004, 600, false, 0, ordered, nullptr, nullptr, 0);
        EXPECT_TRUE(bitwiseEqual(a, b)) << (ordered ? "ordered list" : "scatter mode");
        EXPECT_GT(std::abs(a.begin()->second[3]), 0.0);
    }
}

TEST(DemNeighbourSearch, SpatialSumOrderIndependentOfStorageAndSkin)
{
    // new order keys every 50 steps (the storage sorted by them at each
    // build): the same bits for either insertion order and skin
    std::vector<std::size_t> fwd(72), rev(72);
    for (std::size_t i = 0; i < 72; ++i)
    {
        fwd[i] = i;
        rev[i] = 71 - i;
    }
    const auto a = runScene(fwd, 0.0004, 1000, false, 0, true, nullptr, nullptr, 65536, 50);
    const auto b = runScene(rev, 0.0004, 1000, false, 0, true, nullptr, nullptr, 65536, 50);
    const auto c = runScene(fwd, 0.0001, 1000, true, 0, true, nullptr, nullptr, 65536, 50);
    const auto d = runScene(rev, 0.002, 1000, false, 0, true, nullptr, nullptr, 0, 50);
    EXPECT_TRUE(bitwiseEqual(a, b));
    EXPECT_TRUE(bitwiseEqual(a, c));
    EXPECT_TRUE(bitwiseEqual(a, d));
    EXPECT_GT(std::abs(a.begin()->second[3]), 0.0);
}

TEST(DemNeighbourSearch, SpatialSumOrderKeepsSpringsAndAgreesWithIdOrder)
{
    // a rebuild every few steps (tiny skin) and new keys every 7 steps: the
    // springs found again through the walk keys between new keys and by
    // (id_a, id_b) after them; pairs and the belt's wall springs agree with
    // the id order's to round-off (a lost spring would differ by far more)
    std::vector<std::size_t> fwd(72);
    for (std::size_t i = 0; i < 72; ++i) fwd[i] = i;
    std::map<std::pair<particleId, particleId>, vec3> byId, spatial;
    long nById = 0, nSpatial = 0;
    const auto a = runScene(fwd, 1e-6, 60, false, 0, true, &byId, &nById);
    const auto b = runScene(fwd, 1e-6, 60, false, 0, true, &spatial, &nSpatial, 65536, 7);
    EXPECT_GT(nSpatial, 20);
    expectSameSprings(byId, spatial, "with spatial keys");
    for (const auto& kv : a)
    {
        for (int q = 0; q < 9; ++q)
        {
            EXPECT_NEAR(kv.second[q], b.at(kv.first)[q], 1e-9*(1 + std::abs(kv.second[q])));
        }
    }
}

TEST(DemNeighbourSearch, SpatialSumOrderSortsTheStorage)
{
    demSpeciesTable t;
    t.addSpecies(glass(0.002));
    demSettings set;
    set.spatialSumOrder = true;
    demSystem sys(t, set);
    // a 6^3 lattice, ids scattered over it
    for (int k = 0; k < 216; ++k)
    {
        const vec3 x(0.0025*(k % 6) + 0.001, 0.0025*(k/6 % 6) + 0.001, 0.0025*(k/36) + 0.001);
        sys.addParticle(particleId((k*37) % 216 + 1), 0, 0.002, x);
    }
    // the cells of the largest diameter, z slowest: a key per 2 mm cell
    sys.setOrderKeys();
    const demParticles& P = sys.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const std::uint32_t cx = std::uint32_t(std::floor(P.x[i][0]/0.002));
        const std::uint32_t cz = std::uint32_t(std::floor(P.x[i][2]/0.002));
        EXPECT_EQ(P.orderKey[i] & 1023u, cx);
        EXPECT_EQ(P.orderKey[i] >> 20, cz);
    }
    sys.initialise(1e-6);
    for (std::size_t i = 1; i < P.size(); ++i)
    {
        EXPECT_TRUE(P.orderKey[i - 1] < P.orderKey[i]
            || (P.orderKey[i - 1] == P.orderKey[i] && P.id[i - 1] < P.id[i]));
    }
    demSettings both = set;
    both.reorderInterval = 1;
    EXPECT_THROW(both.validate(), parameterError);
}

TEST(DemNeighbourSearch, BitwiseIndependentOfSkin)
{
    std::vector<std::size_t> fwd(72);
    for (std::size_t i = 0; i < 72; ++i) fwd[i] = i;
    const auto a = runScene(fwd, 0.0001, 2000, false);
    const auto b = runScene(fwd, 0.002, 2000, false);
    EXPECT_TRUE(bitwiseEqual(a, b));
}

TEST(DemNeighbourSearch, GhostPartnerFirstForceBitwise)
{
    auto first = [](bool ghost)
    {
        demSpeciesTable t;
        t.addSpecies(glass());
        demSettings set;
        set.gravity = vec3::Zero();
        demSystem sys(t, set);
        sys.addParticle(5, 0, 0.01, vec3(0, 0, 0), vec3(0.1, 0, 0), vec3(0, 3, 0));
        sys.addParticle(2, 0, 0.01, vec3(0.00999, 0.0001, 0), vec3(-0.1, 0.02, 0), vec3(1, 0, 0), ghost);
        sys.addParticle(9, 0, 0.01, vec3(-0.00998, 0.0, 0.0003), vec3(0, 0, 0.1));
        sys.initialise(1e-6);
        return std::make_pair(sys.particles().f[0], sys.particles().torque[0]);
    };
    const auto a = first(false), b = first(true);
    EXPECT_EQ(std::memcmp(a.first.data(), b.first.data(), sizeof(double)*3), 0);
    EXPECT_EQ(std::memcmp(a.second.data(), b.second.data(), sizeof(double)*3), 0);
    EXPECT_GT(a.first.norm(), 0.0);
}

TEST(DemNeighbourSearch, HistorySurvivesRebuildsAndRemovedWhenOpen)
{
    demSpeciesTable t;
    speciesParams s = glass();
    s.friction = 1.0;
    t.addSpecies(s);
    demSettings set;
    set.gravity = vec3::Zero();
    set.skin = 1e-5;               // many rebuilds
    demSystem sys(t, set);
    // two particles pressed together and sheared
    sys.addParticle(10, 0, 0.01, vec3(0, 0, 0), vec3(0, 0.05, 0));
    sys.addParticle(3, 0, 0.01, vec3(0.0099, 0, 0), vec3(0, -0.05, 0));
    sys.initialise(2e-6);
    for (int k = 0; k < 100; ++k) sys.step();
    EXPECT_GT(sys.nRebuilds(), 3u);
    const vec3 h = sys.pairHistory(3, 10);
    EXPECT_GT(h.norm(), 0.0);
    EXPECT_NEAR((h + sys.pairHistory(10, 3)).norm(), 0.0, 1e-18);
    // reorder storage: history is found by ids
    sys.sortById();
    sys.step();
    EXPECT_GT(sys.pairHistory(3, 10).norm(), h.norm()*0.5);
    // let them separate: history removed
    sys.particles().v[0] = vec3(0.5, 0, 0);
    sys.particles().v[1] = vec3(-0.5, 0, 0);
    for (int k = 0; k < 200; ++k) sys.step();
    EXPECT_EQ(sys.pairHistory(3, 10).norm(), 0.0);
}

TEST(DemNeighbourSearch, HistoryExportImportRestartIsBitwise)
{
    demSpeciesTable t;
    speciesParams s = glass();
    s.friction = 0.8;
    t.addSpecies(s);
    t.addWallMaterial(steel());
    demSettings set;
    auto make = [&](demSystem& sys)
    {
        demWallMotion belt;
        belt.U = vec3(0.2, 0, 0);
        sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0, belt);
    };
    demSystem a(t, set);
    make(a);
    a.addParticle(10, 0, 0.01, vec3(0, 0, 0.00499), vec3(0, 0.05, 0));
    a.addParticle(3, 0, 0.01, vec3(0.0099, 0, 0.00499), vec3(0, -0.05, 0));
    a.initialise(2e-6);
    for (int k = 0; k < 20; ++k) a.step();
    ASSERT_GT(a.pairHistory(3, 10).norm(), 0.0);
    std::vector<std::vector<historyRecord>> h;
    a.historyByParticle(h);
    ASSERT_EQ(h.size(), 2u);
    EXPECT_EQ(h[0].size(), 2u);      // the pair + the plane
    // restart: same state, springs imported, forces kept
    demSystem b(t, set);
    make(b);
    const auto& P = a.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const std::size_t k = b.addParticle(P.id[i], 0, 2*P.radius[i], P.x[i], P.v[i], P.omega[i]);
        b.particles().f[k] = P.f[i];
        b.particles().torque[k] = P.torque[i];
        b.importHistory(P.id[i], h[i]);
    }
    b.initialise(2e-6, true);
    for (int k = 0; k < 200; ++k)
    {
        a.step();
        b.step();
    }
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        EXPECT_EQ(std::memcmp(P.x[i].data(), b.particles().x[i].data(), 3*sizeof(double)), 0);
        EXPECT_EQ(std::memcmp(P.omega[i].data(), b.particles().omega[i].data(), 3*sizeof(double)), 0);
    }
}
