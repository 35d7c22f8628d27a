/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demGraphicsSettings.H"
#include "demSpeciesDict.H"
#include "demKeywordCheck.H"

#include <cmath>

namespace
{

const Foam::wordList allowedKeywords
({
    "interval", "timeInterval", "fluidSlice", "slicePoint", "sliceNormal",
    "axis", "outline", "colours"
});


Foam::word oneOf
(
    const Foam::dictionary& dict,
    const Foam::word& keyword,
    const Foam::word& deflt,
    const Foam::wordList& allowed
)
{
    using namespace Foam;
    const word w = dict.getOrDefault<word>(keyword, deflt);
    if (!allowed.found(w))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword '" << keyword << "' = " << w << " is not allowed;"
            << " allowed: " << allowed << exit(FatalIOError);
    }
    return w;
}

} // End anonymous namespace


Foam::demGraphicsSettings Foam::readDemGraphicsSettings
(
    const dictionary& dict,
    const wordList& species
)
{
    // a misspelt keyword would silently give the defaults
    checkDemKeywords(dict, allowedKeywords, "graphics", false);

    demGraphicsSettings s;
    const bool hasSteps = dict.found("interval");
    const bool hasTime = dict.found("timeInterval");
    if (hasSteps && hasTime)
    {
        FatalIOErrorInFunction(dict)
            << "Give one of 'interval' (DEM steps) or 'timeInterval'"
            << " (simulated seconds), not both" << exit(FatalIOError);
    }
    if (hasTime)
    {
        s.interval = 0;
        s.timeInterval = readPositiveScalar(dict, "timeInterval");
    }
    else if (hasSteps)
    {
        const scalar n = dict.get<scalar>("interval");
        if (!(n >= 1) || !std::isfinite(n) || n != std::round(n) || n > labelMax)
        {
            FatalIOErrorInFunction(dict)
                << "Keyword 'interval' = " << n << " is out of range: allowed"
                << " a whole number of DEM steps in [1, " << labelMax << "]"
                << exit(FatalIOError);
        }
        s.interval = label(n);
    }

    s.fluidSlice = dict.getOrDefault<bool>("fluidSlice", true);
    s.hasSlicePoint = dict.readIfPresent("slicePoint", s.slicePoint);
    dict.readIfPresent("sliceNormal", s.sliceNormal);
    if (mag(s.sliceNormal) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'sliceNormal' = " << s.sliceNormal << " is out of"
            << " range: allowed any vector of non-zero length"
            << exit(FatalIOError);
    }
    s.sliceNormal /= mag(s.sliceNormal);

    s.axis = oneOf(dict, "axis", "z", wordList({"x", "y", "z"}));
    s.outline = oneOf(dict, "outline", "box", wordList({"cylinder", "box"}));

    if (dict.found("colours"))
    {
        const dictionary& cd = dict.subDict("colours");
        for (const entry& e : cd)
        {
            // a colour of no species would silently never be drawn
            if (!species.found(e.keyword()))
            {
                bool typo = false;
                const word best = demKeywords::closest(e.keyword(), species, typo);
                FatalIOErrorInFunction(cd)
                    << "graphics colours: '" << e.keyword() << "' is not a species"
                    << (typo ? " (did you mean '" + best + "'?)" : std::string()).c_str()
                    << "; species: " << demKeywords::list(species).c_str()
                    << exit(FatalIOError);
            }
            const vector c = cd.get<vector>(e.keyword());
            if (cmptMin(c) < 0 || cmptMax(c) > 1)
            {
                FatalIOErrorInFunction(cd)
                    << "Keyword '" << e.keyword() << "' = " << c << " is out"
                    << " of range: allowed (r g b) with each in [0, 1]"
                    << exit(FatalIOError);
            }
            s.colours.set(e.keyword(), c);
        }
    }
    return s;
}
