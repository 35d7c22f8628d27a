/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcQuality.H"
#include "primitiveMeshTools.H"
#include "wallPolyPatch.H"
#include "unitConversion.H"
#include "IOmanip.H"

Foam::scalar Foam::bfc::minJacobian(const block& blk)
{
    scalar Jmin = GREAT;
    for (label k = 0; k < blk.nCells(2); ++k)
    for (label j = 0; j < blk.nCells(1); ++j)
    for (label i = 0; i < blk.nCells(0); ++i)
    {
        for (label c = 0; c < 8; ++c)
        {
            const label a = block::cornerBit(c, 0);
            const label b = block::cornerBit(c, 1);
            const label d = block::cornerBit(c, 2);
            const point& x0 = blk.x(i + a, j + b, k + d);
            const label sa = a ? -1 : 1;
            const label sb = b ? -1 : 1;
            const label sd = d ? -1 : 1;
            const vector e1 = sa*(blk.x(i + 1 - a, j + b, k + d) - x0);
            const vector e2 = sb*(blk.x(i + a, j + 1 - b, k + d) - x0);
            const vector e3 = sd*(blk.x(i + a, j + b, k + 1 - d) - x0);
            const scalar l = mag(e1)*mag(e2)*mag(e3);
            const scalar J = l > VSMALL ? ((e1 ^ e2) & e3)/l : -1;
            Jmin = min(Jmin, J);
        }
    }
    return Jmin;
}


Foam::scalar Foam::bfc::maxAspectRatio(const block& blk)
{
    scalar arMax = 0;
    for (label k = 0; k < blk.nCells(2); ++k)
    for (label j = 0; j < blk.nCells(1); ++j)
    for (label i = 0; i < blk.nCells(0); ++i)
    {
        scalar l[3] = {0, 0, 0};
        for (label a = 0; a < 2; ++a)
        for (label b = 0; b < 2; ++b)
        {
            l[0] += 0.25*mag(blk.x(i + 1, j + a, k + b) - blk.x(i, j + a, k + b));
            l[1] += 0.25*mag(blk.x(i + a, j + 1, k + b) - blk.x(i + a, j, k + b));
            l[2] += 0.25*mag(blk.x(i + a, j + b, k + 1) - blk.x(i + a, j + b, k));
        }
        const scalar lo = min(l[0], min(l[1], l[2]));
        const scalar hi = max(l[0], max(l[1], l[2]));
        arMax = max(arMax, lo > VSMALL ? hi/lo : GREAT);
    }
    return arMax;
}


Foam::List<Foam::bfc::blockQuality> Foam::bfc::evaluateQuality
(
    const polyMesh& mesh,
    const PtrList<block>& blocks
)
{
    List<blockQuality> q(blocks.size());

    labelList cellBlock(mesh.nCells(), -1);
    label start = 0;
    forAll(blocks, b)
    {
        for (label c = 0; c < blocks[b].nCells(); ++c)
        {
            cellBlock[start + c] = b;
        }
        start += blocks[b].nCells();
        q[b].minJacobian = minJacobian(blocks[b]);
        q[b].maxAspectRatio = maxAspectRatio(blocks[b]);
    }

    const scalarField& V = mesh.cellVolumes();
    forAll(V, c)
    {
        q[cellBlock[c]].volume += V[c];
    }

    const vectorField& C = mesh.cellCentres();
    const vectorField& Cf = mesh.faceCentres();
    const vectorField& Sf = mesh.faceAreas();

    const tmp<scalarField> tortho =
        primitiveMeshTools::faceOrthogonality(mesh, Sf, C);
    const tmp<scalarField> tskew =
        primitiveMeshTools::faceSkewness(mesh, mesh.points(), Cf, Sf, C);

    const labelList& own = mesh.faceOwner();
    for (label f = 0; f < mesh.nInternalFaces(); ++f)
    {
        blockQuality& bq = q[cellBlock[own[f]]];
        const scalar angle =
            radToDeg(std::acos(min(scalar(1), max(scalar(-1), tortho()[f]))));
        bq.maxNonOrth = max(bq.maxNonOrth, angle);
        bq.maxSkewness = max(bq.maxSkewness, tskew()[f]);
    }

    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        const bool isWall = isA<wallPolyPatch>(pp);
        forAll(pp, i)
        {
            const label f = pp.start() + i;
            blockQuality& bq = q[cellBlock[own[f]]];
            bq.maxSkewness = max(bq.maxSkewness, tskew()[f]);
            if (!isWall) continue;
            const vector d = Cf[f] - C[own[f]];
            const scalar cosA = (d & Sf[f])/max(mag(d)*mag(Sf[f]), VSMALL);
            const scalar angle =
                radToDeg(std::acos(min(scalar(1), max(scalar(-1), cosA))));
            bq.maxWallNonOrth = max(bq.maxWallNonOrth, angle);
        }
    }

    return q;
}


Foam::bfc::blockQuality Foam::bfc::overall(const List<blockQuality>& q)
{
    blockQuality all;
    for (const blockQuality& b : q)
    {
        all.minJacobian = min(all.minJacobian, b.minJacobian);
        all.maxNonOrth = max(all.maxNonOrth, b.maxNonOrth);
        all.maxSkewness = max(all.maxSkewness, b.maxSkewness);
        all.maxAspectRatio = max(all.maxAspectRatio, b.maxAspectRatio);
        all.maxWallNonOrth = max(all.maxWallNonOrth, b.maxWallNonOrth);
        all.volume += b.volume;
    }
    return all;
}


void Foam::bfc::writeQualityReport
(
    Ostream& os,
    const PtrList<block>& blocks,
    const List<blockQuality>& algebraic,
    const List<blockQuality>& elliptic
)
{
    const bool haveE = elliptic.size() == algebraic.size();

    os  << "# bfcMesh quality report: algebraic (TFI) start"
        << (haveE ? " | elliptic result" : "") << nl
        << "# minJacobian: scaled corner Jacobian (1 = cube); maxNonOrth,"
        << " maxWallNonOrth in degrees" << nl;

    auto row = [&](const word& name, const blockQuality& a, const blockQuality* e)
    {
        os  << setw(14) << name;
        auto cols = [&](const blockQuality& x)
        {
            os  << ' ' << setw(11) << x.minJacobian
                << ' ' << setw(11) << x.maxNonOrth
                << ' ' << setw(11) << x.maxSkewness
                << ' ' << setw(11) << x.maxAspectRatio
                << ' ' << setw(11) << x.maxWallNonOrth;
        };
        cols(a);
        if (e)
        {
            os  << "  |";
            cols(*e);
        }
        os  << nl;
    };

    const auto oldPrec = os.precision(4);
    auto heads = [&]()
    {
        os  << ' ' << setw(11) << "minJac" << ' ' << setw(11) << "maxNonOrth"
            << ' ' << setw(11) << "maxSkew" << ' ' << setw(11) << "maxAspect"
            << ' ' << setw(11) << "maxWallNO";
    };
    os  << setw(14) << "# block";
    heads();
    if (haveE)
    {
        os  << "  |";
        heads();
    }
    os  << nl;

    forAll(blocks, b)
    {
        row(blocks[b].name(), algebraic[b], haveE ? &elliptic[b] : nullptr);
    }
    const blockQuality a = overall(algebraic);
    if (haveE)
    {
        const blockQuality e = overall(elliptic);
        row("all", a, &e);
    }
    else
    {
        row("all", a, nullptr);
    }
    os.precision(10);
    os  << "# total volume [m^3]: algebraic " << a.volume;
    if (haveE) os << "  elliptic " << overall(elliptic).volume;
    os  << nl;
    os.precision(oldPrec);
}
