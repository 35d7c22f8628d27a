/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcSurface.H"
#include "demKeywordCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace bfc
{
    defineTypeNameAndDebug(surface, 0);
    defineRunTimeSelectionTable(surface, dictionary);
    defineTypeNameAndDebug(cylinderSurface, 0);
    addToRunTimeSelectionTable(surface, cylinderSurface, dictionary);
    defineTypeNameAndDebug(planeSurface, 0);
    addToRunTimeSelectionTable(surface, planeSurface, dictionary);
}
}


Foam::bfc::surface::surface
(
    const word& name,
    const dictionary& dict,
    const bool slideDefault
)
:
    name_(name),
    slide_(dict.getOrDefault<bool>("slide", slideDefault))
{}


Foam::autoPtr<Foam::bfc::surface> Foam::bfc::surface::New
(
    const word& name,
    const dictionary& dict
)
{
    const word surfaceType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(surfaceType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "surface " << name << ": unknown keyword 'type' value "
            << surfaceType << nl << "Allowed values: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(name, dict);
}


Foam::bfc::cylinderSurface::cylinderSurface
(
    const word& name,
    const dictionary& dict
)
:
    surface
    (
        name,
        checkedDemKeywords
        (
            dict, {"type", "slide", "point1", "point2", "radius"}, "surface " + name
        ),
        false
    ),
    p1_(dict.get<point>("point1")),
    axis_(dict.get<point>("point2") - p1_),
    radius_(dict.get<scalar>("radius"))
{
    if (mag(axis_) < VSMALL || radius_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "surface " << name << ": keywords 'point1', 'point2' must"
            << " differ and 'radius' must be > 0" << exit(FatalIOError);
    }
    axis_ /= mag(axis_);
}


Foam::point Foam::bfc::cylinderSurface::project(const point& p) const
{
    const vector d = p - p1_;
    const point onAxis = p1_ + (d & axis_)*axis_;
    const vector r = p - onAxis;
    const scalar magR = mag(r);
    if (magR < VSMALL)
    {
        return p;
    }
    return onAxis + (radius_/magR)*r;
}


Foam::bfc::planeSurface::planeSurface
(
    const word& name,
    const dictionary& dict
)
:
    surface
    (
        name,
        checkedDemKeywords(dict, {"type", "slide", "point", "normal"}, "surface " + name),
        true
    ),
    p0_(dict.get<point>("point")),
    normal_(dict.get<vector>("normal"))
{
    if (mag(normal_) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "surface " << name << ": keyword 'normal' is zero"
            << exit(FatalIOError);
    }
    normal_ /= mag(normal_);
}


Foam::point Foam::bfc::planeSurface::project(const point& p) const
{
    return p - ((p - p0_) & normal_)*normal_;
}
