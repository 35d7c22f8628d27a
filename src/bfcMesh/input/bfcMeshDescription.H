/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::bfc::meshDescription

Description
    The geometry and topology input of system/bfcMeshDict: vertices, blocks,
    curved edges, projection surfaces and patches. Everything is checked on
    reading; bad input stops with a FatalIOError that names the block, the
    face and the keyword.

    \verbatim
    convertToMeters 0.001;
    vertices ( (0 0 0) ... );
    blocks   { <name> { vertices (...); cells (...); grading (...);
                        subDomain 0; } ... }
    edges    { <name> { type arc; vertices (1 2); point (...); } ... }
    surfaces { <name> { type cylinder; ... } ... }
    patches
    {
        walls { type wall; project drumWall; faces ((1 2 6 5) ...); }
        front { type cyclic; neighbourPatch back; faces (...); }
        back  { type cyclic; neighbourPatch front; faces (...); }
    }
    \endverbatim

    Usage
    \table
        Property        | Description                            | Required
        convertToMeters | scale applied to the written points    | no (1)
        vertices        | corner points                          | yes
        blocks          | sub-dictionary of blocks (bfcBlock.H)  | yes
        edges           | curved edges (bfcCurvedEdge.H)         | no
        surfaces        | projection surfaces (bfcSurface.H)     | no
        patches         | sub-dicts: type (patch wall cyclic symmetryPlane
                          empty), faces, [project], [neighbourPatch] | yes
    \endtable

    Every block face must be either in exactly one patch or shared with
    exactly one other block (same 4 vertex labels).

SourceFiles
    bfcMeshDescription.C
\*---------------------------------------------------------------------------*/

#ifndef bfcMeshDescription_H
#define bfcMeshDescription_H

#include "bfcBlock.H"
#include "bfcCurvedEdge.H"
#include "bfcSurface.H"
#include "PtrList.H"
#include "EdgeMap.H"
#include "Pair.H"

namespace Foam
{
namespace bfc
{

//- One patch of the output mesh
struct patchInfo
{
    word name;
    word type;
    word neighbourPatch;
    label surface;              //!< projection surface, -1 if none
    List<labelPair> blockFaces; //!< (block, face)
};


class meshDescription
{
    const dictionary& dict_;
    scalar scale_;
    pointField vertices_;
    PtrList<block> blocks_;
    PtrList<curvedEdge> edges_;
    EdgeMap<label> edgeIndex_;
    PtrList<surface> surfaces_;
    List<patchInfo> patches_;

    //- Patch of each (block, face), -1 if none
    List<FixedList<label, 6>> facePatch_;

    //- Surfaces that straight edges of projected faces are projected onto
    EdgeMap<labelList> edgeSurfaces_;

    void readEdges();
    void readSurfaces();
    void readPatches();

public:

    explicit meshDescription(const dictionary& dict);

    const dictionary& dict() const { return dict_; }
    scalar scale() const { return scale_; }
    const pointField& vertices() const { return vertices_; }

    PtrList<block>& blocks() { return blocks_; }
    const PtrList<block>& blocks() const { return blocks_; }

    const PtrList<surface>& surfaces() const { return surfaces_; }
    const List<patchInfo>& patches() const { return patches_; }

    //- Patch of face f of block b (-1: an interface)
    label facePatch(const label b, const label f) const
    {
        return facePatch_[b][f];
    }

    //- Projection surface of face f of block b (-1 if none)
    label faceSurface(const label b, const label f) const;

    //- The curved edge between vertices a and b (nullptr if straight)
    const curvedEdge* findEdge(const label a, const label b) const;

    //- Surfaces a straight edge is projected onto
    const labelList& edgeSurfaces(const label a, const label b) const;

    //- Number of sub-domains (max label + 1)
    label nSubDomains() const;
};

} // End namespace bfc
} // End namespace Foam

#endif
