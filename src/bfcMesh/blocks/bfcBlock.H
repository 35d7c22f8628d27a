/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::bfc::block

Description
    One hexahedral sub-block: its 8 corner vertices (blockMesh order), cell
    counts and grading per direction, its sub-domain(s), optional attraction
    control, and the structured array of its points x(i, j, k).

    \verbatim
    blocks
    {
        sector0
        {
            vertices   (0 1 2 3 4 5 6 7);
            cells      (10 10 30);
            grading    (1 0.5 1);      // last/first cell size per direction
            subDomain  0;              // or (0 1 2 3): split, see below
            attraction { toWall { face yMax; amplitude 0.2; decay 4; } }
        }
    }
    \endverbatim

    Local corner c has index bits (i, j, k) = (0 0 0) (1 0 0) (1 1 0) (0 1 0)
    (0 0 1) (1 0 1) (1 1 1) (0 1 1) for c = 0..7. Faces are xMin xMax yMin
    yMax zMin zMax (normal to xi_1, xi_2, xi_3), vertex loops as in blockMesh
    (outward normals).

    A 'subDomain' list of 4 labels splits the block between sub-domains
    (xMin xMax yMin yMax): each cell goes to the face it is nearest to in
    index space (the central block of an O-grid split along its diagonals;
    the diagonal cells are shared out evenly).

Usage
    \table
        Property   | Description                                | Required
        vertices   | 8 vertex labels                            | yes
        cells      | cell counts (n1 n2 n3)                     | yes
        grading    | expansion ratios (r1 r2 r3)                | no (1 1 1)
        subDomain  | processor label, or 4 labels to split      | no (0)
        attraction | sub-dicts: face, amplitude, decay          | no
    \endtable

SourceFiles
    bfcBlock.C
\*---------------------------------------------------------------------------*/

#ifndef bfcBlock_H
#define bfcBlock_H

#include "dictionary.H"
#include "pointField.H"
#include "FixedList.H"
#include "face.H"

namespace Foam
{
namespace bfc
{

//- Attraction of the xi_m = const coordinate surfaces towards a block face
struct attraction
{
    label face;         //!< block face 0..5
    scalar amplitude;   //!< spacing change per cell at the face (index units)
    scalar decay;       //!< exponential decay over the block (1/block length)
};


class block
{
public:

    //- Names of the 6 faces
    static const FixedList<word, 6> faceNames;

    //- Local corner loops of the 6 faces (outward)
    static const label faceCorners[6][4];

    //- Local corners of the 12 edges (edge e runs along direction e/4)
    static const label edgeCorners[12][2];

    //- Index bit of local corner c in direction d (0 or 1)
    static label cornerBit(const label c, const label d);

    //- Face number from its name (-1 if unknown)
    static label faceNumber(const word& name);

private:

    word name_;
    FixedList<label, 8> vertices_;
    FixedList<label, 3> n_;
    FixedList<scalar, 3> grading_;
    labelList subDomains_;
    List<attraction> attraction_;
    pointField points_;

public:

    //- Read and check against the vertex list (FatalIOError on bad input)
    block
    (
        const word& name,
        const dictionary& dict,
        const pointField& vertices
    );

    const word& name() const { return name_; }
    const FixedList<label, 8>& vertices() const { return vertices_; }
    label vertex(const label c) const { return vertices_[c]; }
    label nCells(const label d) const { return n_[d]; }
    label nPoints(const label d) const { return n_[d] + 1; }
    scalar grading(const label d) const { return grading_[d]; }
    const labelList& subDomains() const { return subDomains_; }
    const List<attraction>& attractions() const { return attraction_; }

    label nCells() const { return n_[0]*n_[1]*n_[2]; }
    label nPoints() const { return nPoints(0)*nPoints(1)*nPoints(2); }

    label index(const label i, const label j, const label k) const
    {
        return i + nPoints(0)*(j + nPoints(1)*k);
    }

    label cellIndex(const label i, const label j, const label k) const
    {
        return i + n_[0]*(j + n_[1]*k);
    }

    //- Index (i, j, k) of local corner c
    FixedList<label, 3> cornerIJK(const label c) const;

    //- Local corner with vertex label v (-1 if none)
    label localCorner(const label v) const;

    //- Vertex labels of face f
    face faceVertices(const label f) const;

    //- Block face whose vertices are the same set as f (-1 if none)
    label findFace(const face& f) const;

    pointField& points() { return points_; }
    const pointField& points() const { return points_; }

    const point& x(const label i, const label j, const label k) const
    {
        return points_[index(i, j, k)];
    }

    //- Sub-domain of cell (i, j, k)
    label subDomain(const label i, const label j, const label k) const;
};

} // End namespace bfc
} // End namespace Foam

#endif
