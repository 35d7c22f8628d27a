/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demVoidFraction.H"
#include "processorPolyPatch.H"
#include "indexedOctree.H"
#include "treeDataCell.H"

#include <unordered_map>

#include <cmath>

Foam::wordList Foam::demVoidFraction::names()
{
    return wordList({"centre", "divided", "gaussian"});
}


Foam::demVoidFraction::demVoidFraction
(
    const fvMesh& mesh,
    const word& name,
    const scalar kernelRadius
)
:
    mesh_(mesh),
    model_(model::centre),
    kernelRadius_(kernelRadius)
{
    if (name == "centre") model_ = model::centre;
    else if (name == "divided") model_ = model::divided;
    else if (name == "gaussian") model_ = model::gaussian;
    else
    {
        FatalErrorInFunction
            << "Unknown void fraction model " << name << "; allowed: "
            << names() << exit(FatalError);
    }
    if (model_ == model::gaussian && !(kernelRadius_ > 0))
    {
        FatalErrorInFunction
            << "The gaussian void fraction needs kernelRadius > 0, got "
            << kernelRadius_ << exit(FatalError);
    }
}


bool Foam::demVoidFraction::addGaussian(const point& x, const label c0)
{
    // the cells around c0 whose centres lie within the kernel radius,
    // reached through face neighbours; raw weights V_c exp(-4.5 r^2/R^2)
    // (sigma = R/3). Returns whether the kernel touches a processor patch.
    const scalar R2 = sqr(kernelRadius_);
    const vectorField& C = mesh_.cellCentres();
    const scalarField& V = mesh_.cellVolumes();
    const labelListList& nbrs = mesh_.cellCells();
    const cellList& cells = mesh_.cells();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    const label nInternal = mesh_.nInternalFaces();
    bool cut = false;
    visited_.clear();
    front_.clear();
    front_.append(c0);
    visited_.insert(c0);
    for (label k = 0; k < front_.size(); ++k)
    {
        const label c = front_[k];
        const scalar r2 = magSqr(C[c] - x);
        if (k > 0 && r2 > R2) continue;   // outside: not taken, not expanded
        cell_.append(c);
        weight_.append(V[c]*std::exp(-4.5*r2/R2));
        for (const label n : nbrs[c])
        {
            if (visited_.insert(n)) front_.append(n);
        }
        if (Pstream::parRun() && !cut)
        {
            for (const label f : cells[c])
            {
                if (f >= nInternal && isA<processorPolyPatch>(patches[patches.whichPatch(f)]))
                {
                    cut = true;
                    break;
                }
            }
        }
    }
    return cut;
}


void Foam::demVoidFraction::sumOverProcessors
(
    const demProcessorExchange* exchange,
    const dem::demParticles& P,
    const std::vector<bool>& publish,
    const label nComp,
    std::vector<scalar>& values
)
{
    if (!Pstream::parRun()) return;
    if (!exchange)
    {
        FatalErrorInFunction
            << "A parallel run without the DEM processor exchange"
            << exit(FatalError);
    }
    exchange->sumOverHolders(P, publish, nComp, values);
}


void Foam::demVoidFraction::update
(
    const dem::demParticles& P,
    const dem::demPeriodicBox& periodic,
    const demProcessorExchange* exchange
)
{
    // positions wrapped into the periodic box: the kernel wraps only at its
    // list rebuilds, and a sample point beyond a periodic end lies in the
    // cells at the other end
    auto located = [&](dem::vec3 y)
    {
        periodic.wrap(y);
        return point(y[0], y[1], y[2]);
    };
    static const scalar s = 0.75/std::sqrt(3.0);
    static const vector offsets[nSamples] =
    {
        vector(0, 0, 0),
        vector(0.75, 0, 0), vector(-0.75, 0, 0), vector(0, 0.75, 0),
        vector(0, -0.75, 0), vector(0, 0, 0.75), vector(0, 0, -0.75),
        vector(s, s, s), vector(s, s, -s), vector(s, -s, s), vector(s, -s, -s),
        vector(-s, s, s), vector(-s, s, -s), vector(-s, -s, s), vector(-s, -s, -s)
    };

    // Raw weights in this processor's cells, for its own particles and for
    // the ghosts (halo copies) of the neighbours' particles: a kernel cut by
    // a processor boundary is completed by the other side's ghost, so that
    // the decomposed result equals the serial one
    start_.clear();
    cell_.clear();
    weight_.clear();
    start_.append(0);
    const std::size_t N = P.size();
    std::vector<scalar> sum(N, 0);
    std::vector<bool> publish(N, false);
    std::vector<label> centre(N, -1);
    // the cells of the last update are tried first, then the centre's cell
    // (for the other sample points), then the tree: a guess is taken only if
    // the point lies in it, so the cell found is the tree's
    std::unordered_map<dem::particleId, std::array<label, nSamples>> lastCells;
    lastCells.swap(lastCells_);
    lastCells_.reserve(N);
    auto findCell = [&](const point& y, const label guess, const label guess2)
    {
        if (guess >= 0 && mesh_.pointInCell(y, guess, polyMesh::CELL_TETS)) return guess;
        if (guess2 >= 0 && guess2 != guess && mesh_.pointInCell(y, guess2, polyMesh::CELL_TETS))
        {
            return guess2;
        }
        return bins_.mayContain(y) ? mesh_.findCell(y, polyMesh::CELL_TETS) : label(-1);
    };
    if (!bins_.built() || mesh_.changing()) bins_.build(mesh_);
    std::array<label, nSamples> none;
    none.fill(-1);
    for (std::size_t i = 0; i < N; ++i)
    {
        const point x = located(P.x[i]);
        const auto last = lastCells.find(P.id[i]);
        const std::array<label, nSamples>& guess =
            last == lastCells.end() ? none : last->second;
        std::array<label, nSamples>& found =
            lastCells_.emplace(P.id[i], none).first->second;
        const label c0 = findCell(x, guess[0], -1);
        centre[i] = c0;
        found[0] = c0;
        if (!P.ghost[i] && c0 < 0)
        {
            FatalErrorInFunction
                << "DEM particle origProcId " << dem::origProcOf(P.id[i])
                << " origId " << label(dem::origIdOf(P.id[i])) << " at "
                << x << " is outside the mesh of processor "
                << Pstream::myProcNo() << exit(FatalError);
        }
        const label first = cell_.size();
        if (model_ == model::centre)
        {
            if (!P.ghost[i])
            {
                cell_.append(c0);
                weight_.append(1);
            }
        }
        else if (model_ == model::gaussian)
        {
            label from = c0;
            if (from < 0)
            {
                // a ghost: start from this side's cell nearest to its centre
                const pointIndexHit h =
                    mesh_.cellTree().findNearest(x, sqr(kernelRadius_));
                if (h.hit()) from = h.index();
            }
            if (from >= 0)
            {
                const bool cut = addGaussian(x, from);
                if (P.ghost[i] && c0 < 0 && magSqr(mesh_.cellCentres()[from] - x) > sqr(kernelRadius_))
                {
                    // the nearest cell is outside the kernel: nothing here
                    cell_.setSize(first);
                    weight_.setSize(first);
                }
                publish[i] = P.ghost[i] || cut;
            }
        }
        else
        {
            // one raw weight per sample point found in this processor's cells
            for (int j = 0; j < nSamples; ++j)
            {
                const vector& o = offsets[j];
                const point xs =
                    located(P.x[i] + P.radius[i]*dem::vec3(o.x(), o.y(), o.z()));
                const label c = j == 0 ? c0 : findCell(xs, guess[j], c0);
                found[j] = c;
                if (c < 0) continue;
                label k = first;
                while (k < cell_.size() && cell_[k] != c) ++k;
                if (k == cell_.size())
                {
                    cell_.append(c);
                    weight_.append(0);
                }
                weight_[k] += 1;
            }
            publish[i] = P.ghost[i];
        }
        for (label k = first; k < cell_.size(); ++k) sum[i] += weight_[k];
        if (P.ghost[i] && cell_.size() == first) publish[i] = false;
        start_.append(cell_.size());
    }

    // totals over all processors, then normalised weights
    if (model_ != model::centre)
    {
        sumOverProcessors(exchange, P, publish, 1, sum);
    }
    for (std::size_t i = 0; i < N; ++i)
    {
        scalar total = model_ == model::centre ? 1 : sum[i];
        if (model_ == model::divided)
        {
            // sample points found on no processor (outside the mesh, e.g.
            // through a wall the particle overlaps) count for the centre
            // cell, which the owner holds
            const scalar missing = nSamples - sum[i];
            if (!P.ghost[i] && missing > 0.5)
            {
                label k = start_[i];
                while (k < start_[i + 1] && cell_[k] != centre[i]) ++k;
                weight_[k] += missing;   // the centre point is always local
            }
            total = nSamples;
        }
        for (label k = start_[i]; k < start_[i + 1]; ++k)
        {
            weight_[k] /= total;
        }
    }
}
