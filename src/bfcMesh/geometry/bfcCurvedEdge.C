/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcCurvedEdge.H"
#include "demKeywordCheck.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace bfc
{
    defineTypeNameAndDebug(curvedEdge, 0);
    defineRunTimeSelectionTable(curvedEdge, dictionary);
    defineTypeNameAndDebug(arcEdge, 0);
    addToRunTimeSelectionTable(curvedEdge, arcEdge, dictionary);
    defineTypeNameAndDebug(splineEdge, 0);
    addToRunTimeSelectionTable(curvedEdge, splineEdge, dictionary);
}
}


Foam::bfc::curvedEdge::curvedEdge
(
    const word& name,
    const pointField& vertices,
    const dictionary& dict
)
:
    name_(name),
    start_(-1),
    end_(-1)
{
    const labelList ends(dict.get<labelList>("vertices"));
    if (ends.size() != 2)
    {
        FatalIOErrorInFunction(dict)
            << "edge " << name << ": keyword 'vertices' needs 2 labels, got "
            << ends << exit(FatalIOError);
    }
    forAll(ends, i)
    {
        if (ends[i] < 0 || ends[i] >= vertices.size())
        {
            FatalIOErrorInFunction(dict)
                << "edge " << name << ": keyword 'vertices': label "
                << ends[i] << " out of range 0.." << vertices.size() - 1
                << exit(FatalIOError);
        }
    }
    start_ = ends[0];
    end_ = ends[1];
    p0_ = vertices[start_];
    p1_ = vertices[end_];
}


Foam::autoPtr<Foam::bfc::curvedEdge> Foam::bfc::curvedEdge::New
(
    const word& name,
    const pointField& vertices,
    const dictionary& dict
)
{
    const word edgeType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(edgeType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "edge " << name << ": unknown keyword 'type' value "
            << edgeType << nl << "Allowed values: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(name, vertices, dict);
}


Foam::bfc::arcEdge::arcEdge
(
    const word& name,
    const pointField& vertices,
    const dictionary& dict
)
:
    curvedEdge
    (
        name, vertices,
        checkedDemKeywords(dict, {"type", "vertices", "point"}, "edge " + name)
    ),
    centre_(Zero),
    e1_(Zero),
    e2_(Zero),
    radius_(0),
    angle_(0)
{
    const point pm(dict.get<point>("point"));

    const vector a = p0_ - p1_;
    const vector b = pm - p1_;
    const vector axb = a ^ b;
    const scalar axb2 = magSqr(axb);

    if (axb2 < VSMALL*sqr(magSqr(a) + magSqr(b)) || axb2 < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "edge " << name << ": keyword 'point' " << pm
            << " is collinear with the end vertices " << p0_ << ' ' << p1_
            << exit(FatalIOError);
    }

    centre_ = p1_ + ((magSqr(a)*b - magSqr(b)*a) ^ axb)/(2*axb2);

    const vector r0 = p0_ - centre_;
    const vector r1 = p1_ - centre_;
    radius_ = mag(r0);

    // rotation sense from the triangle start, middle, end
    vector n = (pm - p0_) ^ (p1_ - pm);
    n /= mag(n);

    e1_ = r0/radius_;
    e2_ = n ^ e1_;

    angle_ = std::atan2(r1 & e2_, r1 & e1_);
    if (angle_ <= 0)
    {
        angle_ += constant::mathematical::twoPi;
    }
}


Foam::point Foam::bfc::arcEdge::position(const scalar s) const
{
    if (s <= 0) return p0_;
    if (s >= 1) return p1_;
    const scalar t = s*angle_;
    return centre_ + radius_*(std::cos(t)*e1_ + std::sin(t)*e2_);
}


Foam::bfc::splineEdge::splineEdge
(
    const word& name,
    const pointField& vertices,
    const dictionary& dict
)
:
    curvedEdge
    (
        name, vertices,
        checkedDemKeywords(dict, {"type", "vertices", "points"}, "edge " + name)
    )
{
    const pointField inner(dict.get<pointField>("points"));

    knots_.setSize(inner.size() + 2);
    knots_[0] = p0_;
    forAll(inner, i)
    {
        knots_[i + 1] = inner[i];
    }
    knots_.last() = p1_;

    param_.setSize(knots_.size(), 0);
    for (label i = 1; i < knots_.size(); ++i)
    {
        param_[i] = param_[i - 1] + mag(knots_[i] - knots_[i - 1]);
    }
    if (param_.last() < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "edge " << name << ": keyword 'points' gives a zero-length"
            << " spline" << exit(FatalIOError);
    }
    param_ /= param_.last();
}


Foam::point Foam::bfc::splineEdge::position(const scalar s) const
{
    if (s <= 0) return p0_;
    if (s >= 1) return p1_;

    const label n = knots_.size() - 1;
    label seg = 0;
    while (seg < n - 1 && param_[seg + 1] < s)
    {
        ++seg;
    }

    const point& pa = knots_[seg];
    const point& pb = knots_[seg + 1];
    const point pPrev = seg > 0 ? knots_[seg - 1] : 2*pa - pb;
    const point pNext = seg + 2 <= n ? knots_[seg + 2] : 2*pb - pa;

    const scalar h = param_[seg + 1] - param_[seg];
    const scalar t = (s - param_[seg])/h;

    // Catmull-Rom tangents (per unit segment parameter)
    const vector ma = 0.5*(pb - pPrev);
    const vector mb = 0.5*(pNext - pa);

    const scalar t2 = t*t;
    const scalar t3 = t2*t;

    return
        (2*t3 - 3*t2 + 1)*pa + (t3 - 2*t2 + t)*ma
      + (-2*t3 + 3*t2)*pb + (t3 - t2)*mb;
}
