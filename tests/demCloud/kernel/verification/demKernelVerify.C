/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Verification driver: runs the analytic DEM scenes of
    demVerificationCases over a range of time steps (dt = t_c/N) and prints
    one line per quantity: case N dt error wallSeconds steps measured analytic

Usage
    demKernelVerify [-r repeats] [-laws] [N1 N2 ...]   (default 5 10 20 50 100 200)
    each case runs `repeats` times; the fastest wall-clock time is printed;
    -laws: the contact-law benchmark set (demContactLawCases) instead
\*---------------------------------------------------------------------------*/
#include "demContactLawCases.H"
#include "demErrors.H"
#include "demVerificationCases.H"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <cstdlib>
#include <string>
#include <vector>

using namespace Foam::dem;

int main(int argc, char** argv)
{
    std::vector<double> fractions;
    int repeats = 1;
    bool laws = false;
    for (int i = 1; i < argc; ++i)
    {
        if (std::string(argv[i]) == "-laws")
        {
            laws = true;
            continue;
        }
        if (std::string(argv[i]) == "-r" && i + 1 < argc)
        {
            repeats = std::max(1, std::atoi(argv[++i]));
            continue;
        }
        fractions.push_back(std::atof(argv[i]));
    }
    if (fractions.empty()) fractions = {5, 10, 20, 50, 100, 200};

    const auto lin = contactModelType::linearSpringDashpot;
    const auto hz = contactModelType::hertzMindlin;
    std::printf("# case quantity N dt error seconds steps measured analytic\n");
    auto print = [&](const std::string& c, double N, std::vector<verification::result> rs,
        const std::function<std::vector<verification::result>()>& again)
    {
        for (int k = 1; k < repeats; ++k)
        {
            const auto rr = again();
            for (std::size_t q = 0; q < rs.size(); ++q)
            {
                rs[q].seconds = std::min(rs[q].seconds, rr[q].seconds);
            }
        }
        for (const auto& r : rs)
        {
            std::printf("%s %s %g %.6e %.6e %.6e %ld %.10e %.10e\n", c.c_str(), r.name.c_str(),
                N, r.dt, r.error, r.seconds, r.steps, r.measured, r.analytic);
        }
        std::fflush(stdout);
    };
    using R = std::vector<verification::result>;
    // a step the stability check refuses (dt = t_c/N beyond a dashpot's limit)
    // is reported as a comment line, not a point
    auto run = [&](const std::string& c, double N, const std::function<R()>& f)
    {
        try
        {
            print(c, N, f(), f);
        }
        catch (const stabilityError& e)
        {
            std::printf("# %s N %g refused: %s\n", c.c_str(), N, e.what());
        }
    };
    const auto ct = rollingModelType::constantTorque;
    const auto ep = rollingModelType::epsd;
    for (const double N : fractions)
    {
        if (!laws) break;
        for (const double e : {0.25, 0.5})
        {
            const std::string es = std::to_string(e).substr(0, 4);
            run("sliding_lsd_e" + es, N, [&]() { return verification::slidingImpact(lin, e, 0.3, 0, false, N); });
            run("slidingClip_lsd_e" + es, N, [&]() { return verification::slidingImpact(lin, e, 0.3, 0, true, N); });
            run("backspin_hertz_e" + es, N, [&]() { return verification::slidingImpact(hz, e, 0.3, 3, false, N); });
            run("backspinClip_hertz_e" + es, N, [&]() { return verification::slidingImpact(hz, e, 0.3, 3, true, N); });
        }
        for (const double e : {0.25, 0.5})
        {
            const std::string es = std::to_string(e).substr(0, 4);
            run("unequal_lsd_e" + es, N, [&]() { return verification::unequalSpheresImpact(lin, e, 0.3, N); });
            run("unequal_hertz_e" + es, N, [&]() { return verification::unequalSpheresImpact(hz, e, 0.3, N); });
        }
        for (const double e : {0.1, 0.3, 0.5, 0.7, 0.9})
        {
            const std::string es = std::to_string(e).substr(0, 3);
            run("restitution_hertz_e" + es, N, [&]() { return verification::dampedRestitution(hz, e, N); });
        }
        for (const double e : {0.3, 0.6})
        {
            const std::string es = std::to_string(e).substr(0, 3);
            run("restitutionClip_lsd_e" + es, N, [&]() { return verification::dampedRestitution(lin, e, N, true); });
        }
        run("rollToRest_constantTorque", N, [&]() { return verification::rollingToRest(ct, 0.1, N); });
        run("rollToRest_epsd", N, [&]() { return verification::rollingToRest(ep, 0.1, N); });
        run("incline20_constantTorque", N, [&]() { return verification::rollingIncline(ct, 20, 0.1, N); });
        run("incline20_epsd", N, [&]() { return verification::rollingIncline(ep, 20, 0.1, N); });
        run("incline5_epsd_static", N, [&]() { return verification::rollingIncline(ep, 5, 0.15, N); });
        run("incline5_constantTorque_creep", N, [&]() { return verification::rollingIncline(ct, 5, 0.15, N); });
    }
    if (laws)
    {
        repeats = 1;    // the heaps run for seconds: timed once
        for (const double muR : {0.0, 0.1, 0.2, 0.5})
        {
            run("heap_epsd_muR" + std::to_string(muR).substr(0, 3), 0,
                [&]() { return verification::heapAngle(muR); });
        }
        return 0;
    }
    for (const double N : fractions)
    {
        for (const double e : {0.1, 0.5, 0.9, 1.0})
        {
            const std::string es = std::to_string(e).substr(0, 3);
            run("wallImpact_lsd_e" + es, N, [&]() { return verification::normalImpactWall(lin, e, N); });
            run("pairImpact_lsd_e" + es, N, [&]() { return verification::normalImpactPair(lin, e, N); });
        }
        run("wallImpact_hertz_e1.0", N, [&]() { return verification::normalImpactWall(hz, 1.0, N); });
        run("oblique_sticking", N, [&]() { return verification::obliqueImpactWall(0.5, 0.5, N); });
        run("oblique_sliding", N, [&]() { return verification::obliqueImpactWall(5.0, 0.1, N); });
        run("resting", N, [&]() { return verification::restingColumn(1, N); });
        run("column5", N, [&]() { return verification::restingColumn(5, N); });
        run("freeFall", N, [&]() { return verification::freeFall(N); });
        run("incline_rolling", N, [&]() { return verification::incline(20, 0.5, N); });
        run("incline_sliding", N, [&]() { return verification::incline(30, 0.05, N); });
        run("elasticGas_lsd", N, [&]() { return verification::elasticGasEnergy(lin, N, 3); });
    }
    return 0;
}
