/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demVoidFraction.H"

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


void Foam::demVoidFraction::addGaussian(const point& x, const label c0)
{
    // the cells around c0 whose centres lie within the kernel radius,
    // reached through face neighbours; weights V_c exp(-4.5 r^2/R^2)
    // (sigma = R/3), normalised to 1
    const scalar R2 = sqr(kernelRadius_);
    const vectorField& C = mesh_.cellCentres();
    const scalarField& V = mesh_.cellVolumes();
    const labelListList& nbrs = mesh_.cellCells();
    const label first = cell_.size();
    visited_.clear();
    front_.clear();
    front_.append(c0);
    visited_.insert(c0);
    scalar sum = 0;
    for (label k = 0; k < front_.size(); ++k)
    {
        const label c = front_[k];
        const scalar r2 = magSqr(C[c] - x);
        if (c != c0 && r2 > R2) continue;   // outside: not taken, not expanded
        const scalar w = V[c]*std::exp(-4.5*r2/R2);
        cell_.append(c);
        weight_.append(w);
        sum += w;
        for (const label n : nbrs[c])
        {
            if (visited_.insert(n)) front_.append(n);
        }
    }
    for (label k = first; k < cell_.size(); ++k)
    {
        weight_[k] /= sum;
    }
}


void Foam::demVoidFraction::update
(
    const dem::demParticles& P,
    const dem::demPeriodicBox& periodic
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
    static const vector offsets[15] =
    {
        vector(0, 0, 0),
        vector(0.75, 0, 0), vector(-0.75, 0, 0), vector(0, 0.75, 0),
        vector(0, -0.75, 0), vector(0, 0, 0.75), vector(0, 0, -0.75),
        vector(s, s, s), vector(s, s, -s), vector(s, -s, s), vector(s, -s, -s),
        vector(-s, s, s), vector(-s, s, -s), vector(-s, -s, s), vector(-s, -s, -s)
    };

    start_.clear();
    cell_.clear();
    weight_.clear();
    start_.append(0);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (!P.ghost[i])
        {
            const point x = located(P.x[i]);
            const label c0 = mesh_.findCell(x, polyMesh::CELL_TETS);
            if (c0 < 0)
            {
                FatalErrorInFunction
                    << "DEM particle origProcId " << dem::origProcOf(P.id[i])
                    << " origId " << label(dem::origIdOf(P.id[i])) << " at "
                    << x << " is outside the mesh of processor "
                    << Pstream::myProcNo() << exit(FatalError);
            }
            if (model_ == model::centre)
            {
                cell_.append(c0);
                weight_.append(1);
            }
            else if (model_ == model::gaussian)
            {
                addGaussian(x, c0);
            }
            else
            {
                const label first = cell_.size();
                for (const vector& o : offsets)
                {
                    const point xs =
                        located(P.x[i] + P.radius[i]*dem::vec3(o.x(), o.y(), o.z()));
                    label c = o == vector::zero ? c0 : mesh_.findCell(xs, polyMesh::CELL_TETS);
                    if (c < 0) c = c0;
                    // merge repeated cells of this particle
                    label k = first;
                    while (k < cell_.size() && cell_[k] != c) ++k;
                    if (k == cell_.size())
                    {
                        cell_.append(c);
                        weight_.append(0);
                    }
                    weight_[k] += 1.0/15.0;
                }
            }
        }
        start_.append(cell_.size());
    }
}
