/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demVoidFraction.H"

Foam::wordList Foam::demVoidFraction::names()
{
    return wordList({"centre", "divided"});
}


Foam::demVoidFraction::demVoidFraction(const fvMesh& mesh, const word& name)
:
    mesh_(mesh),
    model_(model::centre)
{
    if (name == "centre") model_ = model::centre;
    else if (name == "divided") model_ = model::divided;
    else
    {
        FatalErrorInFunction
            << "Unknown void fraction model " << name << "; allowed: "
            << names() << exit(FatalError);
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
