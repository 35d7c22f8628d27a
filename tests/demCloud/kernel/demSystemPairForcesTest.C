/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The pair pass split around the parallel exchange (demSystemPairForces.C):
    owned pairs computed while the ghosts' state travels, the rest after it,
    and the early pass undone when another processor asks for a rebuild. It
    must give the bits of the single pass, with ghosts (frozen partners here)
    and with rebuilds asked for by "another processor" at steps of its own.
\*---------------------------------------------------------------------------*/
#include "demTestScenes.H"

#include <gtest/gtest.h>
#include <cstring>
#include <map>

using namespace demTest;

namespace
{

//- An exchange with no other processor: the ghosts stay where they are, and
//  a rebuild is "asked for elsewhere" every 'every' steps (0: never)
class scriptedExchange : public demExchange
{
    bool split_;
    int every_;
    int round_ = 0;
    bool local_ = false;

    bool decide(bool local)
    {
        ++round_;
        const bool remote = every_ > 0 && round_ % every_ == 0;
        if (remote && !local) ++remoteOnly;
        return local || remote;
    }

public:
    int started = 0;
    int remoteOnly = 0;

    scriptedExchange(bool split, int every) : split_(split), every_(every) {}

    bool globalRebuild(bool local) override { return decide(local); }
    bool startRound(bool local) override
    {
        if (!split_) return false;
        ++started;
        local_ = local;
        return true;
    }
    bool finishRound() override { return decide(local_); }
    // the ghosts' "owner" sends them at rest with no force, as the serial
    // run sees them (the kernel predicts a ghost's end velocity from it)
    static void refresh(demSystem& s)
    {
        demParticles& P = s.particles();
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            if (!P.ghost[i]) continue;
            P.f[i].setZero();
            P.torque[i].setZero();
        }
    }
    void rebuild(demSystem& s) override { refresh(s); }
    void update(demSystem& s) override { refresh(s); }
};

using state = std::map<particleId, std::array<double, 9>>;

//- A dense sheared bed between a moving plane and gravity, periodic in x;
//  every fifth particle is a ghost (a partner that is never integrated)
state run(demExchange* e, rollingModelType rolling, contactModelType law, int nSteps)
{
    demSpeciesTable t;
    contactOptions o;
    o.rolling = rolling;
    t.setContactOptions(o);
    speciesParams big = glass(0.004), small = glass(0.001);
    small.name = "small";
    big.rollingFriction = small.rollingFriction = 0.2;
    t.addSpecies(big);
    t.addSpecies(small);
    wallMaterial w = steel();
    w.rollingFriction = 0.2;
    t.addWallMaterial(w);
    const double a0 = 0.00399;
    demSettings set;
    set.contactModel = contactModelName(law);
    set.skin = 0.0004;
    set.gravity = vec3(0, 0, -9.81);
    set.periodic.periodic = {{true, false, false}};
    set.periodic.lo = vec3::Zero();
    set.periodic.hi = vec3(6*a0, 1, 1);
    demSystem sys(t, set);
    demWallMotion belt;
    belt.U = vec3(0.3, 0, 0);
    sys.walls().addPlane(vec3::Zero(), vec3::UnitZ(), 0, belt);
    rng r;
    int q = 0;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 4; ++k, ++q)
            {
                const bool isBig = (i + j + k) % 3 != 0;
                const vec3 v(r() - 0.5, r() - 0.5, r() - 0.5);
                sys.addParticle(particleId(q + 1), isBig ? 0 : 1, isBig ? 0.004 : 0.001,
                    vec3(a0*i + 0.002, a0*j, 0.0021 + a0*k), v, vec3::Zero(), q % 5 == 0);
            }
    sys.setExchange(e);
    sys.initialise(2e-6);
    for (int s = 0; s < nSteps; ++s) sys.step();
    state out;
    const auto& P = sys.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        out[P.id[i]] = {{P.x[i][0], P.x[i][1], P.x[i][2], P.v[i][0], P.v[i][1], P.v[i][2],
            P.omega[i][0], P.omega[i][1], P.omega[i][2]}};
    }
    return out;
}

void expectBitwise(const state& a, const state& b)
{
    ASSERT_EQ(a.size(), b.size());
    for (const auto& kv : a)
    {
        const auto it = b.find(kv.first);
        ASSERT_NE(it, b.end());
        ASSERT_EQ(std::memcmp(kv.second.data(), it->second.data(), sizeof(double)*9), 0)
            << "particle " << kv.first;
    }
}

void splitIsSinglePass(rollingModelType rolling, contactModelType law)
{
    const int n = 1500;
    const state single = run(nullptr, rolling, law, n);
    scriptedExchange plain(false, 7);
    const state unsplit = run(&plain, rolling, law, n);
    scriptedExchange quiet(true, 0);
    const state split = run(&quiet, rolling, law, n);
    scriptedExchange busy(true, 7);
    const state undone = run(&busy, rolling, law, n);
    {
        SCOPED_TRACE("unsplit, rebuilds asked elsewhere");
        expectBitwise(single, unsplit);
    }
    {
        SCOPED_TRACE("split");
        expectBitwise(single, split);
    }
    {
        SCOPED_TRACE("split, rebuilds asked elsewhere");
        expectBitwise(single, undone);
    }
    // the split ran, and the early pass was undone many times
    EXPECT_EQ(quiet.started, n);
    EXPECT_GT(busy.remoteOnly, 100);
    // the bed moved and sheared: springs were set and opened
    const auto& p = single.at(2);   // id 1 is a ghost
    EXPECT_GT(std::abs(p[6]) + std::abs(p[7]) + std::abs(p[8]), 0.0);
}

} // namespace

TEST(DemSystemPairForces, SplitAroundExchangeIsBitwiseSinglePassLinear)
{
    splitIsSinglePass(rollingModelType::none, contactModelType::linearSpringDashpot);
}

TEST(DemSystemPairForces, SplitAroundExchangeIsBitwiseSinglePassHertzEpsd)
{
    splitIsSinglePass(rollingModelType::epsd, contactModelType::hertzMindlin);
}
