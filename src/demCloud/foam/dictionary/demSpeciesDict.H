/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Reads the particle species of constant/demCloudProperties into the DEM
    kernel's parameter structs. Every impossible value is a FatalIOError that
    names the file, the keyword, the value and the allowed range.

    \verbatim
    species
    {
        N3                          // species name
        {
            diameter    3.3e-3;     // [m] > 0 (mono-sized), or
            // diameterRange (3.0e-3 3.6e-3);   uniform size distribution
            density     1140;       // [kg/m3] > 0
            E           5.0e4;      // Young's modulus [Pa] > 0
            nu          0.46;       // Poisson ratio, -1 < nu < 0.5
            e           0.77;       // restitution, 0 < e <= 1
            mu          0.4;        // Coulomb friction >= 0
            kn          100;        // optional linear normal stiffness [N/m] > 0
        }
    }
    \endverbatim

SourceFiles
    demSpeciesDict.C
\*---------------------------------------------------------------------------*/

#ifndef demSpeciesDict_H
#define demSpeciesDict_H

#include "dictionary.H"
#include "HashTable.H"
#include "demSpecies.H"
#include "demKeywordCheck.H"

#include <vector>

namespace Foam
{

//- One species from its sub-dictionary (validated)
dem::speciesParams readDemSpecies(const dictionary& dict);

//- All species of the 'species' sub-dictionary, in the order they appear
std::vector<dem::speciesParams> readDemSpeciesList(const dictionary& cloudDict);

//- A positive scalar entry, or a FatalIOError naming keyword and range
scalar readPositiveScalar(const dictionary& dict, const word& keyword);

//- The contact-law options of demCloudProperties: tangentialDamping,
//  clipNormalForce, rollingModel, rollingDampingRatio, wallPairRule
dem::contactOptions readDemContactOptions(const dictionary& cloudDict);

//- Optional 'wallPairs' table: <wall material>-<species> { e; mu; muR; kn; }
//  replacing the wallPairRule for that pair
void readDemWallPairTable
(
    const dictionary& cloudDict,
    const HashTable<label>& wallMaterials,
    dem::demSpeciesTable& table
);

} // End namespace Foam

#endif
