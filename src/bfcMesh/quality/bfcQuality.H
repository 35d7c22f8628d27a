/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Mesh quality per block, for the algebraic start and the elliptic result
    side by side:

    - minJacobian: smallest scaled Jacobian over the 8 corners of every hex,
      det(e1, e2, e3)/(|e1||e2||e3|) of the edges leaving the corner (1 for a
      cube, <= 0 tangled)
    - maxNonOrth: largest angle [deg] between the owner-neighbour vector and
      the face normal (internal faces; as checkMesh)
    - maxSkewness: largest face skewness (OpenFOAM's definition, checkMesh)
    - maxAspectRatio: largest ratio of the longest to the shortest mean edge
      length of a cell
    - maxWallNonOrth: wall orthogonality, the largest angle [deg] between a
      wall face normal and the line from its owner cell centre to the face
      centre (0: grid lines leave the wall at right angles)

SourceFiles
    bfcQuality.C
\*---------------------------------------------------------------------------*/

#ifndef bfcQuality_H
#define bfcQuality_H

#include "bfcBlock.H"
#include "polyMesh.H"

namespace Foam
{
namespace bfc
{

struct blockQuality
{
    scalar minJacobian = GREAT;
    scalar maxNonOrth = 0;
    scalar maxSkewness = 0;
    scalar maxAspectRatio = 0;
    scalar maxWallNonOrth = 0;
    scalar volume = 0;
};

//- Smallest scaled corner Jacobian of the cells of a block
scalar minJacobian(const block& blk);

//- Largest cell aspect ratio of a block
scalar maxAspectRatio(const block& blk);

//- Quality per block of a mesh whose cells are ordered block by block
List<blockQuality> evaluateQuality
(
    const polyMesh& mesh,
    const PtrList<block>& blocks
);

//- Whole-mesh summary (worst over blocks, total volume)
blockQuality overall(const List<blockQuality>& q);

//- Table of the algebraic and elliptic quality side by side
void writeQualityReport
(
    Ostream& os,
    const PtrList<block>& blocks,
    const List<blockQuality>& algebraic,
    const List<blockQuality>& elliptic
);

} // End namespace bfc
} // End namespace Foam

#endif
