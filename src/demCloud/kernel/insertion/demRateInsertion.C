/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demRateInsertion.H"
#include "demErrors.H"
#include "demSystem.H"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace
{

using Foam::dem::vec3;

// splitmix64's finaliser: a bijective mix of 64 bits
inline std::uint64_t mix64(std::uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30))*0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27))*0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// A uniform number in [0, 1) for (seed, request, stream): 53 bits
inline double uniform01(std::uint64_t seed, std::uint64_t k, std::uint64_t stream)
{
    const std::uint64_t h = mix64(seed ^ mix64(k ^ mix64(stream)));
    return double(h >> 11)*(1.0/9007199254740992.0);
}

// Streams: 0 the species offset, 1 the diameter, 8 + 4a + j position
// component j of attempt a
constexpr std::uint64_t speciesStream = 0;
constexpr std::uint64_t diameterStream = 1;
inline std::uint64_t positionStream(int a, int j)
{
    return 8 + 4*std::uint64_t(a) + std::uint64_t(j);
}

// The difference a - b, nearest periodic image
inline vec3 separation(const vec3& a, const vec3& b, const Foam::dem::demPeriodicBox& p)
{
    vec3 d = a - b;
    for (int k = 0; k < 3; ++k)
    {
        if (p.periodic[k])
        {
            const double L = p.hi[k] - p.lo[k];
            d[k] -= L*std::round(d[k]/L);
        }
    }
    return d;
}

// Two unit vectors normal to the unit vector a (and to each other)
void normalPair(const vec3& a, vec3& e1, vec3& e2)
{
    int c = 0;
    for (int k = 1; k < 3; ++k)
    {
        if (std::abs(a[k]) < std::abs(a[c])) c = k;
    }
    vec3 t = vec3::Zero();
    t[c] = 1;
    e1 = a.cross(t).normalized();
    e2 = a.cross(e1);
}

// Spheres on a uniform hash grid (cell = the largest contact distance)
class sphereGrid
{
    double h_;
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;

    long long cell(double v) const { return static_cast<long long>(std::floor(v/h_)); }

    static std::uint64_t key(long long i, long long j, long long k)
    {
        return mix64(std::uint64_t(i)*73856093ULL ^ std::uint64_t(j)*19349663ULL
            ^ std::uint64_t(k)*83492791ULL);
    }

public:
    explicit sphereGrid(double h) : h_(h > 0 ? h : 1) {}

    void insert(const vec3& x, std::size_t n)
    {
        cells_[key(cell(x[0]), cell(x[1]), cell(x[2]))].push_back(n);
    }

    //- f(n) for every sphere in the 27 cells around x; stops when f is true
    template<class F>
    bool any(const vec3& x, F f) const
    {
        const long long i = cell(x[0]), j = cell(x[1]), k = cell(x[2]);
        for (long long a = i - 1; a <= i + 1; ++a)
        for (long long b = j - 1; b <= j + 1; ++b)
        for (long long c = k - 1; c <= k + 1; ++c)
        {
            const auto it = cells_.find(key(a, b, c));
            if (it == cells_.end()) continue;
            for (const std::size_t n : it->second)
            {
                if (f(n)) return true;
            }
        }
        return false;
    }
};

} // namespace

// * * * * * * * * * * * * * * * * Region  * * * * * * * * * * * * * * * * //

void Foam::dem::insertionRegion::validate() const
{
    if (type == shape::box)
    {
        for (int k = 0; k < 3; ++k)
        {
            if (!std::isfinite(lo[k]) || !std::isfinite(hi[k]) || !(hi[k] > lo[k]))
            {
                throw parameterError("max", hi[k], "> min = " + toString(lo[k])
                    + " in every component", "injection region box");
            }
        }
        return;
    }
    const double L = (p2 - p1).norm();
    if (!std::isfinite(L) || !(L > 0))
    {
        throw parameterError("p2", L, "p2 != p1 (axis length > 0)", "injection region cylinder");
    }
    if (!std::isfinite(radius) || !(radius > 0))
    {
        throw parameterError("radius", radius, "> 0", "injection region cylinder");
    }
}

bool Foam::dem::insertionRegion::fits(double r) const
{
    if (type == shape::box)
    {
        return (hi - lo).minCoeff() > 2*r;
    }
    return radius > r && (p2 - p1).norm() > 2*r;
}

Foam::dem::vec3 Foam::dem::insertionRegion::sample
(
    double r,
    const std::array<double, 3>& u
) const
{
    if (type == shape::box)
    {
        vec3 x;
        for (int k = 0; k < 3; ++k)
        {
            x[k] = lo[k] + r + (hi[k] - lo[k] - 2*r)*u[k];
        }
        return x;
    }
    const double L = (p2 - p1).norm();
    const vec3 a = (p2 - p1)/L;
    vec3 e1, e2;
    normalPair(a, e1, e2);
    // uniform over the disc of the centres: the radius goes as sqrt(u)
    const double rho = (radius - r)*std::sqrt(u[0]);
    const double phi = 2*pi*u[1];
    const double s = r + (L - 2*r)*u[2];
    return p1 + s*a + rho*(std::cos(phi)*e1 + std::sin(phi)*e2);
}

void Foam::dem::insertionRegion::bounds(vec3& l, vec3& h) const
{
    if (type == shape::box)
    {
        l = lo;
        h = hi;
        return;
    }
    const vec3 a = (p2 - p1).normalized();
    for (int k = 0; k < 3; ++k)
    {
        // a disc of radius R normal to a reaches R sqrt(1 - a_k^2) along k
        const double e = radius*std::sqrt(std::max(0.0, 1 - a[k]*a[k]));
        l[k] = std::min(p1[k], p2[k]) - e;
        h[k] = std::max(p1[k], p2[k]) + e;
    }
}

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

Foam::dem::demRateInsertion::demRateInsertion
(
    const rateInsertionSettings& s,
    const demSpeciesTable& table
)
:
    s_(s)
{
    const std::string where = "injection";
    s_.region.validate();
    if (!std::isfinite(s_.rate) || !(s_.rate > 0))
    {
        throw parameterError("rate", s_.rate, "(0, inf) particles per second", where);
    }
    if (!std::isfinite(s_.start) || !std::isfinite(s_.end) || !(s_.end > s_.start))
    {
        throw parameterError("end", s_.end, "(start, inf) = (" + toString(s_.start)
            + ", inf) s", where);
    }
    if (s_.maxAttempts < 1)
    {
        throw parameterError("maxAttempts", double(s_.maxAttempts), "[1, inf)", where);
    }
    if (!isFinite(s_.velocity))
    {
        throw parameterError("velocity", "non-finite vector", "finite vector", where);
    }
    if (s_.species.empty() || s_.species.size() != s_.fractions.size())
    {
        throw parameterError("species", "none", "at least one species with its fraction", where);
    }
    double sum = 0;
    for (std::size_t i = 0; i < s_.species.size(); ++i)
    {
        const int sp = s_.species[i];
        if (sp < 0 || sp >= table.nSpecies())
        {
            throw parameterError("species", double(sp),
                "[0, " + std::to_string(table.nSpecies()) + ")", where);
        }
        const double f = s_.fractions[i];
        if (!std::isfinite(f) || !(f > 0))
        {
            throw parameterError(table.species(sp).name, f,
                "(0, inf) (number fraction, normalised over the species)", where + " species");
        }
        const speciesParams& p = table.species(sp);
        dMin_.push_back(p.dMin());
        dMax_.push_back(p.dMax());
        if (!s_.region.fits(0.5*p.dMax()))
        {
            throw parameterError("region", p.dMax(),
                "a region that holds a sphere of species " + p.name + " (largest diameter "
                + toString(p.dMax()) + " m)", where);
        }
        sum += f;
    }
    double c = 0;
    for (double f : s_.fractions)
    {
        c += f/sum;
        cumulative_.push_back(c);
    }
    cumulative_.back() = 1;
    speciesOffset_ = uniform01(s_.seed, ~std::uint64_t(0), speciesStream);
}

// * * * * * * * * * * * * * * * * Requests  * * * * * * * * * * * * * * * //

long Foam::dem::demRateInsertion::dueBy(double t) const
{
    if (!(t >= s_.start)) return 0;
    const double n = s_.rate*(std::min(t, s_.end) - s_.start);
    // the tolerance keeps a due time that a time value misses by round-off
    // (a restart reads the time from its directory name) on the same side
    return long(std::floor(n + 1e-6));
}

int Foam::dem::demRateInsertion::speciesOf(long k) const
{
    // Weyl sequence frac(offset + k/golden): low discrepancy, so every
    // species' count stays within a couple of particles of its share
    const double g = 0.6180339887498949;
    double u = speciesOffset_ + std::fmod(double(k)*g, 1.0);
    u -= std::floor(u);
    std::size_t i = 0;
    while (i + 1 < cumulative_.size() && u >= cumulative_[i]) ++i;
    return int(i);
}

double Foam::dem::demRateInsertion::diameterOf(long k) const
{
    const int i = speciesOf(k);
    if (!(dMax_[i] > dMin_[i])) return dMax_[i];
    return dMin_[i] + (dMax_[i] - dMin_[i])*uniform01(s_.seed, std::uint64_t(k), diameterStream);
}

Foam::dem::vec3 Foam::dem::demRateInsertion::position(long k, int a, double r) const
{
    const std::array<double, 3> u
    {{
        uniform01(s_.seed, std::uint64_t(k), positionStream(a, 0)),
        uniform01(s_.seed, std::uint64_t(k), positionStream(a, 1)),
        uniform01(s_.seed, std::uint64_t(k), positionStream(a, 2))
    }};
    return s_.region.sample(r, u);
}

std::vector<Foam::dem::insertionCandidate> Foam::dem::demRateInsertion::candidates
(
    long first,
    long last
) const
{
    std::vector<insertionCandidate> c;
    if (last <= first) return c;
    c.reserve(std::size_t(last - first)*std::size_t(s_.maxAttempts));
    for (long k = first; k < last; ++k)
    {
        insertionCandidate q;
        q.index = k;
        q.species = s_.species[speciesOf(k)];
        q.d = diameterOf(k);
        for (int a = 0; a < s_.maxAttempts; ++a)
        {
            q.attempt = a;
            q.x = position(k, a, 0.5*q.d);
            c.push_back(q);
        }
    }
    return c;
}

// * * * * * * * * * * * * * * * * Placement * * * * * * * * * * * * * * * //

void Foam::dem::demRateInsertion::markBlocked
(
    const demSystem& s,
    const std::vector<insertionCandidate>& c,
    std::vector<unsigned char>& blocked
)
{
    blocked.assign(c.size(), 0);
    if (c.empty()) return;
    const demParticles& P = s.particles();
    const demPeriodicBox& periodic = s.settings().periodic;

    // the candidates' bounds, and the particles that can touch one
    vec3 lo = c[0].x, hi = c[0].x;
    double rc = 0;
    for (const insertionCandidate& q : c)
    {
        lo = lo.cwiseMin(q.x);
        hi = hi.cwiseMax(q.x);
        rc = std::max(rc, 0.5*q.d);
    }
    double rp = 0;
    for (std::size_t i = 0; i < P.size(); ++i) rp = std::max(rp, P.radius[i]);
    const vec3 mid = 0.5*(lo + hi);
    const vec3 half = 0.5*(hi - lo) + vec3::Constant(rc + rp);

    std::vector<vec3> near;      // image of each particle nearest the candidates
    std::vector<double> nearR;
    sphereGrid grid(rc + rp);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const vec3 d = separation(P.x[i], mid, periodic);
        if ((d.cwiseAbs() - half).maxCoeff() > 0) continue;
        grid.insert(mid + d, near.size());
        near.push_back(mid + d);
        nearR.push_back(P.radius[i]);
    }

    const demWalls& W = s.walls();
    // the triangles whose bounds come near the candidates
    std::vector<std::pair<std::size_t, std::size_t>> tris;
    for (std::size_t w = 0; w < W.surfaces.size(); ++w)
    {
        const demTriSurface& S = W.surfaces[w];
        for (std::size_t t = 0; t < S.triangles.size(); ++t)
        {
            vec3 tl = S.points[S.triangles[t][0]], th = tl;
            for (int v = 1; v < 3; ++v)
            {
                tl = tl.cwiseMin(S.points[S.triangles[t][v]]);
                th = th.cwiseMax(S.points[S.triangles[t][v]]);
            }
            const vec3 gap = (tl - hi).cwiseMax(lo - th);
            if (gap.maxCoeff() <= rc) tris.emplace_back(w, t);
        }
    }

    for (std::size_t n = 0; n < c.size(); ++n)
    {
        const vec3& x = c[n].x;
        const double r = 0.5*c[n].d;
        bool hit = grid.any
        (
            x,
            [&](std::size_t m)
            {
                const double R = r + nearR[m];
                return (near[m] - x).squaredNorm() < R*R;
            }
        );
        vec3 normal;
        for (std::size_t w = 0; !hit && w < W.planes.size(); ++w)
        {
            hit = W.planes[w].distance(x, normal) < r;
        }
        for (std::size_t w = 0; !hit && w < W.cylinders.size(); ++w)
        {
            hit = W.cylinders[w].distance(x, normal) < r;
        }
        for (std::size_t e = 0; !hit && e < tris.size(); ++e)
        {
            triFeature feat;
            std::uint64_t key;
            const demTriSurface& S = W.surfaces[tris[e].first];
            hit = (S.closestPoint(tris[e].second, x, feat, key) - x).squaredNorm() < r*r;
        }
        blocked[n] = hit ? 1 : 0;
    }
}

std::vector<std::size_t> Foam::dem::demRateInsertion::choose
(
    const std::vector<insertionCandidate>& c,
    const std::vector<unsigned char>& blocked,
    const demPeriodicBox& periodic,
    long& nFailed,
    std::size_t& stop
)
{
    std::vector<std::size_t> chosen;
    nFailed = 0;
    stop = c.size();
    double rMax = 0;
    for (const insertionCandidate& q : c) rMax = std::max(rMax, 0.5*q.d);
    // the chosen spheres on a grid (periodic: checked directly, few)
    sphereGrid grid(2*rMax);
    std::size_t n = 0;
    while (n < c.size())
    {
        const long k = c[n].index;
        const std::size_t begin = n;
        bool placed = false;
        for (; n < c.size() && c[n].index == k; ++n)
        {
            if (placed || blocked[n] == 1) continue;
            if (blocked[n] == unknown)
            {
                stop = begin;
                return chosen;
            }
            const vec3& x = c[n].x;
            const double r = 0.5*c[n].d;
            auto overlaps = [&](std::size_t m)
            {
                const insertionCandidate& o = c[chosen[m]];
                const double R = r + 0.5*o.d;
                return separation(o.x, x, periodic).squaredNorm() < R*R;
            };
            bool hit = false;
            if (periodic.any())
            {
                for (std::size_t m = 0; !hit && m < chosen.size(); ++m) hit = overlaps(m);
            }
            else
            {
                hit = grid.any(x, overlaps);
            }
            if (hit) continue;
            grid.insert(x, chosen.size());
            chosen.push_back(n);
            placed = true;
        }
        if (!placed) ++nFailed;
    }
    return chosen;
}

std::size_t Foam::dem::demRateInsertion::add
(
    demSystem& s,
    const insertionCandidate& c
) const
{
    const std::size_t i = s.addParticle
    (
        idOf(c.index), c.species, c.d, c.x, s_.velocity, vec3::Zero()
    );
    // the force the first half kick uses: what computeForces gives a
    // particle without contacts (no fluid force before the coupling's)
    demParticles& P = s.particles();
    const double r = P.radius[i];
    const double mB = P.mass[i] - s.settings().fluidDensity*(4.0/3.0)*pi*r*r*r;
    P.f[i] = mB*s.settings().gravity + P.fExt[i];
    P.torque[i] = P.tExt[i];
    return i;
}

double Foam::dem::demRateInsertion::mass
(
    const demSpeciesTable& table,
    const insertionCandidate& c
) const
{
    const double r = 0.5*c.d;
    return table.species(c.species).density*(4.0/3.0)*pi*r*r*r;
}

Foam::dem::demRateInsertion::eventResult Foam::dem::demRateInsertion::insertDue
(
    demSystem& s,
    double t
)
{
    eventResult e;
    const long last = std::max(processed_, dueBy(t));
    e.requested = last - processed_;
    if (e.requested == 0) return e;
    const std::vector<insertionCandidate> c = candidates(processed_, last);
    std::vector<unsigned char> blocked;
    markBlocked(s, c, blocked);
    std::size_t stop = 0;
    const std::vector<std::size_t> chosen =
        choose(c, blocked, s.settings().periodic, e.failed, stop);
    for (const std::size_t n : chosen) add(s, c[n]);
    e.inserted = long(chosen.size());
    record(e);
    return e;
}

void Foam::dem::demRateInsertion::record(const eventResult& r)
{
    processed_ += r.requested;
    inserted_ += r.inserted;
    failed_ += r.failed;
}

void Foam::dem::demRateInsertion::setState(long processed, long inserted, long failed)
{
    if (inserted < 0 || failed < 0 || inserted + failed > processed)
    {
        throw parameterError("state", double(processed),
            "processed >= inserted + failed >= 0 (inserted " + std::to_string(inserted)
            + ", failed " + std::to_string(failed) + ")", "injection");
    }
    processed_ = processed;
    inserted_ = inserted;
    failed_ = failed;
}
