/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demContactModels.H"
#include "demErrors.H"

namespace
{
struct entry
{
    const char* name;
    Foam::dem::contactModelType type;
};

const entry table[] =
{
    {Foam::dem::linearSpringDashpot::typeName, Foam::dem::contactModelType::linearSpringDashpot},
    {Foam::dem::hertzMindlin::typeName, Foam::dem::contactModelType::hertzMindlin}
};
} // namespace

std::vector<std::string> Foam::dem::contactModelNames()
{
    std::vector<std::string> n;
    for (const auto& e : table) n.push_back(e.name);
    return n;
}

Foam::dem::contactModelType Foam::dem::contactModelFromName(const std::string& name)
{
    std::string allowed;
    for (const auto& e : table)
    {
        if (name == e.name) return e.type;
        allowed += (allowed.empty() ? "" : " | ") + std::string(e.name);
    }
    throw parameterError("contactModel", name, allowed);
}

std::string Foam::dem::contactModelName(contactModelType t)
{
    for (const auto& e : table)
    {
        if (e.type == t) return e.name;
    }
    return "unknown";
}

double Foam::dem::linearContactDuration(double kn, double etaN, double mEff)
{
    const double w0sq = kn/mEff;
    const double g = etaN/(2*mEff);
    const double wd2 = w0sq - g*g;
    return wd2 > 0 ? pi/std::sqrt(wd2) : 0;
}

double Foam::dem::hertzContactDuration(double Estar, double rEff, double mEff, double v)
{
    return 2.8682656993*std::pow(mEff*mEff/(rEff*Estar*Estar*v), 0.2);
}

double Foam::dem::hertzMaxOverlap(double Estar, double rEff, double mEff, double v)
{
    const double v2 = v*v;
    return std::pow(15*mEff*v2/(16*Estar*std::sqrt(rEff)), 0.4);
}
