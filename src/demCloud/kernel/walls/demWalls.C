/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demWalls.H"
#include "demErrors.H"

Foam::dem::vec3 Foam::dem::demTriSurface::closestPoint
(
    std::size_t t, const vec3& x, triFeature& feat, std::uint64_t& key
) const
{
    // Voronoi-region classification of x against triangle (a, b, c)
    const auto& tri = triangles[t];
    const vec3& a = points[tri[0]];
    const vec3& b = points[tri[1]];
    const vec3& c = points[tri[2]];
    const vec3 ab = b - a, ac = c - a, ap = x - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
    {
        feat = triFeature::vertex; key = triVertexKey(tri[0]); return a;
    }
    const vec3 bp = x - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
    {
        feat = triFeature::vertex; key = triVertexKey(tri[1]); return b;
    }
    const double vc = d1*d4 - d3*d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
    {
        feat = triFeature::edge; key = triEdgeKey(tri[0], tri[1]);
        return a + (d1/(d1 - d3))*ab;
    }
    const vec3 cp = x - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
    {
        feat = triFeature::vertex; key = triVertexKey(tri[2]); return c;
    }
    const double vb = d5*d2 - d1*d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
    {
        feat = triFeature::edge; key = triEdgeKey(tri[0], tri[2]);
        return a + (d2/(d2 - d6))*ac;
    }
    const double va = d3*d6 - d5*d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    {
        feat = triFeature::edge; key = triEdgeKey(tri[1], tri[2]);
        return b + ((d4 - d3)/((d4 - d3) + (d5 - d6)))*(c - b);
    }
    const double den = 1.0/(va + vb + vc);
    feat = triFeature::face; key = triFaceKey(t);
    return a + ab*(vb*den) + ac*(vc*den);
}

void Foam::dem::demTriSurface::validate() const
{
    const int np = static_cast<int>(points.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
        for (int k = 0; k < 3; ++k)
        {
            if (triangles[t][k] < 0 || triangles[t][k] >= np)
            {
                throw parameterError("triangles", triangles[t][k],
                    "point indices in [0, " + std::to_string(np) + ")", "triangulated wall");
            }
        }
        const auto& tr = triangles[t];
        if ((points[tr[1]] - points[tr[0]]).cross(points[tr[2]] - points[tr[0]]).squaredNorm() <= 0)
        {
            throw parameterError("triangles", double(t), "non-degenerate triangles", "triangulated wall");
        }
    }
}

int Foam::dem::demWalls::addPlane
(
    const vec3& point, const vec3& normal, int material, const demWallMotion& m
)
{
    const double l = normal.norm();
    if (!(l > 0)) throw parameterError("normal", l, "non-zero vector", "plane wall");
    demPlaneWall w;
    w.point = point;
    w.normal = normal/l;
    w.material = material;
    w.motion = m;
    planes.push_back(w);
    return static_cast<int>(planes.size()) - 1;
}

int Foam::dem::demWalls::addCylinder
(
    const vec3& origin, const vec3& axis, double radius, bool inside,
    int material, const demWallMotion& m, double axialMin, double axialMax
)
{
    const double l = axis.norm();
    if (!(l > 0)) throw parameterError("axis", l, "non-zero vector", "cylinder wall");
    if (!(radius > 0)) throw parameterError("radius", radius, "> 0", "cylinder wall");
    if (!(axialMax > axialMin)) throw parameterError("axialMax", axialMax, "> axialMin", "cylinder wall");
    demCylinderWall w;
    w.origin = origin;
    w.axis = axis/l;
    w.radius = radius;
    w.inside = inside;
    w.axialMin = axialMin;
    w.axialMax = axialMax;
    w.material = material;
    w.motion = m;
    cylinders.push_back(w);
    return static_cast<int>(cylinders.size()) - 1;
}

int Foam::dem::demWalls::addSurface(const demTriSurface& s)
{
    s.validate();
    surfaces.push_back(s);
    return static_cast<int>(surfaces.size()) - 1;
}
