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
      (e = 0, critically damped: the undamped half period pi sqrt(m* / kn))

    and the stability limit of the explicit dashpots of every contact mode:
      normal      k = kn, m = m*, eta = eta_n
      tangential  k = kt, m = 2/7 m* (the contact point of a sphere moves
                  under F_t through its translation and its spin), eta = eta_t
      rolling     k = k_r, m = I_r, eta = C_r (EPSD only)
    (Hertz: the stiffnesses at the maximum overlap of the characteristic
    impact). A packed particle with C contacts sees C times the stiffness and
    damping of one; the velocity Verlet scheme with an explicit dashpot is
    stable while w dt < 2 (sqrt(1 + zeta^2) - zeta) with w = sqrt(C k/m),
    zeta = C eta/(2 sqrt(C k m)), so
      dt_stab = 2 (sqrt(1 + C zeta1^2) - sqrt(C) zeta1)/(sqrt(C) w1)
    (w1, zeta1: one contact). dt_max = min(t_c,min/ratio, dt_stab,min).
    C = coordinationNumber (default 1: the single contact; about 6 bounds a
    dense packing, at the price of 1.5-2.5x more sub-steps for e <= 0.5).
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
    double dtStab = 0;     //!< explicit stability limit of its stiffest mode
    std::string mode;      //!< normal | tangential | rolling
};

struct stabilityReport
{
    std::vector<stabilityEntry> entries;
    double tcMin = 0;
    std::string pairMin;
    double ratio = 10;
    double coordination = 1;
    double dtStabMin = 0;  //!< smallest dashpot stability limit
    std::string stabPairMin;
    std::string stabModeMin;
    double dtMax = 0;      //!< min(tcMin/ratio, dtStabMin)
    double dt = 0;         //!< requested step
    int nSubSteps = 1;     //!< sub-steps per requested step

    //- Multi-line human-readable summary
    std::string summary() const;
};

//- Analyse the pairs that can touch: with wallMaterialsUsed empty all wall
//  materials count; with speciesUsed empty (or naming none) all species
//  count, else only the pairs of species marked true (a species listed but
//  without particles or injection has no contacts to resolve)
stabilityReport analyseStability
(
    const demSpeciesTable& table,
    contactModelType model,
    double ratio,
    const std::vector<int>& wallMaterialsUsed = std::vector<int>(),
    double coordinationNumber = 1,
    const std::vector<bool>& speciesUsed = std::vector<bool>()
);

//- Stability limit of velocity Verlet with an explicit dashpot for a mode
//  (k, m, eta) with C contacts at once (see above)
double dashpotStabilityLimit(double k, double m, double eta, double C);

//- Check dt: throws stabilityError, or sets nSubSteps when autoSubStep
void checkTimeStep(stabilityReport& r, double dt, bool autoSubStep);

} // namespace dem
} // namespace Foam

#endif
