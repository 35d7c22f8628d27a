/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Verification driver: runs the analytic DEM scenes of
    demVerificationCases over a range of time steps (dt = t_c/N) and prints
    one line per quantity: case N dt error wallSeconds steps measured analytic

Usage
    demKernelVerify [-r repeats] [N1 N2 ...]   (default 5 10 20 50 100 200)
    each case runs `repeats` times; the fastest wall-clock time is printed
\*---------------------------------------------------------------------------*/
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
    for (int i = 1; i < argc; ++i)
    {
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
    for (const double N : fractions)
    {
        for (const double e : {0.1, 0.5, 0.9, 1.0})
        {
            const std::string es = std::to_string(e).substr(0, 3);
            print("wallImpact_lsd_e" + es, N, verification::normalImpactWall(lin, e, N),
                [&]() { return verification::normalImpactWall(lin, e, N); });
            print("pairImpact_lsd_e" + es, N, verification::normalImpactPair(lin, e, N),
                [&]() { return verification::normalImpactPair(lin, e, N); });
        }
        print("wallImpact_hertz_e1.0", N, verification::normalImpactWall(hz, 1.0, N), [&]() { return verification::normalImpactWall(hz, 1.0, N); });
        print("oblique_sticking", N, verification::obliqueImpactWall(0.5, 0.5, N), [&]() { return verification::obliqueImpactWall(0.5, 0.5, N); });
        print("oblique_sliding", N, verification::obliqueImpactWall(5.0, 0.1, N), [&]() { return verification::obliqueImpactWall(5.0, 0.1, N); });
        print("resting", N, verification::restingColumn(1, N), [&]() { return verification::restingColumn(1, N); });
        print("column5", N, verification::restingColumn(5, N), [&]() { return verification::restingColumn(5, N); });
        print("freeFall", N, verification::freeFall(N), [&]() { return verification::freeFall(N); });
        print("incline_rolling", N, verification::incline(20, 0.5, N), [&]() { return verification::incline(20, 0.5, N); });
        print("incline_sliding", N, verification::incline(30, 0.05, N), [&]() { return verification::incline(30, 0.05, N); });
        print("elasticGas_lsd", N, verification::elasticGasEnergy(lin, N, 3), [&]() { return verification::elasticGasEnergy(lin, N, 3); });
    }
    return 0;
}
