/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcPolyMeshWriter.H"
#include "cellModel.H"
#include "cellShapeList.H"
#include "cellZone.H"

#include <vector>

namespace
{
using namespace Foam;

//- Faces of patch p, in block order
faceList patchFaces
(
    const bfc::patchInfo& p,
    const bfc::interfaces& ifaces,
    const PtrList<bfc::block>& blocks
)
{
    DynamicList<face> faces;
    for (const labelPair& bf : p.blockFaces)
    {
        const label b = bf.first();
        const label f = bf.second();
        const bfc::block& blk = blocks[b];
        const label v0 = blk.vertex(bfc::block::faceCorners[f][0]);
        const label v1 = blk.vertex(bfc::block::faceCorners[f][1]);
        const label v3 = blk.vertex(bfc::block::faceCorners[f][3]);


        // counts along v0->v1 and v0->v3
        label n1 = 0, n2 = 0;
        {
            const FixedList<label, 3> o = blk.cornerIJK(bfc::block::faceCorners[f][0]);
            const FixedList<label, 3> a = blk.cornerIJK(bfc::block::faceCorners[f][1]);
            const FixedList<label, 3> c = blk.cornerIJK(bfc::block::faceCorners[f][3]);
            for (label d = 0; d < 3; ++d)
            {
                n1 += mag(a[d] - o[d]);
                n2 += mag(c[d] - o[d]);
            }
        }

        auto gp = [&](const label s, const label t) -> label
        {
            const FixedList<label, 3> q =
                bfc::interfaces::faceIJK(blk, v0, v1, v3, s, t);
            return ifaces.globalPoint(b, blk.index(q[0], q[1], q[2]));
        };

        for (label t = 0; t < n2; ++t)
        {
            for (label s = 0; s < n1; ++s)
            {
                face fc(4);
                fc[0] = gp(s, t);
                fc[1] = gp(s + 1, t);
                fc[2] = gp(s + 1, t + 1);
                fc[3] = gp(s, t + 1);
                faces.append(fc);
            }
        }
    }
    return faceList(std::move(faces));
}

} // End anonymous namespace


Foam::autoPtr<Foam::polyMesh> Foam::bfc::makePolyMesh
(
    const IOobject& io,
    const meshDescription& desc,
    const interfaces& ifaces,
    const PtrList<block>& blocks,
    const bool withZones
)
{
    pointField points(ifaces.globalPoints(blocks)*desc.scale());

    const cellModel& hex = cellModel::ref(cellModel::HEX);

    label nCells = 0;
    for (const block& blk : blocks) nCells += blk.nCells();

    cellShapeList shapes(nCells);
    List<labelList> zoneCells(blocks.size());
    label celli = 0;
    forAll(blocks, b)
    {
        const block& blk = blocks[b];
        zoneCells[b].setSize(blk.nCells());
        label zi = 0;
        for (label k = 0; k < blk.nCells(2); ++k)
        for (label j = 0; j < blk.nCells(1); ++j)
        for (label i = 0; i < blk.nCells(0); ++i)
        {
            labelList v(8);
            for (label c = 0; c < 8; ++c)
            {
                v[c] = ifaces.globalPoint
                (
                    b,
                    blk.index
                    (
                        i + block::cornerBit(c, 0),
                        j + block::cornerBit(c, 1),
                        k + block::cornerBit(c, 2)
                    )
                );
            }
            shapes[celli] = cellShape(hex, v);
            zoneCells[b][zi++] = celli++;
        }
    }

    const List<patchInfo>& patches = desc.patches();
    faceListList bFaces(patches.size());
    wordList names(patches.size());
    PtrList<dictionary> dicts(patches.size());

    forAll(patches, p)
    {
        names[p] = patches[p].name;
        bFaces[p] = patchFaces(patches[p], ifaces, blocks);
        dicts.set(p, new dictionary());
        dicts[p].add("type", patches[p].type);
        if (patches[p].type == "cyclic")
        {
            dicts[p].add("neighbourPatch", patches[p].neighbourPatch);
        }
    }

    // Cyclic pairs: order the second patch's faces like the first's
    forAll(patches, p)
    {
        if (patches[p].type != "cyclic") continue;
        label nbr = -1;
        forAll(patches, q)
        {
            if (names[q] == patches[p].neighbourPatch) nbr = q;
        }
        if (nbr < p) continue;

        const faceList& A = bFaces[p];
        faceList& B = bFaces[nbr];
        if (A.size() != B.size())
        {
            FatalIOErrorInFunction(desc.dict())
                << "cyclic patches " << names[p] << " (" << A.size()
                << " faces) and " << names[nbr] << " (" << B.size()
                << " faces) differ in size (keyword 'patches')"
                << exit(FatalIOError);
        }
        pointField cA(A.size()), cB(B.size());
        point mA(Zero), mB(Zero);
        forAll(A, i)
        {
            cA[i] = A[i].centre(points);
            cB[i] = B[i].centre(points);
            mA += cA[i];
            mB += cB[i];
        }
        const vector shift = (mB - mA)/max(A.size(), 1);

        faceList sorted(B.size());
        std::vector<bool> used(A.size(), false);
        forAll(A, i)
        {
            const point target = cA[i] + shift;
            label best = -1;
            scalar bestD = GREAT;
            forAll(B, j)
            {
                if (used[j]) continue;
                const scalar d = magSqr(cB[j] - target);
                if (d < bestD)
                {
                    bestD = d;
                    best = j;
                }
            }
            used[best] = true;
            sorted[i] = B[best];
        }
        B = sorted;
    }

    autoPtr<polyMesh> meshPtr
    (
        new polyMesh
        (
            io,
            std::move(points),
            shapes,
            bFaces,
            names,
            dicts,
            "defaultFaces",
            "patch"
        )
    );
    polyMesh& mesh = meshPtr.ref();

    if (withZones)
    {
        List<cellZone*> cz(blocks.size());
        forAll(blocks, b)
        {
            cz[b] = new cellZone(blocks[b].name(), zoneCells[b], b, mesh.cellZones());
        }
        mesh.addZones(List<pointZone*>(), List<faceZone*>(), cz);
    }

    return meshPtr;
}
