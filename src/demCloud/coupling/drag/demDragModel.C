/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demDragModel.H"
#include "error.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <cmath>

namespace
{

// Schiller-Naumann drag coefficient times Re (finite as Re -> 0)
double CdRe(double Re)
{
    return Re < 1000 ? 24.0*(1.0 + 0.15*std::pow(Re, 0.687)) : 0.44*Re;
}

} // End anonymous namespace


Foam::wordList Foam::demDragModel::names()
{
    return wordList({"SchillerNaumann", "DiFelice", "Gidaspow"});
}


Foam::demDragModel::demDragModel(const word& name)
:
    law_(law::SchillerNaumann)
{
    if (name == "SchillerNaumann") law_ = law::SchillerNaumann;
    else if (name == "DiFelice") law_ = law::DiFelice;
    else if (name == "Gidaspow") law_ = law::Gidaspow;
    else
    {
        FatalErrorInFunction
            << "Unknown drag model " << name << "; allowed: " << names()
            << exit(FatalError);
    }
}


double Foam::demDragModel::beta
(
    double d, double alpha, double slip, double rho, double nu
) const
{
    const double pi = constant::mathematical::pi;
    const double area = 0.25*pi*d*d;
    alpha = std::min(std::max(alpha, 1e-3), 1.0);

    switch (law_)
    {
        case law::SchillerNaumann:
        {
            // (1/2) rho Cd A |u-v| with Cd = CdRe/Re, Re = d slip/nu
            return 0.5*rho*area*CdRe(d*slip/nu)*nu/d;
        }
        case law::DiFelice:
        {
            const double Re = std::max(alpha*d*slip/nu, 1e-12);
            const double Cd = std::pow(0.63 + 4.8/std::sqrt(Re), 2);
            const double l = 1.5 - std::log10(Re);
            const double chi = 3.7 - 0.65*std::exp(-0.5*l*l);
            return 0.5*rho*Cd*area*std::pow(alpha, 2 - chi)*slip;
        }
        case law::Gidaspow:
        {
            // K/(1 - alpha) with K the momentum exchange per unit volume:
            // beta = K V_p/(1 - alpha), finite as alpha -> 1
            const double Vp = pi/6*d*d*d;
            const double mu = rho*nu;
            double KbyS;
            if (alpha <= 0.8)
            {
                KbyS = 150*(1 - alpha)*mu/(alpha*d*d) + 1.75*rho*slip/d;
            }
            else
            {
                // 0.75 Cd alpha rho slip/d alpha^-2.65 with Cd Re finite
                KbyS = 0.75*CdRe(alpha*d*slip/nu)*rho*nu/(d*d)*std::pow(alpha, -2.65);
            }
            return KbyS*Vp;
        }
    }
    return 0;
}
