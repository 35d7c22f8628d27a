/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::bfc::interfaces

Description
    The conformal interfaces between blocks: a block face that is in no
    patch must have the same 4 vertex labels as exactly one face of another
    block, with the same cell counts along both face directions. Builds the
    global point numbering (shared points merged), keeps shared points
    identical, and gives the elliptic solver the ghost points across each
    interface.

    Errors (FatalIOError on the bfcMeshDict): a face in no patch and shared
    with no block (keyword 'patches'); a face that overlaps a face of another
    block without sharing its vertices (keyword 'vertices'); cell counts that
    disagree across an interface (keyword 'cells'); shared face points that
    do not coincide after the algebraic start (keywords 'grading', 'edges').

SourceFiles
    bfcInterfaces.C
\*---------------------------------------------------------------------------*/

#ifndef bfcInterfaces_H
#define bfcInterfaces_H

#include "bfcMeshDescription.H"

namespace Foam
{
namespace bfc
{

class interfaces
{
public:

    struct shared
    {
        label blockA, faceA, blockB, faceB;
        label v0, v1, v3;   //!< vertex labels of A's face corners 0, 1, 3
        label n1, n2;       //!< cells along v0->v1 and v0->v3
    };

    //- A ghost point of a block (one layer outside a shared face) and the
    //  neighbour block's point it copies
    struct ghost
    {
        FixedList<label, 3> ijk;    //!< -1 or n+1 in the face-normal direction
        label block;
        label point;
    };

private:

    const meshDescription& desc_;
    List<shared> shared_;
    labelList offsets_;
    labelList globalPoint_;     //!< per (offset + local point)
    label nGlobal_;
    List<List<ghost>> ghosts_;
    labelList ownerBlock_;      //!< per global point
    labelList ownerPoint_;      //!< per global point

    //- Is face f of block b one side of an interface (index into shared_)
    List<FixedList<label, 6>> faceShared_;

    void find();
    void number();
    void makeGhosts();

public:

    explicit interfaces(const meshDescription& desc);

    //- Index (i, j, k) in block b of the face point (s, t), s along
    //  v0->v1 and t along v0->v3
    static FixedList<label, 3> faceIJK
    (
        const block& blk,
        const label v0,
        const label v1,
        const label v3,
        const label s,
        const label t
    );

    const List<shared>& sharedFaces() const { return shared_; }

    //- Whether face f of block b is an interface
    bool isShared(const label b, const label f) const
    {
        return faceShared_[b][f] >= 0;
    }

    label nGlobalPoints() const { return nGlobal_; }

    label globalPoint(const label b, const label p) const
    {
        return globalPoint_[offsets_[b] + p];
    }

    //- Check that shared points coincide, then make them identical
    //  (average); FatalIOError if they are further apart than tol*edge
    void checkAndMerge(PtrList<block>& blocks, const scalar tol = 1e-6) const;

    //- Average shared points over the blocks that hold them
    void merge(PtrList<block>& blocks) const;

    //- Copy every shared point from its owner (the first block holding it)
    void copyFromOwner(PtrList<block>& blocks) const;

    //- Whether block b owns its point p (true for unshared points)
    bool owner(const label b, const label p) const
    {
        return ownerBlock_[globalPoint(b, p)] == b;
    }

    //- The ghost points of block b
    const List<ghost>& ghosts(const label b) const { return ghosts_[b]; }

    //- Merged point list
    pointField globalPoints(const PtrList<block>& blocks) const;
};

} // End namespace bfc
} // End namespace Foam

#endif
