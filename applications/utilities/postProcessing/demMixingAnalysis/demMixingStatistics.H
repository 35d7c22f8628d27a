/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The statistics of demMixingAnalysis, on counts that every processor has
    already accumulated and that were summed over the processors (so the same
    numbers come out serial and parallel, and no particle is ever gathered).

    Counts of several species in several bins are stored flat,
    counts[bin*nSpecies + species], so that one reduce sums them all.

    Lacey mixing index (Lacey, P.M.C., "Developments in the theory of particle
    mixing", J. Appl. Chem. 4 (1954) 257-268), for species k against all
    others, over the sampling cells i with n_i >= nMin particles:
    \verbatim
        x_i   = n_ik/n_i                  local number fraction of k
        p     = sum n_ik / sum n_i        overall fraction of k (used cells)
        S^2   = sum n_i (x_i - p)^2 / sum n_i     (count-weighted variance)
        S0^2  = p (1 - p)                 fully segregated
        SR^2  = p (1 - p)/n_mean          fully random, n_mean = sum n_i/N_cells
        M     = (S0^2 - S^2)/(S0^2 - SR^2)
    \endverbatim
    The count weighting makes M = 0 exactly for pure cells of any size and
    E[S^2] = SR^2 for a random mixture. M is not clipped (noise gives values
    slightly outside [0, 1]); with fewer than two usable cells, or a species
    absent (p = 0 or 1), M is undefined and reported as NaN.

    Axial segregation index: the same weighted standard deviation taken over
    the axial bins (with n_b >= nMin), normalised by its segregated value:
        Is = sqrt(S_axial^2 / (p (1 - p)))
    0 for a mixture uniform along the axis, 1 when every axial bin holds one
    species only.

    End zones (the reference's "N6 near both ends"): the particles whose
    centre lies within w of either end of the axial range [0, L]. For species
    k, f_k = n_k(end)/n_k is compared with the fraction its centres would have
    if they were spread uniformly over the range a centre can reach,
    [d_k/2, L - d_k/2] (uniformEndFraction): endExcess_k = f_k/f_k,uniform is
    1 for no preference and > 1 for a species gathering at the ends, whatever
    its diameter (a large particle's centre cannot come as close to a plate).

    Cross-section angle: psi in (-pi, pi] about the axis, 0 straight down
    (against 'up'), positive toward the rising wall (bedAngle).

    Bedform spectrum: the amplitudes of the Fourier modes of a profile taken
    as periodic over the axial length (the pipe is periodic), so that
    h_j = a cos(2 pi m j/N + phi) gives amplitude a in mode m exactly.

SourceFiles
    (header only)
\*---------------------------------------------------------------------------*/

#ifndef demMixingStatistics_H
#define demMixingStatistics_H

#include "vector.H"
#include "scalarField.H"
#include "labelList.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace Foam
{
namespace demAnalysis
{

//- A cylindrical frame: axial coordinate s along a unit axis from an origin,
//  radial distance r from the axis, azimuth theta in [0, 2 pi) from e1
struct axisFrame
{
    vector origin = Zero;
    vector axis = vector(0, 0, 1);
    vector e1 = vector(1, 0, 0);
    vector e2 = vector(0, 1, 0);
    scalar length = 1;
    scalar radius = 1;

    //- Build from a direction (any length > 0) and an optional azimuth
    //  reference (its part normal to the axis is used; zero: automatic)
    void setAxis(const vector& direction, const vector& reference = Zero)
    {
        axis = direction/mag(direction);
        vector ref = reference - (reference & axis)*axis;
        if (mag(ref) < 1e-6*mag(reference) || mag(ref) < VSMALL)
        {
            // the global unit vector least aligned with the axis
            const vector ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
            ref = ex;
            if (mag(axis & ey) < mag(axis & ref)) ref = ey;
            if (mag(axis & ez) < mag(axis & ref)) ref = ez;
            ref -= (ref & axis)*axis;
        }
        e1 = ref/mag(ref);
        e2 = axis ^ e1;
    }

    scalar axial(const vector& x) const { return (x - origin) & axis; }

    scalar radial(const vector& x) const
    {
        const vector rel = x - origin;
        return mag(rel - (rel & axis)*axis);
    }

    scalar azimuth(const vector& x) const
    {
        const vector rel = x - origin;
        scalar t = std::atan2(rel & e2, rel & e1);
        if (t < 0) t += constant::mathematical::twoPi;
        return t;
    }
};


//- Bin of value in [lo, hi) split into n equal bins; hi itself goes to the
//  last bin; -1 outside
inline label binIndex(scalar value, scalar lo, scalar hi, label n)
{
    if (!(value >= lo) || value > hi) return -1;
    const label b = label(std::floor((value - lo)/(hi - lo)*n));
    return b >= n ? n - 1 : b;
}


//- Ring of radius r in [0, R] split into n rings of equal area
//  (boundaries R sqrt(j/n)); -1 outside
inline label equalAreaRing(scalar r, scalar R, label n)
{
    if (r > R || r < 0) return -1;
    return binIndex(sqr(r/R), 0, 1, n);
}


//- The result of a variance-based index
struct indexResult
{
    scalar value = std::numeric_limits<scalar>::quiet_NaN();
    scalar S2 = 0;          //!< count-weighted variance of the local fraction
    scalar S02 = 0;         //!< segregated variance p(1-p)
    scalar SR2 = 0;         //!< random variance p(1-p)/n_mean
    scalar p = 0;           //!< overall fraction in the used cells
    scalar meanPerCell = 0; //!< n_mean
    label nCells = 0;       //!< cells with at least nMin particles
};


//- Count-weighted variance of species k's fraction over the cells with at
//  least nMin particles; counts[cell*nSpecies + species]
inline indexResult fractionVariance
(
    const scalarField& counts,
    label nSpecies,
    label k,
    scalar nMin
)
{
    indexResult r;
    const label nCells = counts.size()/nSpecies;
    scalar nAll = 0, nK = 0;
    for (label c = 0; c < nCells; ++c)
    {
        scalar n = 0;
        for (label s = 0; s < nSpecies; ++s) n += counts[c*nSpecies + s];
        if (n < nMin || n <= 0) continue;
        ++r.nCells;
        nAll += n;
        nK += counts[c*nSpecies + k];
    }
    if (r.nCells == 0) return r;
    r.p = nK/nAll;
    r.meanPerCell = nAll/r.nCells;
    scalar sum = 0;
    for (label c = 0; c < nCells; ++c)
    {
        scalar n = 0;
        for (label s = 0; s < nSpecies; ++s) n += counts[c*nSpecies + s];
        if (n < nMin || n <= 0) continue;
        sum += n*sqr(counts[c*nSpecies + k]/n - r.p);
    }
    r.S2 = sum/nAll;
    r.S02 = r.p*(1 - r.p);
    r.SR2 = r.S02/r.meanPerCell;
    return r;
}


//- Lacey's mixing index of species k (see the header)
inline indexResult laceyIndex
(
    const scalarField& counts,
    label nSpecies,
    label k,
    scalar nMin
)
{
    indexResult r = fractionVariance(counts, nSpecies, k, nMin);
    if (r.nCells >= 2 && r.S02 > 0 && r.S02 - r.SR2 > 0)
    {
        r.value = (r.S02 - r.S2)/(r.S02 - r.SR2);
    }
    return r;
}


//- Axial segregation index of species k over axial-bin counts (see header)
inline indexResult segregationIndex
(
    const scalarField& axialCounts,
    label nSpecies,
    label k,
    scalar nMin
)
{
    indexResult r = fractionVariance(axialCounts, nSpecies, k, nMin);
    if (r.nCells >= 1 && r.S02 > 0)
    {
        r.value = std::sqrt(r.S2/r.S02);
    }
    return r;
}


//- Weighted percentile threshold from a count of values <= t (a monotone
//  function, e.g. reduced over processors): the smallest t in [lo, hi] with
//  countBelow(t) >= q*nTotal, found by bisection to tol
template<class CountFunction>
scalar bisectPercentile
(
    CountFunction countBelow,
    scalar lo,
    scalar hi,
    scalar q,
    scalar nTotal,
    scalar tol
)
{
    const scalar target = std::ceil(q*nTotal - 1e-9);
    if (countBelow(lo) >= target) return lo;
    for (int it = 0; it < 200 && hi - lo > tol; ++it)
    {
        const scalar mid = 0.5*(lo + hi);
        if (countBelow(mid) >= target) hi = mid; else lo = mid;
    }
    return hi;
}

//- Fraction of a species' centres within w of either end of [0, L] when
//  spread uniformly over their reachable range [d/2, L - d/2]
inline scalar uniformEndFraction(scalar w, scalar d, scalar L)
{
    const scalar reach = L - d;
    if (!(reach > 0)) return std::numeric_limits<scalar>::quiet_NaN();
    const scalar inZone = 2*std::max(scalar(0), std::min(w, L/2) - d/2);
    return std::min(scalar(1), inZone/reach);
}


//- Is s in an end zone of width w of [0, L]?
inline bool inEndZone(scalar s, scalar w, scalar L)
{
    return (s >= 0 && s <= w) || (s <= L && s >= L - w);
}


//- Angle of x in the cross-section: 0 at the bottom (against up), positive
//  toward 'rising'; up and rising need not be normal to the axis (their
//  parts normal to it are used), in (-pi, pi]
inline scalar bedAngle
(
    const axisFrame& f,
    const vector& x,
    const vector& up,
    const vector& rising
)
{
    const vector rel = x - f.origin;
    const vector r = rel - (rel & f.axis)*f.axis;
    vector down = -(up - (up & f.axis)*f.axis);
    down /= mag(down);
    vector side = rising - (rising & f.axis)*f.axis - (rising & down)*down;
    side /= mag(side);
    return std::atan2(r & side, r & down);
}


//- Amplitudes a_m, m = 0..N/2, of the discrete Fourier modes of a periodic
//  profile h (a_0: the mean; a_m = 2|H_m|/N, the Nyquist mode |H_m|/N)
inline scalarField profileSpectrum(const scalarField& h)
{
    const label N = h.size();
    scalarField a(N/2 + 1, 0);
    for (label m = 0; m <= N/2; ++m)
    {
        scalar re = 0, im = 0;
        for (label j = 0; j < N; ++j)
        {
            const scalar phase = constant::mathematical::twoPi*m*j/N;
            re += h[j]*std::cos(phase);
            im -= h[j]*std::sin(phase);
        }
        const bool single = (m == 0) || (2*m == N);
        a[m] = (single ? 1 : 2)*std::sqrt(re*re + im*im)/N;
    }
    return a;
}

} // End namespace demAnalysis
} // End namespace Foam

#endif
