/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demNeighbourSearch.H"
#include "demErrors.H"

#include <algorithm>
#include <cmath>
#include <numeric>

void Foam::dem::demNeighbourSearch::build
(
    const demParticles& p,
    double skin,
    const demPeriodicBox& box,
    std::vector<demPairSlot>& pairs,
    bool ordered
)
{
    const std::size_t N = p.size();
    const std::size_t lastCount = pairs.size();
    pairs.clear();

    // storage indices ordered by (order key, stable id): the sums' order
    const std::uint32_t* __restrict key = p.orderKey.data();
    const particleId* __restrict pid = p.id.data();
    const auto before = [key, pid](std::uint32_t i, std::uint32_t j)
    {
        return key[i] < key[j] || (key[i] == key[j] && pid[i] < pid[j]);
    };
    idOrder_.resize(N);
    std::iota(idOrder_.begin(), idOrder_.end(), 0u);
    bool sorted = true;
    for (std::uint32_t i = 1; i < N && sorted; ++i)
    {
        sorted = before(i - 1, i);
    }
    if (!sorted)
    {
        std::sort(idOrder_.begin(), idOrder_.end(), before);
    }
    if (N == 0) return;

    double rmax = 0;
    vec3 lo = p.x[0], hi = p.x[0];
    for (std::size_t i = 0; i < N; ++i)
    {
        rmax = std::max(rmax, p.radius[i]);
        lo = lo.cwiseMin(p.x[i]);
        hi = hi.cwiseMax(p.x[i]);
    }
    double h = 2*rmax + skin;
    vec3 L;
    for (int k = 0; k < 3; ++k)
    {
        if (box.periodic[k])
        {
            lo[k] = box.lo[k];
            hi[k] = box.hi[k];
        }
        L[k] = std::max(hi[k] - lo[k], 1e-12*h);
    }
    // limit the number of cells for sparse systems
    const double maxCells = std::max(27.0, 4.0*double(N));
    vec3 cs;
    for (int iter = 0; iter < 64; ++iter)
    {
        double total = 1;
        for (int k = 0; k < 3; ++k)
        {
            n_[k] = std::max(1, int(std::floor(L[k]/h)));
            n_[k] = std::min(n_[k], 1 << 20);
            total *= n_[k];
        }
        if (total <= maxCells) break;
        h *= 1.25;
    }
    for (int k = 0; k < 3; ++k)
    {
        if (box.periodic[k] && n_[k] < 3)
        {
            throw parameterError
            (
                "periodic box length",
                L[k],
                ">= 3 (2 r_max + skin) = " + toString(3*(2*rmax + skin)),
                "direction " + std::to_string(k)
            );
        }
        cs[k] = box.periodic[k] ? L[k]/n_[k] : std::max(L[k]/n_[k], h);
    }
    cellSize_ = h;
    lo_ = lo;

    const std::size_t nc = std::size_t(n_[0])*n_[1]*n_[2];
    cellStart_.assign(nc + 1, 0);
    cellOf_.resize(N);
    std::vector<std::array<int, 3>> cijk(N);
    for (std::size_t i = 0; i < N; ++i)
    {
        std::array<int, 3> c;
        for (int k = 0; k < 3; ++k)
        {
            int ck = int(std::floor((p.x[i][k] - lo[k])/cs[k]));
            c[k] = std::min(std::max(ck, 0), n_[k] - 1);
        }
        cijk[i] = c;
        const std::uint32_t ci = std::uint32_t((std::size_t(c[2])*n_[1] + c[1])*n_[0] + c[0]);
        cellOf_[i] = ci;
        ++cellStart_[ci + 1];
    }
    for (std::size_t c = 0; c < nc; ++c) cellStart_[c + 1] += cellStart_[c];
    cellParticles_.resize(N);
    {
        std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
        for (std::uint32_t k = 0; k < N; ++k)
        {
            const std::uint32_t i = k;
            cellParticles_[fill[cellOf_[i]]++] = i;
        }
    }

    const vec3 Lp = box.length();
    // room for 7 slots per particle, or the last build's count and an
    // eighth: a list that outgrows its room doubles it (push_back), so the
    // room follows the count instead of the doublings
    pairs.reserve(std::max(std::size_t(7)*N, lastCount + lastCount/8));
    // o (the row's particle) in increasing (key, id) (ordered; the storage
    // order if that is sorted) or in storage order, with the partners that
    // come after it; the pair is stored with a = the lower stable id (the
    // contact's orientation does not depend on the keys)
    for (std::uint32_t k = 0; k < N; ++k)
    {
        const std::uint32_t a = ordered ? idOrder_[k] : k;
        const std::size_t first = pairs.size();
        const particleId ida = p.id[a];
        const std::uint32_t keya = key[a];
        const vec3& xa = p.x[a];
        const double ra = p.radius[a];
        const bool ga = p.ghost[a] != 0;
        for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
            const int d[3] = {dx, dy, dz};
            int c[3];
            std::int8_t s[3] = {0, 0, 0};
            bool skip = false;
            for (int q = 0; q < 3; ++q)
            {
                c[q] = cijk[a][q] + d[q];
                if (c[q] < 0 || c[q] >= n_[q])
                {
                    if (!box.periodic[q]) { skip = true; break; }
                    s[q] = c[q] < 0 ? -1 : 1;
                    c[q] -= s[q]*n_[q];
                }
            }
            if (skip) continue;
            const std::size_t ci = (std::size_t(c[2])*n_[1] + c[1])*n_[0] + c[0];
            const vec3 shift(s[0]*Lp[0], s[1]*Lp[1], s[2]*Lp[2]);
            for (std::uint32_t m = cellStart_[ci]; m < cellStart_[ci + 1]; ++m)
            {
                const std::uint32_t b = cellParticles_[m];
                if (key[b] < keya || (key[b] == keya && p.id[b] <= ida)) continue;
                if (ga && p.ghost[b]) continue;
                const double R = ra + p.radius[b] + skin;
                const vec3 dd = xa - p.x[b] - shift;
                if (dd.squaredNorm() < R*R)
                {
                    demPairSlot sl;
                    const bool aLower = ida < p.id[b];
                    sl.a = aLower ? a : b;
                    sl.b = aLower ? b : a;
                    const std::int8_t sg = aLower ? 1 : -1;
                    sl.shift = {{std::int8_t(sg*s[0]), std::int8_t(sg*s[1]), std::int8_t(sg*s[2])}};
                    sl.hasHist = 0;
                    pairs.push_back(sl);
                }
            }
        }
        if (ordered)
        {
            // the partners of a in increasing (key, id) (a handful: insertion
            // sort); the partner of slot q is the one of its two that is not a
            const auto partner = [&](const demPairSlot& sl) { return sl.a == a ? sl.b : sl.a; };
            for (std::size_t q = first + 1; q < pairs.size(); ++q)
            {
                const demPairSlot sl = pairs[q];
                const std::uint32_t c = partner(sl);
                std::size_t j = q;
                while (j > first && before(c, partner(pairs[j - 1])))
                {
                    pairs[j] = pairs[j - 1];
                    --j;
                }
                pairs[j] = sl;
            }
        }
    }
}

namespace
{
std::uint64_t spread3(std::uint64_t v)
{
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffull;
    v = (v | v << 16) & 0x1f0000ff0000ffull;
    v = (v | v << 8) & 0x100f00f00f00f00full;
    v = (v | v << 4) & 0x10c30c30c30c30c3ull;
    v = (v | v << 2) & 0x1249249249249249ull;
    return v;
}
} // namespace

std::vector<std::size_t> Foam::dem::spatialOrder(const demParticles& p, double h)
{
    const std::size_t N = p.size();
    std::vector<std::size_t> perm(N);
    if (N == 0) return perm;
    vec3 lo = p.x[0];
    for (std::size_t i = 1; i < N; ++i) lo = lo.cwiseMin(p.x[i]);
    std::vector<std::pair<std::uint64_t, std::size_t>> key(N);
    for (std::size_t i = 0; i < N; ++i)
    {
        std::uint64_t m = 0;
        for (int q = 0; q < 3; ++q)
        {
            const double c = std::floor((p.x[i][q] - lo[q])/h);
            const std::uint64_t ci = c < 0 ? 0 : std::min<std::uint64_t>(std::uint64_t(c), 0x1fffff);
            m |= spread3(ci) << q;
        }
        key[i] = {m, i};
    }
    std::sort(key.begin(), key.end());
    for (std::size_t i = 0; i < N; ++i) perm[i] = key[i].second;
    return perm;
}

std::size_t Foam::dem::demNeighbourSearch::memoryBytes() const
{
    return (cellStart_.capacity() + cellParticles_.capacity() + cellOf_.capacity()
        + idOrder_.capacity())*sizeof(std::uint32_t);
}
