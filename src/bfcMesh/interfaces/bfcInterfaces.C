/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcInterfaces.H"

namespace
{
using namespace Foam;

label findRoot(labelList& parent, label i)
{
    while (parent[i] != i)
    {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

} // End anonymous namespace


Foam::FixedList<Foam::label, 3> Foam::bfc::interfaces::faceIJK
(
    const block& blk,
    const label v0,
    const label v1,
    const label v3,
    const label s,
    const label t
)
{
    const FixedList<label, 3> o = blk.cornerIJK(blk.localCorner(v0));
    const FixedList<label, 3> a = blk.cornerIJK(blk.localCorner(v1));
    const FixedList<label, 3> c = blk.cornerIJK(blk.localCorner(v3));
    FixedList<label, 3> ijk(o);
    for (label d = 0; d < 3; ++d)
    {
        const label sa = (a[d] > o[d]) - (a[d] < o[d]);
        const label sc = (c[d] > o[d]) - (c[d] < o[d]);
        ijk[d] += sa*s + sc*t;
    }
    return ijk;
}


Foam::bfc::interfaces::interfaces(const meshDescription& desc)
:
    desc_(desc),
    nGlobal_(0)
{
    find();
    number();
    makeGhosts();
}


void Foam::bfc::interfaces::find()
{
    const PtrList<block>& blocks = desc_.blocks();
    const pointField& verts = desc_.vertices();
    const dictionary& dict = desc_.dict();

    faceShared_.setSize(blocks.size(), FixedList<label, 6>(-1));

    forAll(blocks, b)
    {
        for (label f = 0; f < 6; ++f)
        {
            if (desc_.facePatch(b, f) >= 0 || faceShared_[b][f] >= 0) continue;

            const face fv = blocks[b].faceVertices(f);

            label partnerB = -1, partnerF = -1;
            forAll(blocks, b2)
            {
                for (label f2 = 0; f2 < 6; ++f2)
                {
                    if (b2 == b && f2 == f) continue;
                    if (face::sameVertices(blocks[b2].faceVertices(f2), fv))
                    {
                        if (partnerB >= 0)
                        {
                            FatalIOErrorInFunction(dict)
                                << "block " << blocks[b].name() << " face "
                                << block::faceNames[f] << " " << fv
                                << " is shared by more than two blocks"
                                << " (keyword 'vertices')"
                                << exit(FatalIOError);
                        }
                        partnerB = b2;
                        partnerF = f2;
                    }
                }
            }

            if (partnerB < 0)
            {
                // Overlapping, but not sharing its vertices?
                const point c = fv.centre(verts);
                const scalar size = fv.mag(verts);
                forAll(blocks, b2)
                {
                    for (label f2 = 0; f2 < 6; ++f2)
                    {
                        if (b2 == b) continue;
                        if (desc_.facePatch(b2, f2) >= 0) continue;
                        const face fv2 = blocks[b2].faceVertices(f2);
                        label common = 0;
                        for (const label v : fv2) common += fv.found(v);
                        const scalar dist = mag(fv2.centre(verts) - c);
                        if (common >= 2 || dist < 1e-3*std::sqrt(size))
                        {
                            FatalIOErrorInFunction(dict)
                                << "non-matching shared face: block "
                                << blocks[b].name() << " face "
                                << block::faceNames[f] << " " << fv
                                << " and block " << blocks[b2].name()
                                << " face " << block::faceNames[f2] << " "
                                << fv2 << " touch but do not have the same"
                                << " vertices (keyword 'vertices')"
                                << exit(FatalIOError);
                        }
                    }
                }

                FatalIOErrorInFunction(dict)
                    << "block " << blocks[b].name() << " face "
                    << block::faceNames[f] << " " << fv
                    << " is in no patch and shared with no other block:"
                    << " add it to a patch (keyword 'patches', 'faces')"
                    << exit(FatalIOError);
            }

            shared sh;
            sh.blockA = b;
            sh.faceA = f;
            sh.blockB = partnerB;
            sh.faceB = partnerF;
            sh.v0 = fv[0];
            sh.v1 = fv[1];
            sh.v3 = fv[3];

            const block& A = blocks[b];
            const block& B = blocks[partnerB];
            label nA[2], nB[2];
            const label vEnd[2] = {sh.v1, sh.v3};
            for (label a = 0; a < 2; ++a)
            {
                const FixedList<label, 3> oA = A.cornerIJK(A.localCorner(sh.v0));
                const FixedList<label, 3> eA = A.cornerIJK(A.localCorner(vEnd[a]));
                const FixedList<label, 3> oB = B.cornerIJK(B.localCorner(sh.v0));
                const FixedList<label, 3> eB = B.cornerIJK(B.localCorner(vEnd[a]));
                nA[a] = nB[a] = 0;
                for (label d = 0; d < 3; ++d)
                {
                    nA[a] += mag(eA[d] - oA[d]);
                    nB[a] += mag(eB[d] - oB[d]);
                }
            }
            if (nA[0] != nB[0] || nA[1] != nB[1])
            {
                FatalIOErrorInFunction(dict)
                    << "cell counts disagree across the interface between"
                    << " block " << A.name() << " face " << block::faceNames[f]
                    << " (" << nA[0] << ' ' << nA[1] << ") and block "
                    << B.name() << " face " << block::faceNames[partnerF]
                    << " (" << nB[0] << ' ' << nB[1] << ") (keyword 'cells')"
                    << exit(FatalIOError);
            }
            sh.n1 = nA[0];
            sh.n2 = nA[1];

            faceShared_[b][f] = shared_.size();
            faceShared_[partnerB][partnerF] = shared_.size();
            shared_.append(sh);
        }
    }
}


void Foam::bfc::interfaces::number()
{
    const PtrList<block>& blocks = desc_.blocks();

    offsets_.setSize(blocks.size() + 1, 0);
    forAll(blocks, b)
    {
        offsets_[b + 1] = offsets_[b] + blocks[b].nPoints();
    }

    labelList parent(identity(offsets_.last()));

    for (const shared& sh : shared_)
    {
        const block& A = blocks[sh.blockA];
        const block& B = blocks[sh.blockB];
        for (label t = 0; t <= sh.n2; ++t)
        {
            for (label s = 0; s <= sh.n1; ++s)
            {
                const FixedList<label, 3> a = faceIJK(A, sh.v0, sh.v1, sh.v3, s, t);
                const FixedList<label, 3> c = faceIJK(B, sh.v0, sh.v1, sh.v3, s, t);
                const label ra = findRoot(parent, offsets_[sh.blockA] + A.index(a[0], a[1], a[2]));
                const label rb = findRoot(parent, offsets_[sh.blockB] + B.index(c[0], c[1], c[2]));
                if (ra != rb) parent[max(ra, rb)] = min(ra, rb);
            }
        }
    }

    globalPoint_.setSize(offsets_.last(), -1);
    labelList rootLabel(offsets_.last(), -1);
    nGlobal_ = 0;
    forAll(globalPoint_, i)
    {
        const label r = findRoot(parent, i);
        if (rootLabel[r] < 0) rootLabel[r] = nGlobal_++;
        globalPoint_[i] = rootLabel[r];
    }

    ownerBlock_.setSize(nGlobal_ > 0 ? nGlobal_ : 1, -1);
    ownerPoint_.setSize(nGlobal_ > 0 ? nGlobal_ : 1, -1);
    forAll(blocks, b)
    {
        for (label p = 0; p < blocks[b].nPoints(); ++p)
        {
            const label g = globalPoint_[offsets_[b] + p];
            if (ownerBlock_[g] < 0)
            {
                ownerBlock_[g] = b;
                ownerPoint_[g] = p;
            }
        }
    }
}


void Foam::bfc::interfaces::copyFromOwner(PtrList<block>& blocks) const
{
    forAll(blocks, b)
    {
        pointField& x = blocks[b].points();
        forAll(x, p)
        {
            const label g = globalPoint(b, p);
            if (ownerBlock_[g] != b)
            {
                x[p] = blocks[ownerBlock_[g]].points()[ownerPoint_[g]];
            }
        }
    }
}


void Foam::bfc::interfaces::makeGhosts()
{
    const PtrList<block>& blocks = desc_.blocks();
    ghosts_.setSize(blocks.size());

    for (const shared& sh : shared_)
    {
        for (label side = 0; side < 2; ++side)
        {
            const label bHere = side == 0 ? sh.blockA : sh.blockB;
            const label fHere = side == 0 ? sh.faceA : sh.faceB;
            const label bThere = side == 0 ? sh.blockB : sh.blockA;
            const label fThere = side == 0 ? sh.faceB : sh.faceA;
            const block& H = blocks[bHere];
            const block& T = blocks[bThere];

            const label dH = fHere/2;
            const label outH = fHere % 2 ? 1 : -1;
            const label dT = fThere/2;
            const label inT = fThere % 2 ? -1 : 1;

            if (T.nCells(dT) < 1) continue;

            for (label t = 0; t <= sh.n2; ++t)
            {
                for (label s = 0; s <= sh.n1; ++s)
                {
                    ghost g;
                    g.ijk = faceIJK(H, sh.v0, sh.v1, sh.v3, s, t);
                    g.ijk[dH] += outH;
                    FixedList<label, 3> q = faceIJK(T, sh.v0, sh.v1, sh.v3, s, t);
                    q[dT] += inT;
                    g.block = bThere;
                    g.point = T.index(q[0], q[1], q[2]);
                    ghosts_[bHere].append(g);
                }
            }
        }
    }
}


void Foam::bfc::interfaces::checkAndMerge
(
    PtrList<block>& blocks,
    const scalar tol
) const
{
    for (const shared& sh : shared_)
    {
        const block& A = blocks[sh.blockA];
        const block& B = blocks[sh.blockB];
        const FixedList<label, 3> a1 = faceIJK(A, sh.v0, sh.v1, sh.v3, 1, 0);
        const FixedList<label, 3> a0 = faceIJK(A, sh.v0, sh.v1, sh.v3, 0, 0);
        const scalar h = mag
        (
            A.x(a1[0], a1[1], a1[2]) - A.x(a0[0], a0[1], a0[2])
        );

        scalar maxDist = 0;
        for (label t = 0; t <= sh.n2; ++t)
        {
            for (label s = 0; s <= sh.n1; ++s)
            {
                const FixedList<label, 3> a = faceIJK(A, sh.v0, sh.v1, sh.v3, s, t);
                const FixedList<label, 3> c = faceIJK(B, sh.v0, sh.v1, sh.v3, s, t);
                maxDist = max
                (
                    maxDist,
                    mag(A.x(a[0], a[1], a[2]) - B.x(c[0], c[1], c[2]))
                );
            }
        }
        if (maxDist > tol*max(h, VSMALL) + VSMALL)
        {
            FatalIOErrorInFunction(desc_.dict())
                << "non-matching shared face: the points of block " << A.name()
                << " face " << block::faceNames[sh.faceA] << " and block "
                << B.name() << " face " << block::faceNames[sh.faceB]
                << " differ by up to " << maxDist << " (first cell " << h
                << "): the grading or the edges of the two blocks disagree"
                << " (keywords 'grading', 'edges')" << exit(FatalIOError);
        }
    }

    merge(blocks);
}


void Foam::bfc::interfaces::merge(PtrList<block>& blocks) const
{
    pointField sum(nGlobal_, Zero);
    labelList count(nGlobal_, 0);
    forAll(blocks, b)
    {
        const pointField& x = blocks[b].points();
        forAll(x, p)
        {
            const label g = globalPoint(b, p);
            sum[g] += x[p];
            ++count[g];
        }
    }
    forAll(blocks, b)
    {
        pointField& x = blocks[b].points();
        forAll(x, p)
        {
            const label g = globalPoint(b, p);
            if (count[g] > 1) x[p] = sum[g]/count[g];
        }
    }
}


Foam::pointField Foam::bfc::interfaces::globalPoints
(
    const PtrList<block>& blocks
) const
{
    pointField pts(nGlobal_);
    forAll(blocks, b)
    {
        const pointField& x = blocks[b].points();
        forAll(x, p)
        {
            pts[globalPoint(b, p)] = x[p];
        }
    }
    return pts;
}
