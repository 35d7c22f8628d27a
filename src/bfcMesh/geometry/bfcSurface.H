/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::bfc::surface

Description
    A projection target for block faces, selected at run time by 'type' in
    the 'surfaces' dictionary of system/bfcMeshDict. A patch names it with
    'project <surface>;' and the points of its faces are then moved onto it.

    \verbatim
    surfaces
    {
        drumWall { type cylinder; point1 (0 0 0); point2 (0 0 90); radius 25; }
        front    { type plane; point (0 0 0); normal (0 0 1); }
    }
    \endverbatim

    Usage
    \table
        Property  | Description                               | Required
        type      | cylinder or plane                         | yes
        point1, point2, radius | (cylinder) axis points, radius | cylinder
        point, normal | (plane) a point and the normal         | plane
        slide     | let face points slide on it in the elliptic solve | no
    \endtable

    Planes slide by default (the elliptic solver mirrors its stencil across
    them, which makes the grid lines orthogonal to the plane); cylinders keep
    the boundary points where the algebraic start put them.

SourceFiles
    bfcSurface.C
\*---------------------------------------------------------------------------*/

#ifndef bfcSurface_H
#define bfcSurface_H

#include "dictionary.H"
#include "point.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace bfc
{

class surface
{
protected:

    word name_;
    bool slide_;

public:

    TypeName("surface");

    declareRunTimeSelectionTable
    (
        autoPtr,
        surface,
        dictionary,
        (const word& name, const dictionary& dict),
        (name, dict)
    );

    surface(const word& name, const dictionary& dict, const bool slideDefault);

    static autoPtr<surface> New(const word& name, const dictionary& dict);

    virtual ~surface() = default;

    const word& name() const { return name_; }

    //- Whether face points may slide on the surface (mirror condition)
    bool slide() const { return slide_; }

    //- Nearest point on the surface
    virtual point project(const point& p) const = 0;

    //- Mirror image of p across the surface (used only if slide())
    virtual point mirror(const point& p) const
    {
        return 2*project(p) - p;
    }
};


class cylinderSurface
:
    public surface
{
    point p1_;
    vector axis_;
    scalar radius_;

public:

    TypeName("cylinder");

    cylinderSurface(const word& name, const dictionary& dict);

    point project(const point& p) const override;
};


class planeSurface
:
    public surface
{
    point p0_;
    vector normal_;

public:

    TypeName("plane");

    planeSurface(const word& name, const dictionary& dict);

    point project(const point& p) const override;
};

} // End namespace bfc
} // End namespace Foam

#endif
