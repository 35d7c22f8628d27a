/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demRandomInsertion.H"
#include "demKeywordCheck.H"
#include "Random.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace
{

using namespace Foam;

//- Uniform sampling of a box or a cylinder (centres kept 'margin' inside)
class insertionRegion
{
    bool cylinder_ = false;
    vector min_ = Zero, max_ = Zero;
    vector p1_ = Zero, axis_ = Zero;
    scalar length_ = 0, radius_ = 0;
    vector e1_ = Zero, e2_ = Zero;

public:

    explicit insertionRegion(const dictionary& dict)
    {
        const word type = dict.get<word>("type");
        if (type == "box")
        {
            checkDemKeywords(dict, {"type", "min", "max"}, "insertion region box", false);
            min_ = dict.get<vector>("min");
            max_ = dict.get<vector>("max");
            for (direction c = 0; c < 3; ++c)
            {
                if (!(max_[c] > min_[c]))
                {
                    FatalIOErrorInFunction(dict)
                        << "Box 'max' " << max_ << " must exceed 'min' " << min_
                        << " in every component" << exit(FatalIOError);
                }
            }
        }
        else if (type == "cylinder")
        {
            checkDemKeywords
            (
                dict, {"type", "p1", "p2", "radius"}, "insertion region cylinder", false
            );
            cylinder_ = true;
            p1_ = dict.get<vector>("p1");
            const vector p2 = dict.get<vector>("p2");
            radius_ = dict.get<scalar>("radius");
            length_ = mag(p2 - p1_);
            if (!(length_ > 0) || !(radius_ > 0))
            {
                FatalIOErrorInFunction(dict)
                    << "Cylinder needs p1 != p2 and 'radius' > 0 (radius "
                    << radius_ << ", length " << length_ << ")"
                    << exit(FatalIOError);
            }
            axis_ = (p2 - p1_)/length_;
            // any unit vector normal to the axis: cross with the axis'
            // smallest component direction
            const direction c = findMin(cmptMag(axis_));
            vector t = Zero;
            t[c] = 1;
            e1_ = normalised(axis_ ^ t);
            e2_ = axis_ ^ e1_;
        }
        else
        {
            FatalIOErrorInFunction(dict)
                << "Unknown region 'type' " << type
                << "; allowed: box cylinder" << exit(FatalIOError);
        }
    }

    //- A random centre for a sphere of radius r, or false if r does not fit
    bool sample(Random& rnd, scalar r, vector& x) const
    {
        if (cylinder_)
        {
            const scalar R = radius_ - r, L = length_ - 2*r;
            if (R <= 0 || L <= 0) return false;
            // uniform over the disc: radius ~ sqrt(u)
            const scalar rho = R*std::sqrt(rnd.sample01<scalar>());
            const scalar phi =
                constant::mathematical::twoPi*rnd.sample01<scalar>();
            const scalar s = r + L*rnd.sample01<scalar>();
            x = p1_ + s*axis_ + rho*(std::cos(phi)*e1_ + std::sin(phi)*e2_);
            return true;
        }
        vector lo = min_ + vector::uniform(r), hi = max_ - vector::uniform(r);
        for (direction c = 0; c < 3; ++c)
        {
            if (hi[c] <= lo[c]) return false;
            x[c] = lo[c] + (hi[c] - lo[c])*rnd.sample01<scalar>();
        }
        return true;
    }
};


//- Spheres already placed, hashed on a uniform grid of the largest diameter
class overlapGrid
{
    scalar h_;
    std::unordered_map<long long, std::vector<label>> cells_;
    const DynamicList<vector>& x_;
    const DynamicList<scalar>& r_;

    static long long key(long long i, long long j, long long k)
    {
        return (i*73856093LL) ^ (j*19349663LL) ^ (k*83492791LL);
    }

    long long index(scalar v) const { return static_cast<long long>(std::floor(v/h_)); }

public:

    overlapGrid(scalar h, const DynamicList<vector>& x, const DynamicList<scalar>& r)
    :
        h_(h), x_(x), r_(r)
    {}

    bool overlaps(const vector& x, scalar r) const
    {
        const long long i = index(x.x()), j = index(x.y()), k = index(x.z());
        for (long long a = i - 1; a <= i + 1; ++a)
        for (long long b = j - 1; b <= j + 1; ++b)
        for (long long c = k - 1; c <= k + 1; ++c)
        {
            const auto it = cells_.find(key(a, b, c));
            if (it == cells_.end()) continue;
            for (const label n : it->second)
            {
                if (magSqr(x_[n] - x) < sqr(r_[n] + r)) return true;
            }
        }
        return false;
    }

    void insert(label n)
    {
        const vector& x = x_[n];
        cells_[key(index(x.x()), index(x.y()), index(x.z()))].push_back(n);
    }
};

} // End anonymous namespace


Foam::demParticleColumns Foam::insertDemParticlesRandomly
(
    const fvMesh& mesh,
    const dictionary& dict,
    const std::vector<dem::speciesParams>& species
)
{
    const insertionRegion region(dict.subDict("region"));
    const dictionary& counts = dict.subDict("particles");
    const label seed = dict.getOrDefault<label>("seed", 1);
    const vector U0 = dict.getOrDefault<vector>("U", Zero);
    const scalar UFluct = dict.getOrDefault<scalar>("UFluctuation", 0);
    if (UFluct < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'UFluctuation' = " << UFluct << " is out of range: "
            << "allowed range [0, inf)" << exit(FatalIOError);
    }
    const label maxAttempts =
        dict.getOrDefault<label>("maxAttemptsPerParticle", 10000);

    // Species to insert, largest first (small ones then fill the gaps)
    std::vector<std::pair<label, label>> order;     // (species index, count)
    scalar dLargest = 0;
    for (const entry& e : counts)
    {
        const auto it = std::find_if
        (
            species.begin(), species.end(),
            [&](const dem::speciesParams& s) { return s.name == e.keyword(); }
        );
        if (it == species.end())
        {
            FatalIOErrorInFunction(counts)
                << "Unknown species '" << e.keyword() << "' in 'particles';"
                << " species defined in 'species':";
            for (const auto& s : species) FatalIOError << ' ' << s.name;
            FatalIOError << exit(FatalIOError);
        }
        const label n = counts.get<label>(e.keyword());
        if (n < 0)
        {
            FatalIOErrorInFunction(counts)
                << "Count for species '" << e.keyword() << "' = " << n
                << " is out of range: allowed range [0, inf)"
                << exit(FatalIOError);
        }
        order.emplace_back(label(it - species.begin()), n);
        dLargest = max(dLargest, it->dMax());
    }
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](const auto& a, const auto& b)
        { return species[a.first].dMax() > species[b.first].dMax(); }
    );

    // Global sequence, identical on every processor
    Random rnd(seed);
    DynamicList<vector> x;
    DynamicList<scalar> r;
    DynamicList<label> sp;
    overlapGrid grid(max(dLargest, SMALL), x, r);

    for (const auto& item : order)
    {
        const dem::speciesParams& s = species[item.first];
        for (label n = 0; n < item.second; ++n)
        {
            const scalar d = s.diameterMax > s.diameterMin && s.diameterMin > 0
                ? s.diameterMin + (s.diameterMax - s.diameterMin)*rnd.sample01<scalar>()
                : s.diameter;
            const scalar rad = 0.5*d;
            vector p;
            label attempt = 0;
            for (; attempt < maxAttempts; ++attempt)
            {
                if (!region.sample(rnd, rad, p))
                {
                    FatalIOErrorInFunction(dict)
                        << "Species " << s.name << " (d = " << d
                        << ") does not fit in the insertion 'region'"
                        << exit(FatalIOError);
                }
                if (!grid.overlaps(p, rad)) break;
            }
            if (attempt == maxAttempts)
            {
                FatalIOErrorInFunction(dict)
                    << "Could not place particle " << n + 1 << " of "
                    << item.second << " of species " << s.name << " without "
                    << "overlap after " << maxAttempts << " attempts ("
                    << x.size() << " placed). Random insertion stops near a "
                    << "solid fraction of 0.3: enlarge the 'region' or insert "
                    << "fewer particles" << exit(FatalIOError);
            }
            x.append(p);
            r.append(rad);
            sp.append(item.first);
            grid.insert(x.size() - 1);
        }
    }

    // Keep this processor's particles. Every sphere must lie inside the
    // mesh: its six extreme points are located on all processors together.
    // Velocities: U plus a uniform random part in [-UFluctuation, +]^3, from
    // their own sequence (the positions do not change with UFluctuation)
    Random rndU(seed + 7919);
    List<vector> u(x.size(), U0);
    if (UFluct > 0)
    {
        for (vector& ui : u)
        {
            for (direction c = 0; c < 3; ++c)
            {
                ui[c] += UFluct*(2*rndU.sample01<scalar>() - 1);
            }
        }
    }

    demParticleColumns particles;
    labelList found(6*x.size(), Zero);
    forAll(x, i)
    {
        for (direction c = 0; c < 6; ++c)
        {
            vector dx = Zero;
            dx[c/2] = (c % 2 ? -r[i] : r[i]);
            if (mesh.findCell(x[i] + dx, polyMesh::CELL_TETS) >= 0) found[6*i + c] = 1;
        }
        if (mesh.findCell(x[i], polyMesh::CELL_TETS) >= 0)
        {
            particles.append(x[i], u[i], Zero, 2*r[i], sp[i], 0, i);
        }
    }
    Pstream::listCombineGather(found, plusEqOp<label>());
    Pstream::listCombineScatter(found);

    label nOwned = particles.size();
    reduce(nOwned, sumOp<label>());
    label outside = 0, firstOutside = -1;
    forAll(x, i)
    {
        for (direction c = 0; c < 6; ++c)
        {
            if (found[6*i + c] == 0)
            {
                ++outside;
                if (firstOutside < 0) firstOutside = i;
                break;
            }
        }
    }
    if (nOwned != x.size() || outside > 0)
    {
        FatalIOErrorInFunction(dict)
            << "The insertion 'region' is not inside the mesh: " << outside
            << " of " << x.size() << " particles lie (partly) outside it"
            << (firstOutside >= 0 ? ", e.g. one at " : "")
            << (firstOutside >= 0 ? x[firstOutside] : vector::zero)
            << " with d = " << (firstOutside >= 0 ? 2*r[firstOutside] : 0)
            << ". Shrink the region or check its coordinates (m)"
            << exit(FatalIOError);
    }
    return particles;
}
