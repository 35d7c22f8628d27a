/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The entries of constant/demCloudProperties that the selected models do
    not use, reported once at start-up (not fatal: a case may keep E beside
    kn on purpose, so that it can switch to hertzMindlin).

    What each law reads (src/demCloud/kernel/species/demSpecies.C derive(),
    contact/demContactModels.H, contact/demRollingModels.H,
    stability/demStability.C):
      linearSpringDashpot  kn of the pair: the harmonic mean of both species'
                           kn, a wall pair's wallPairs kn, else the wall's,
                           else the species'; only a pair without any kn
                           derives it from E* and characteristicVelocity.
                           kt = 4 kn G* over E*: nu always, E only through the
                           ratio of two partners of different nu.
      hertzMindlin         E*, G* (E, nu), characteristicVelocity (t_c);
                           never kn (the rolling spring takes 2 E* a).
      rollingModel none    no muR anywhere; rollingDampingRatio only epsd.
      wallPairRule         wall: the wall's e, mu, muR; species: the
                           species'; mean: both; a wallPairs entry wins.
      rigid wall           its E and nu drop out (E* = E_p/(1-nu_p^2)).
      skin > 0             replaces skinFactor.
      serial run           haloWidth, checkParticlesEveryStep unused.
      walls entry          (demWallPatches.C) motion fixed: no U, omega,
                           revolutionsPerSecond, startTime; translating: U
                           and startTime only; rotating: origin, axis, omega
                           or revolutionsPerSecond, startTime. Geometry
                           patch: none of its own; cylinder: origin, axis,
                           radius; plane: point, normal.
      voidFraction         coupling/kernelRadius: gaussian only (reported
                           by demFluidCoupling, where the model is chosen).

SourceFiles
    demUnusedEntries.C
\*---------------------------------------------------------------------------*/

#ifndef demUnusedEntries_H
#define demUnusedEntries_H

#include "dictionary.H"
#include "demSpecies.H"
#include "demContactModels.H"

#include <string>
#include <vector>

namespace Foam
{

//- An entry given in the dictionary that the selected models do not use
struct demUnusedEntry
{
    std::string scope;      //!< "" (top level), "species N3", "walls drumWall", ...
    std::string keyword;
    std::string reason;     //!< the model choice that leaves it unused
};

//- The unused entries of cloudDict, for the models of table (its species,
//  wall materials and contact options, as read from cloudDict) and model
std::vector<demUnusedEntry> findDemUnusedEntries
(
    const dictionary& cloudDict,
    const dem::demSpeciesTable& table,
    dem::contactModelType model,
    bool parallel
);

//- One Info line per unused entry, naming the file, the species or wall
//  material, the keyword and the model that leaves it unused
void reportDemUnusedEntries
(
    const dictionary& cloudDict,
    const word& cloudName,
    const std::vector<demUnusedEntry>& unused
);

} // End namespace Foam

#endif
