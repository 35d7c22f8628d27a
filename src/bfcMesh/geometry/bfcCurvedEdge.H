/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::bfc::curvedEdge

Description
    A curved block edge between two corner vertices, parametrised by
    s in [0, 1]. Selected at run time by its 'type' in the 'edges' dictionary
    of system/bfcMeshDict:

    \verbatim
    edges
    {
        wall0 { type arc;    vertices (1 2); point (17.68 17.68 0); }
        top   { type spline; vertices (5 6); points ((1 2 0) (2 2.5 0)); }
    }
    \endverbatim

    Usage
    \table
        Property  | Description                              | Required
        type      | arc or spline                            | yes
        vertices  | start and end vertex labels              | yes
        point     | (arc) a point on the arc between the ends | arc
        points    | (spline) interior points, in order       | spline
    \endtable

SourceFiles
    bfcCurvedEdge.C
\*---------------------------------------------------------------------------*/

#ifndef bfcCurvedEdge_H
#define bfcCurvedEdge_H

#include "dictionary.H"
#include "pointField.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "FixedList.H"

namespace Foam
{
namespace bfc
{

class curvedEdge
{
protected:

    word name_;
    label start_;
    label end_;
    point p0_;
    point p1_;

public:

    TypeName("curvedEdge");

    declareRunTimeSelectionTable
    (
        autoPtr,
        curvedEdge,
        dictionary,
        (
            const word& name,
            const pointField& vertices,
            const dictionary& dict
        ),
        (name, vertices, dict)
    );

    curvedEdge
    (
        const word& name,
        const pointField& vertices,
        const dictionary& dict
    );

    //- Select by dict's 'type' (FatalIOError naming the allowed types)
    static autoPtr<curvedEdge> New
    (
        const word& name,
        const pointField& vertices,
        const dictionary& dict
    );

    virtual ~curvedEdge() = default;

    const word& name() const { return name_; }
    label start() const { return start_; }
    label end() const { return end_; }

    //- Position at parameter s in [0, 1] from start to end
    virtual point position(const scalar s) const = 0;

    //- Position for the edge run from vertex 'from' (start or end)
    point position(const label from, const scalar s) const
    {
        return from == start_ ? position(s) : position(1 - s);
    }
};


//- Circular arc through the two ends and one intermediate point
class arcEdge
:
    public curvedEdge
{
    point centre_;
    vector e1_;
    vector e2_;
    scalar radius_;
    scalar angle_;

public:

    TypeName("arc");

    arcEdge
    (
        const word& name,
        const pointField& vertices,
        const dictionary& dict
    );

    point position(const scalar s) const override;
    using curvedEdge::position;

    scalar radius() const { return radius_; }
    scalar angle() const { return angle_; }
};


//- Catmull-Rom spline through the ends and the given interior points,
//  parametrised by chord length
class splineEdge
:
    public curvedEdge
{
    pointField knots_;
    scalarField param_;

public:

    TypeName("spline");

    splineEdge
    (
        const word& name,
        const pointField& vertices,
        const dictionary& dict
    );

    point position(const scalar s) const override;
    using curvedEdge::position;
};

} // End namespace bfc
} // End namespace Foam

#endif
