/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Start-up stability analysis: the contact duration t_c of every species
    pair and every wall-material/species pair (smallest particles of the size
    range), the shortest one, and the largest allowed time step
    dt_max = t_c,min/ratio.
      linear:  t_c = pi/sqrt(kn/m* - (eta_n/2m*)^2)
      Hertz:   t_c = 2.86827 (m*^2/(R* E*^2 v_c))^(1/5)   (v_c: characteristic
               impact velocity of the species table)
\*---------------------------------------------------------------------------*/
#ifndef demStability_H
#define demStability_H

#include "demContactModels.H"
#include "demSpecies.H"

#include <string>
#include <vector>

namespace Foam
{
namespace dem
{

struct stabilityEntry
{
    std::string pair;
    double tc;
};

struct stabilityReport
{
    std::vector<stabilityEntry> entries;
    double tcMin = 0;
    std::string pairMin;
    double ratio = 10;
    double dtMax = 0;      //!< tcMin/ratio
    double dt = 0;         //!< requested step
    int nSubSteps = 1;     //!< sub-steps per requested step

    //- Multi-line human-readable summary
    std::string summary() const;
};

//- Analyse; with wallMaterialsUsed empty all wall materials count
stabilityReport analyseStability
(
    const demSpeciesTable& table,
    contactModelType model,
    double ratio,
    const std::vector<int>& wallMaterialsUsed = std::vector<int>()
);

//- Check dt: throws stabilityError, or sets nSubSteps when autoSubStep
void checkTimeStep(stabilityReport& r, double dt, bool autoSubStep);

} // namespace dem
} // namespace Foam

#endif
