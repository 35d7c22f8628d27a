/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demCellBins.H"
#include "boundBox.H"

#include <algorithm>
#include <cmath>

Foam::demCellBins::demCellBins()
:
    origin_(Zero),
    invSize_(Zero),
    nx_(0),
    ny_(0),
    nz_(0),
    noCells_(false),
    occupied_()
{}


void Foam::demCellBins::build(const polyMesh& mesh)
{
    const pointField& pts = mesh.points();
    const labelListList& cellPts = mesh.cellPoints();
    const label nCells = mesh.nCells();
    occupied_.clear();
    nx_ = ny_ = nz_ = 0;
    noCells_ = nCells == 0;
    if (noCells_) return;
    boundBox all(pts, false);
    const scalar widen = 1e-6*mag(all.span());
    all.inflate(2e-6);   // relative: the grid holds every widened cell box
    const vector span = all.span();
    // bins of about a quarter of the mean cell size, at most 2^21 in all
    const scalar meanCell = std::cbrt(mag(span.x()*span.y()*span.z())/nCells);
    scalar h = 0.25*std::max(meanCell, 1e-300);
    const double maxBins = double(1 << 21);
    auto count = [&](scalar s) { return std::max(1.0, std::ceil(s/h)); };
    while (count(span.x())*count(span.y())*count(span.z()) > maxBins) h *= 1.25;
    nx_ = label(count(span.x()));
    ny_ = label(count(span.y()));
    nz_ = label(count(span.z()));
    origin_ = all.min();
    invSize_ = vector(nx_/max(span.x(), VSMALL), ny_/max(span.y(), VSMALL), nz_/max(span.z(), VSMALL));
    occupied_.assign(std::size_t(nx_)*ny_*nz_, 0);
    auto bin = [&](scalar x, scalar o, scalar inv, label n)
    {
        return std::min(n - 1, std::max(label(0), label(std::floor((x - o)*inv))));
    };
    for (label c = 0; c < nCells; ++c)
    {
        boundBox bb(pts, cellPts[c], false);
        bb.min() -= vector::uniform(widen);
        bb.max() += vector::uniform(widen);
        const label i0 = bin(bb.min().x(), origin_.x(), invSize_.x(), nx_);
        const label i1 = bin(bb.max().x(), origin_.x(), invSize_.x(), nx_);
        const label j0 = bin(bb.min().y(), origin_.y(), invSize_.y(), ny_);
        const label j1 = bin(bb.max().y(), origin_.y(), invSize_.y(), ny_);
        const label k0 = bin(bb.min().z(), origin_.z(), invSize_.z(), nz_);
        const label k1 = bin(bb.max().z(), origin_.z(), invSize_.z(), nz_);
        for (label k = k0; k <= k1; ++k)
        {
            for (label j = j0; j <= j1; ++j)
            {
                std::uint8_t* row = &occupied_[(std::size_t(k)*ny_ + j)*nx_];
                std::fill(row + i0, row + i1 + 1, std::uint8_t(1));
            }
        }
    }
}


bool Foam::demCellBins::mayContain(const point& p) const
{
    if (nx_ == 0) return !noCells_;   // not built: no answer
    const scalar fx = (p.x() - origin_.x())*invSize_.x();
    const scalar fy = (p.y() - origin_.y())*invSize_.y();
    const scalar fz = (p.z() - origin_.z())*invSize_.z();
    // not a number: searched, as before (tested without raising FE_INVALID)
    if (!std::isfinite(fx) || !std::isfinite(fy) || !std::isfinite(fz)) return true;
    if (fx < 0 || fy < 0 || fz < 0 || fx >= nx_ || fy >= ny_ || fz >= nz_) return false;
    return occupied_[(std::size_t(fz)*ny_ + std::size_t(fy))*nx_ + std::size_t(fx)] != 0;
}
