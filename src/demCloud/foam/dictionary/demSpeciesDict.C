/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demSpeciesDict.H"
#include "demErrors.H"
#include "Pair.H"
#include "HashTable.H"

#include <algorithm>
#include <vector>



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
    checkDemKeywords
    (
        dict,
        {"diameter", "diameterRange", "density", "E", "nu", "e", "mu", "muR", "kn"},
        "Species " + s.name, false
    );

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
    s.rollingFriction = dict.getOrDefault<scalar>("muR", 0);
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
            {"restitution", "e"}, {"friction", "mu"}, {"rollingFriction", "muR"},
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


Foam::dem::contactOptions Foam::readDemContactOptions(const dictionary& cloudDict)
{
    dem::contactOptions o;
    o.tangentialDamping = cloudDict.getOrDefault<bool>("tangentialDamping", true);
    o.clipNormalForce = cloudDict.getOrDefault<bool>("clipNormalForce", false);
    const word rolling = cloudDict.getOrDefault<word>("rollingModel", "none");
    const word rule = cloudDict.getOrDefault<word>("wallPairRule", "wall");
    o.rollingDampingRatio = cloudDict.getOrDefault<scalar>("rollingDampingRatio", 0.3);
    try
    {
        o.rolling = dem::rollingModelFromName(rolling);
        o.wallRule = dem::wallPairRuleFromName(rule);
        o.validate();
    }
    catch (const dem::parameterError& err)
    {
        FatalIOErrorInFunction(cloudDict)
            << "Keyword '" << err.keyword().c_str() << "' = " << err.value().c_str()
            << " is out of range: allowed " << err.allowed().c_str() << exit(FatalIOError);
    }
    return o;
}


void Foam::readDemWallPairTable
(
    const dictionary& cloudDict,
    const HashTable<label>& wallMaterials,
    dem::demSpeciesTable& table
)
{
    if (!cloudDict.found("wallPairs")) return;
    const dictionary& pairs = cloudDict.subDict("wallPairs");
    for (const entry& e : pairs)
    {
        // <wall material>-<species>, e.g. drum-N3
        const word key = e.keyword();
        const auto dash = key.find('-');
        const word wname = dash == std::string::npos ? key : word(key.substr(0, dash));
        const word sname = dash == std::string::npos ? word::null : word(key.substr(dash + 1));
        label s = -1;
        for (label i = 0; i < table.nSpecies(); ++i)
        {
            if (table.species(i).name == sname) s = i;
        }
        if (!e.isDict() || !wallMaterials.found(wname) || s < 0)
        {
            FatalIOErrorInFunction(pairs)
                << "Entry '" << key << "' in 'wallPairs': expected a sub-dictionary "
                << "named <wall material>-<species> with a wall material of "
                << "'wallMaterials' (" << wallMaterials.sortedToc() << ") and a "
                << "species of 'species'" << exit(FatalIOError);
        }
        const dictionary& d = e.dict();
        checkDemKeywords(d, {"e", "mu", "muR", "kn"}, "Wall pair " + key, false);
        dem::pairOverride o;
        if (d.found("e")) o.restitution = d.get<scalar>("e");
        if (d.found("mu")) o.friction = d.get<scalar>("mu");
        if (d.found("muR")) o.rollingFriction = d.get<scalar>("muR");
        if (d.found("kn")) o.kn = d.get<scalar>("kn");
        try
        {
            table.setWallOverride(wallMaterials[wname], s, o);
        }
        catch (const dem::parameterError& err)
        {
            FatalIOErrorInFunction(d)
                << "Wall pair " << key << ": " << err.what() << exit(FatalIOError);
        }
    }
}
