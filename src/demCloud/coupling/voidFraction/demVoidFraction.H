/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The kernel that maps particles to cells: for each particle a list of
    (cell, weight) with weights summing to 1. It gives, with the same weights,
    the solid volume of each cell (1 - alphac = sum_i w_ic V_i / V_c), the
    fluid velocity a particle sees (sum_c w_ic U_c) and the share of each
    particle force a cell's fluid receives (sum_i w_ic F_i / V_c), so that
    particle volume and exchanged momentum are conserved exactly.

    centre   all of a particle in the cell of its centre
    divided  15 sample points (the centre, 6 on the axes and 8 on the
             diagonals at 0.75 r) each carrying 1/15 of the particle: smooth
             when a cell is not much larger than a particle. A sample point
             outside the mesh counts for the centre's cell.
    gaussian every cell whose centre lies within kernelRadius R of the
             particle centre (reached through face neighbours on this
             processor), weight V_c exp(-4.5 r^2/R^2) normalised: for cells
             as small as or smaller than the particles, where the other two
             put a particle's volume into too few cells (the liquid fraction
             then jumps between 1 and its minimum as particles move, and the
             continuity equation turns those jumps into spurious liquid
             velocities). R of about 1.5-3 particle diameters is typical;
             cyclic boundaries cut the kernel (one-sided, conserved).

    In parallel a kernel that reaches across a processor boundary is
    completed there through the particle's ghost (the halo is at least a
    diameter plus the skin, so the divided kernel is always covered; a
    gaussian kernel radius beyond the halo width is cut there).

SourceFiles
    demVoidFraction.C
\*---------------------------------------------------------------------------*/

#ifndef demVoidFraction_H
#define demVoidFraction_H

#include "fvMesh.H"
#include "DynamicList.H"
#include "HashSet.H"

#include <array>
#include <unordered_map>
#include "demParticles.H"
#include "demNeighbourSearch.H"
#include "demProcessorExchange.H"
#include "demCellBins.H"

namespace Foam
{

class demVoidFraction
{
public:

    enum class model { centre, divided, gaussian };

private:

    const fvMesh& mesh_;
    model model_;

    //- CSR lists of the last update: particle i has entries
    //  start_[i] .. start_[i+1]-1 of cell_ and weight_
    DynamicList<label> start_;
    DynamicList<label> cell_;
    DynamicList<scalar> weight_;

    //- Gaussian kernel radius [m] (gaussian only)
    scalar kernelRadius_;

    //- Number of sample points of the divided model (centre first)
    static constexpr int nSamples = 15;

    //- Cells of each particle's sample points (ghosts included) at the last
    //  update, -1 where none was found here: the first guesses of the next
    //  (a particle moves less than a cell per fluid step, and a tree search
    //  costs many point-in-cell tests)
    std::unordered_map<dem::particleId, std::array<label, nSamples>> lastCells_;

    //- The bins no cell reaches: points there are outside this processor's
    //  cells without a tree search (a ghost's samples beyond the processor
    //  boundary)
    demCellBins bins_;

    //- Work lists of the gaussian search
    DynamicList<label> front_;
    labelHashSet visited_;

    //- Append the raw gaussian entries of a particle at x from cell c0;
    //  true when the kernel reaches a processor patch
    bool addGaussian(const point& x, label c0);

public:

    //- kernelRadius: used (and required > 0) by gaussian only
    demVoidFraction(const fvMesh& mesh, const word& modelName, scalar kernelRadius = 0);

    static wordList names();

    //- Locate every particle, positions wrapped into the periodic box. Own
    //  particles and ghosts both get the entries of this processor's cells
    //  (a ghost's part of a kernel cut by a processor boundary; none with
    //  centre), with weights normalised over all processors, so that the
    //  decomposed fields equal the serial ones. FatalError for an own
    //  particle whose centre is outside this processor's cells
    //  (exchange: the cloud's, nullptr in serial)
    void update
    (
        const dem::demParticles& P,
        const dem::demPeriodicBox& periodic,
        const demProcessorExchange* exchange
    );

    model kernel() const { return model_; }

    //- In parallel: add to values[nComp*i + k] of every particle i (own or
    //  ghost) what the other processors published for the same particle;
    //  each processor publishes the particles marked in 'publish'. Only the
    //  processors holding the particle talk, through the exchange's ghost
    //  routes (demProcessorExchange::sumOverHolders); nothing in serial
    static void sumOverProcessors
    (
        const demProcessorExchange* exchange,
        const dem::demParticles& P,
        const std::vector<bool>& publish,
        label nComp,
        std::vector<scalar>& values
    );

    label begin(label i) const { return start_[i]; }
    label end(label i) const { return start_[i + 1]; }
    label cell(label k) const { return cell_[k]; }
    scalar weight(label k) const { return weight_[k]; }
};

} // End namespace Foam

#endif
