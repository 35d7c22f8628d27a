/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demSpeciesDict.H"
#include "demErrors.H"
#include "Pair.H"
#include "HashTable.H"

Foam::scalar Foam::readPositiveScalar(const dictionary& dict, const word& keyword)
{
    const scalar v = dict.get<scalar>(keyword);
    if (!(v > 0) || !std::isfinite(v))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword '" << keyword << "' = " << v
            << " is out of range: allowed range (0, inf)" << exit(FatalIOError);
    }
    return v;
}


Foam::dem::speciesParams Foam::readDemSpecies(const dictionary& dict)
{
    dem::speciesParams s;
    s.name = dict.dictName();

    const bool hasD = dict.found("diameter");
    const bool hasRange = dict.found("diameterRange");
    if (hasD == hasRange)
    {
        FatalIOErrorInFunction(dict)
            << "Species " << s.name << ": give exactly one of 'diameter' "
            << "(mono-sized) or 'diameterRange' (min max)" << exit(FatalIOError);
    }
    if (hasD)
    {
        s.diameter = dict.get<scalar>("diameter");
    }
    else
    {
        const Pair<scalar> r = dict.get<Pair<scalar>>("diameterRange");
        s.diameterMin = r.first();
        s.diameterMax = r.second();
        s.diameter = 0.5*(r.first() + r.second());
    }
    s.density = dict.get<scalar>("density");
    s.youngsModulus = dict.get<scalar>("E");
    s.poissonRatio = dict.get<scalar>("nu");
    s.restitution = dict.get<scalar>("e");
    s.friction = dict.get<scalar>("mu");
    if (dict.found("kn"))
    {
        s.kn = dict.get<scalar>("kn");
    }

    try
    {
        s.validate();
    }
    catch (const dem::parameterError& err)
    {
        // The kernel names its struct members; the user wrote dictionary keywords
        static const HashTable<word> keywordOf
        {
            {"youngsModulus", "E"}, {"poissonRatio", "nu"},
            {"restitution", "e"}, {"friction", "mu"},
            {"diameterMin", "diameterRange"}, {"diameterMax", "diameterRange"}
        };
        const word keyword = keywordOf.lookup(err.keyword(), err.keyword());
        FatalIOErrorInFunction(dict)
            << "Species " << s.name << ": keyword '" << keyword << "' = "
            << err.value().c_str() << " is out of range: allowed "
            << err.allowed().c_str() << exit(FatalIOError);
    }
    return s;
}


std::vector<Foam::dem::speciesParams> Foam::readDemSpeciesList
(
    const dictionary& cloudDict
)
{
    const dictionary& speciesDict = cloudDict.subDict("species");
    std::vector<dem::speciesParams> list;
    for (const entry& e : speciesDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(speciesDict)
                << "Entry '" << e.keyword() << "' in 'species' is not a "
                << "species sub-dictionary" << exit(FatalIOError);
        }
        list.push_back(readDemSpecies(e.dict()));
    }
    if (list.empty())
    {
        FatalIOErrorInFunction(speciesDict)
            << "No species given in 'species'" << exit(FatalIOError);
    }
    return list;
}
