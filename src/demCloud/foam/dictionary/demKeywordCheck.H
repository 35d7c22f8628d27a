/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Refusal of unknown and misspelt dictionary keywords, with the closest
    valid keyword and the list of valid ones. Header-only: bfcMesh uses it
    without linking the DEM libraries.

    checkDemKeywords(dict, valid, context, macrosAllowed)
        every entry must be valid; with macrosAllowed a sub-dictionary that
        resembles no valid keyword only warns (a $macro of the user's)
    checkedDemKeywords(dict, valid, context)
        checkDemKeywords without macros, returning dict: for a constructor's
        initialiser list (the check before the first keyword is read)
    checkDemKeywordTypos(dict, valid, context)
        only entries that resemble a valid keyword without being one are
        refused: for dictionaries whose top level holds the user's own
        macros (bfcMeshDict's n, nr, nz)
\*---------------------------------------------------------------------------*/

#ifndef demKeywordCheck_H
#define demKeywordCheck_H

#include "dictionary.H"
#include "error.H"

#include <algorithm>
#include <string>
#include <vector>

namespace Foam
{
namespace demKeywords
{

//- Levenshtein distance (keyword suggestions)
inline std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

//- The valid keyword closest to key; typo: close enough to be a misspelling
inline word closest(const word& key, const wordList& valid, bool& typo)
{
    word best;
    std::size_t d = std::string::npos;
    for (const word& v : valid)
    {
        const std::size_t dv = editDistance(key, v);
        if (dv < d)
        {
            d = dv;
            best = v;
        }
    }
    typo = d <= std::max<std::size_t>(2, key.size()/4);
    return best;
}

inline std::string list(const wordList& valid)
{
    std::string s;
    for (const word& v : valid) s += (s.empty() ? "" : " ") + v;
    return s;
}

inline void refuse
(
    const dictionary& dict,
    const word& context,
    const word& key,
    const word& best,
    bool typo,
    const wordList& valid
)
{
    FatalIOErrorInFunction(dict)
        << context << ": unknown keyword '" << key << "'"
        << (typo ? word(" (did you mean '" + best + "'?)") : word::null)
        << "; valid keywords: " << list(valid).c_str() << exit(FatalIOError);
}

} // End namespace demKeywords


inline void checkDemKeywords
(
    const dictionary& dict,
    const wordList& valid,
    const word& context,
    bool macrosAllowed
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (key == "FoamFile" || valid.found(key)) continue;
        bool typo = false;
        const word best = demKeywords::closest(key, valid, typo);
        // a sub-dictionary that resembles no keyword may be a $macro of the user's
        if (macrosAllowed && e.isDict() && !typo)
        {
            WarningInFunction
                << context << ": sub-dictionary '" << key << "' in " << dict.name()
                << " is not read (fine if it is a $macro: '#remove " << key
                << "' after its use silences this); keywords: "
                << demKeywords::list(valid).c_str() << endl;
            continue;
        }
        demKeywords::refuse(dict, context, key, best, typo, valid);
    }
}


//- dict after checkDemKeywords (no macros): for a constructor's initialiser
//  list, so that the check comes before any keyword is read and a misspelt
//  keyword is named as such, not as a missing one
inline const dictionary& checkedDemKeywords
(
    const dictionary& dict,
    const wordList& valid,
    const word& context
)
{
    checkDemKeywords(dict, valid, context, false);
    return dict;
}


inline void checkDemKeywordTypos
(
    const dictionary& dict,
    const wordList& valid,
    const word& context
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (key == "FoamFile" || valid.found(key)) continue;
        bool typo = false;
        const word best = demKeywords::closest(key, valid, typo);
        if (typo) demKeywords::refuse(dict, context, key, best, typo, valid);
    }
}

} // End namespace Foam

#endif
