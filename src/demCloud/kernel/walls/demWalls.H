/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Walls with fixed geometry and a prescribed surface velocity
        u_w(p) = U + Omega x (p - origin)
    (rigid rotation about an axis without moving the geometry: the drum).

      demPlaneWall      infinite plane, one-sided (normal points to the
                        particle side)
      demCylinderWall   cylinder, inside (drum) or outside contact, infinite
                        or finite along the axis (no end caps: add planes)
      demTriSurface     triangulated surface, two-sided; face/edge/vertex
                        contacts without double counting (see dedupe rule in
                        docs/dem-kernel.md)

    Every wall gives, for a sphere centre x, the signed distance and the unit
    normal from the wall to the sphere centre.
\*---------------------------------------------------------------------------*/
#ifndef demWalls_H
#define demWalls_H

#include "demTypes.H"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace Foam
{
namespace dem
{

struct demWallMotion
{
    vec3 U = vec3::Zero();
    vec3 Omega = vec3::Zero();
    vec3 origin = vec3::Zero();

    vec3 velocityAt(const vec3& p) const { return U + Omega.cross(p - origin); }
};

struct demPlaneWall
{
    vec3 point = vec3::Zero();
    vec3 normal = vec3::UnitZ();   //!< unit, towards the particles
    int material = 0;
    demWallMotion motion;

    //- Distance of x from the plane (positive on the particle side)
    double distance(const vec3& x, vec3& n) const
    {
        n = normal;
        return (x - point).dot(normal);
    }
};

struct demCylinderWall
{
    vec3 origin = vec3::Zero();
    vec3 axis = vec3::UnitZ();     //!< unit
    double radius = 1;
    bool inside = true;            //!< particles inside (drum)
    double axialMin = -std::numeric_limits<double>::infinity();
    double axialMax = std::numeric_limits<double>::infinity();
    int material = 0;
    demWallMotion motion;

    //- Distance from the cylinder surface (positive on the particle side);
    //  returns +inf outside the axial extent
    double distance(const vec3& x, vec3& n) const
    {
        const vec3 r = x - origin;
        const double z = r.dot(axis);
        if (z < axialMin || z > axialMax)
        {
            n = axis;
            return std::numeric_limits<double>::infinity();
        }
        const vec3 perp = r - z*axis;
        const double rho = perp.norm();
        if (rho < 1e-300)
        {
            n = axis.unitOrthogonal();
            return inside ? radius : -radius;
        }
        if (inside)
        {
            n = -perp/rho;
            return radius - rho;
        }
        n = perp/rho;
        return rho - radius;
    }
};

//- Triangle feature of a closest point
enum class triFeature : std::uint8_t { face, edge, vertex };

struct demTriSurface
{
    std::vector<vec3> points;
    std::vector<std::array<int, 3>> triangles;
    int material = 0;
    demWallMotion motion;

    //- Closest point on triangle t to x; feature and its key (face: triangle,
    //  edge: sorted vertex pair, vertex: point index)
    vec3 closestPoint
    (
        std::size_t t, const vec3& x, triFeature& feat, std::uint64_t& key
    ) const;

    //- Validate indices (throws parameterError)
    void validate() const;
};

//- Feature key helpers
inline std::uint64_t triFaceKey(std::size_t t)
{
    return (std::uint64_t(0) << 62) | std::uint64_t(t);
}
inline std::uint64_t triEdgeKey(int a, int b)
{
    const std::uint64_t lo = std::uint64_t(a < b ? a : b);
    const std::uint64_t hi = std::uint64_t(a < b ? b : a);
    return (std::uint64_t(1) << 62) | (lo << 31) | hi;
}
inline std::uint64_t triVertexKey(int a)
{
    return (std::uint64_t(2) << 62) | std::uint64_t(a);
}

class demWalls
{
public:
    std::vector<demPlaneWall> planes;
    std::vector<demCylinderWall> cylinders;
    std::vector<demTriSurface> surfaces;

    int addPlane(const vec3& point, const vec3& normal, int material,
        const demWallMotion& m = demWallMotion());
    int addCylinder(const vec3& origin, const vec3& axis, double radius,
        bool inside, int material, const demWallMotion& m = demWallMotion(),
        double axialMin = -std::numeric_limits<double>::infinity(),
        double axialMax = std::numeric_limits<double>::infinity());
    int addSurface(const demTriSurface& s);

    std::size_t size() const
    {
        return planes.size() + cylinders.size() + surfaces.size();
    }
};

} // namespace dem
} // namespace Foam

#endif
