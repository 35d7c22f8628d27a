/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcEllipticSolver.H"
#include "demKeywordCheck.H"
#include "bfcCubicSpline.H"
#include "bfcControlFunctions.H"
#include "bfcQuality.H"
#include "symmTensor.H"
#include "clockTime.H"

#include <vector>

namespace
{
using namespace Foam;

//- Point array of a block with one ghost layer on every side
class ghostedBlock
{
public:

    label n[3];     //!< points per direction without ghosts
    label m[3];     //!< with ghosts
    pointField x;
    FixedList<pointField, 3> dx;

    explicit ghostedBlock(const bfc::block& blk)
    {
        for (label d = 0; d < 3; ++d)
        {
            n[d] = blk.nPoints(d);
            m[d] = n[d] + 2;
        }
        x.setSize(m[0]*m[1]*m[2], Zero);
        for (label d = 0; d < 3; ++d) dx[d].setSize(x.size(), Zero);
    }

    //- Index of (i, j, k), each from -1 to n
    label operator()(const label i, const label j, const label k) const
    {
        return (i + 1) + m[0]*((j + 1) + m[1]*(k + 1));
    }

    label stride(const label d) const
    {
        return d == 0 ? 1 : (d == 1 ? m[0] : m[0]*m[1]);
    }

    void load(const bfc::block& blk)
    {
        for (label k = 0; k < n[2]; ++k)
        for (label j = 0; j < n[1]; ++j)
        for (label i = 0; i < n[0]; ++i)
        {
            x[(*this)(i, j, k)] = blk.x(i, j, k);
        }
    }

    void store(bfc::block& blk) const
    {
        for (label k = 0; k < n[2]; ++k)
        for (label j = 0; j < n[1]; ++j)
        for (label i = 0; i < n[0]; ++i)
        {
            blk.points()[blk.index(i, j, k)] = x[(*this)(i, j, k)];
        }
    }

    //- Linear extrapolation into the ghost nodes not set yet ('set' marks
    //  the nodes already known: the block's points and the interface
    //  ghosts): along a direction in which the two inner nodes are known,
    //  so edge and corner ghosts follow the interface ghosts next to them
    void extrapolate(std::vector<char>& set)
    {
        for (label pass = 0; pass < 3; ++pass)
        {
            for (label d = 0; d < 3; ++d)
            {
                const label a = (d + 1) % 3;
                const label b = (d + 2) % 3;
                const label s = stride(d);
                label q[3];
                for (q[b] = -1; q[b] <= n[b]; ++q[b])
                for (q[a] = -1; q[a] <= n[a]; ++q[a])
                {
                    q[d] = -1;
                    const label g0 = (*this)(q[0], q[1], q[2]);
                    if (!set[g0] && set[g0 + s] && set[g0 + 2*s])
                    {
                        x[g0] = 2*x[g0 + s] - x[g0 + 2*s];
                        set[g0] = 1;
                    }
                    q[d] = n[d];
                    const label g1 = (*this)(q[0], q[1], q[2]);
                    if (!set[g1] && set[g1 - s] && set[g1 - 2*s])
                    {
                        x[g1] = 2*x[g1 - s] - x[g1 - 2*s];
                        set[g1] = 1;
                    }
                }
            }
        }
    }

    //- Mark the block's own nodes as known
    std::vector<char> knownNodes() const
    {
        std::vector<char> set(size_t(m[0]*m[1]*m[2]), 0);
        for (label k = 0; k < n[2]; ++k)
        for (label j = 0; j < n[1]; ++j)
        for (label i = 0; i < n[0]; ++i)
        {
            set[(*this)(i, j, k)] = 1;
        }
        return set;
    }

    //- Mirror the ghost layer of face f across a sliding surface
    void mirror(const label f, const bfc::surface& surf)
    {
        const label d = f/2;
        const label a = (d + 1) % 3;
        const label b = (d + 2) % 3;
        const label s = stride(d);
        label q[3];
        for (q[b] = -1; q[b] <= n[b]; ++q[b])
        for (q[a] = -1; q[a] <= n[a]; ++q[a])
        {
            q[d] = (f % 2) ? n[d] - 1 : 0;
            const label i0 = (*this)(q[0], q[1], q[2]);
            const label out = (f % 2) ? s : -s;
            x[i0 + out] = surf.mirror(x[i0 - out]);
        }
    }

    //- Spline slopes along every grid line of the ghosted array
    void derivatives()
    {
        for (label d = 0; d < 3; ++d)
        {
            const label a = (d + 1) % 3;
            const label b = (d + 2) % 3;
            const label s = stride(d);
            List<vector> line(m[d]), slope(m[d]);
            label q[3];
            for (q[b] = -1; q[b] <= n[b]; ++q[b])
            for (q[a] = -1; q[a] <= n[a]; ++q[a])
            {
                q[d] = -1;
                const label i0 = (*this)(q[0], q[1], q[2]);
                for (label t = 0; t < m[d]; ++t) line[t] = x[i0 + t*s];
                bfc::splineDerivative(line, slope);
                for (label t = 0; t < m[d]; ++t) dx[d][i0 + t*s] = slope[t];
            }
        }
    }
};

} // End anonymous namespace


Foam::bfc::ellipticSolver::settings::settings(const dictionary& dict)
:
    maxIter(dict.getOrDefault<label>("maxIter", 1000)),
    tolerance(dict.getOrDefault<scalar>("tolerance", 1e-6)),
    relTol(dict.getOrDefault<scalar>("relTol", 0)),
    relaxation(dict.getOrDefault<scalar>("relaxation", 1)),
    boundaryControl(true),
    divergenceFactor(dict.getOrDefault<scalar>("divergenceFactor", 1e3)),
    reportInterval(max(dict.getOrDefault<label>("reportInterval", 1), 1)),
    moveBlockEdges(dict.getOrDefault<bool>("moveBlockEdges", false))
{
    checkDemKeywords
    (
        dict,
        {"maxIter", "tolerance", "relTol", "relaxation", "divergenceFactor",
         "reportInterval", "moveBlockEdges", "controlFunctions"},
        "bfcMeshDict elliptic", false
    );
    const word cf(dict.getOrDefault<word>("controlFunctions", "boundary"));
    if (cf == "none")
    {
        boundaryControl = false;
    }
    else if (cf != "boundary")
    {
        FatalIOErrorInFunction(dict)
            << "unknown keyword 'controlFunctions' value " << cf << nl
            << "Allowed values: (boundary none)" << exit(FatalIOError);
    }
    if (relaxation <= 0 || maxIter < 0)
    {
        FatalIOErrorInFunction(dict)
            << "keyword 'relaxation' must be > 0 and 'maxIter' >= 0"
            << exit(FatalIOError);
    }
}


Foam::bfc::ellipticSolver::ellipticSolver
(
    const meshDescription& desc,
    const interfaces& ifaces,
    const dictionary& ellipticDict
)
:
    desc_(desc),
    interfaces_(ifaces),
    settings_(ellipticDict),
    nIter_(0),
    converged_(false)
{}


void Foam::bfc::ellipticSolver::solve
(
    PtrList<block>& blocks,
    const bool report
)
{
    history_.clear();
    nIter_ = 0;
    converged_ = false;
    if (settings_.maxIter == 0) return;

    const label nBlocks = blocks.size();

    // Face kinds: 0 fixed, 1 interface, 2 sliding (surface index in slideSurf)
    List<FixedList<label, 6>> kind(nBlocks, FixedList<label, 6>(0));
    List<FixedList<label, 6>> slideSurf(nBlocks, FixedList<label, 6>(-1));
    forAll(blocks, b)
    {
        for (label f = 0; f < 6; ++f)
        {
            if (interfaces_.isShared(b, f))
            {
                kind[b][f] = 1;
            }
            else
            {
                const label s = desc_.faceSurface(b, f);
                if (s >= 0 && desc_.surfaces()[s].slide())
                {
                    kind[b][f] = 2;
                    slideSurf[b][f] = s;
                }
            }
        }
    }

    // Points that move: decided per block, then and-ed over shared points
    const label nGlobal = interfaces_.nGlobalPoints();
    boolList globalMove(nGlobal > 0 ? nGlobal : 1, true);
    List<boolList> move(nBlocks);
    forAll(blocks, b)
    {
        const block& blk = blocks[b];
        move[b].setSize(blk.nPoints(), false);
        for (label k = 0; k <= blk.nCells(2); ++k)
        for (label j = 0; j <= blk.nCells(1); ++j)
        for (label i = 0; i <= blk.nCells(0); ++i)
        {
            const label q[3] = {i, j, k};
            label nOn = 0, nShared = 0, nSlide = 0;
            label lastSurf = -1;
            bool ok = true;
            for (label d = 0; d < 3; ++d)
            {
                label f = -1;
                if (q[d] == 0) f = 2*d;
                else if (q[d] == blk.nCells(d)) f = 2*d + 1;
                if (f < 0) continue;
                ++nOn;
                if (kind[b][f] == 0) ok = false;
                if (kind[b][f] == 1) ++nShared;
                if (kind[b][f] == 2)
                {
                    // two faces of one block on the same surface meet at a
                    // corner line of the block: it stays
                    if (slideSurf[b][f] == lastSurf) ok = false;
                    lastSurf = slideSurf[b][f];
                    ++nSlide;
                }
            }
            if (nOn >= 3 || nShared >= 2) ok = false;
            const label p = blk.index(i, j, k);
            move[b][p] = ok;
            if (!ok) globalMove[interfaces_.globalPoint(b, p)] = false;
        }
    }
    forAll(blocks, b)
    {
        forAll(move[b], p)
        {
            move[b][p] =
                move[b][p]
             && globalMove[interfaces_.globalPoint(b, p)]
             && interfaces_.owner(b, p);
        }
    }

    // Block edges inside the domain where no structured stencil exists
    // (two interfaces meet: the corners of an O-grid's central block): with
    // moveBlockEdges they move to the average of their edge neighbours in
    // all blocks, which evens out the angles around them, and back onto
    // sliding surfaces; otherwise they stay
    const label nG = max(interfaces_.nGlobalPoints(), label(1));
    std::vector<char> fixedG(size_t(nG), 0);
    std::vector<char> isEdge(size_t(nG), 0);
    List<DynamicList<label>> slideOf(nG);
    forAll(blocks, b)
    {
        const block& blk = blocks[b];
        for (label k = 0; k <= blk.nCells(2); ++k)
        for (label j = 0; j <= blk.nCells(1); ++j)
        for (label i = 0; i <= blk.nCells(0); ++i)
        {
            const label q[3] = {i, j, k};
            const label g = interfaces_.globalPoint(b, blk.index(i, j, k));
            label nShared = 0, nOn = 0;
            for (label d = 0; d < 3; ++d)
            {
                label f = -1;
                if (q[d] == 0) f = 2*d;
                else if (q[d] == blk.nCells(d)) f = 2*d + 1;
                if (f < 0) continue;
                ++nOn;
                if (kind[b][f] == 0) fixedG[g] = 1;
                if (kind[b][f] == 1) ++nShared;
                if (kind[b][f] == 2)
                {
                    const label sf = slideSurf[b][f];
                    if (slideOf[g].found(sf) && nOn > 1 && nShared == 0)
                    {
                        fixedG[g] = 1;  // two faces of a block on one surface
                    }
                    if (!slideOf[g].found(sf)) slideOf[g].append(sf);
                }
            }
            if (nShared >= 2) isEdge[g] = 1;
            if (nOn == 3 && nShared < 2) fixedG[g] = 1;
        }
    }
    DynamicList<label> edgePoints;
    List<DynamicList<label>> edgeNbrs(nG);
    forAll(blocks, b)
    {
        const block& blk = blocks[b];
        for (label k = 0; k <= blk.nCells(2); ++k)
        for (label j = 0; j <= blk.nCells(1); ++j)
        for (label i = 0; i <= blk.nCells(0); ++i)
        {
            const label g = interfaces_.globalPoint(b, blk.index(i, j, k));
            if (!settings_.moveBlockEdges) continue;
            if (!isEdge[g] || fixedG[g] || slideOf[g].size() > 1) continue;
            if (interfaces_.owner(b, blk.index(i, j, k)))
            {
                edgePoints.append(g);
            }
            const label q[3] = {i, j, k};
            for (label d = 0; d < 3; ++d)
            {
                for (const label step : {-1, 1})
                {
                    label r[3] = {q[0], q[1], q[2]};
                    r[d] += step;
                    if (r[d] < 0 || r[d] > blk.nCells(d)) continue;
                    const label gn =
                        interfaces_.globalPoint(b, blk.index(r[0], r[1], r[2]));
                    if (!edgeNbrs[g].found(gn)) edgeNbrs[g].append(gn);
                }
            }
        }
    }

    // Control functions and mean cell size from the algebraic start
    List<FixedList<scalarField, 3>> phi(nBlocks);
    scalarList h(nBlocks, scalar(0));
    forAll(blocks, b)
    {
        const block& blk = blocks[b];
        phi[b] = controlFunctions(blk, settings_.boundaryControl);
        scalar sum = 0;
        label cnt = 0;
        for (label k = 0; k <= blk.nCells(2); ++k)
        for (label j = 0; j <= blk.nCells(1); ++j)
        for (label i = 0; i < blk.nCells(0); ++i)
        {
            sum += mag(blk.x(i + 1, j, k) - blk.x(i, j, k));
            ++cnt;
        }
        h[b] = max(sum/max(cnt, 1), VSMALL);
    }

    PtrList<ghostedBlock> G(nBlocks);
    forAll(blocks, b) G.set(b, new ghostedBlock(blocks[b]));

    scalarList first(nBlocks, scalar(-1));
    const scalar omega = settings_.relaxation;
    clockTime clock;

    auto fillGhosts = [&](const label b)
    {
            ghostedBlock& g = G[b];
            g.load(blocks[b]);
            std::vector<char> set(g.knownNodes());
            for (const interfaces::ghost& gh : interfaces_.ghosts(b))
            {
                const label gi = g(gh.ijk[0], gh.ijk[1], gh.ijk[2]);
                g.x[gi] = blocks[gh.block].points()[gh.point];
                set[gi] = 1;
            }
            g.extrapolate(set);
            for (label f = 0; f < 6; ++f)
            {
                if (kind[b][f] == 2)
                {
                    g.mirror(f, desc_.surfaces()[slideSurf[b][f]]);
                }
            }
            g.derivatives();
    };

    for (label iter = 1; iter <= settings_.maxIter; ++iter)
    {
        // Ghosts from the current points of all blocks
        forAll(blocks, b)
        {
            fillGhosts(b);
        }

        scalar maxRes = 0;
        scalarList res(nBlocks, scalar(0));

        forAll(blocks, b)
        {
            const block& blk = blocks[b];
            ghostedBlock& g = G[b];
            const label s[3] = {g.stride(0), g.stride(1), g.stride(2)};
            scalar sumSqr = 0;
            label nMoved = 0;

            for (label k = 0; k <= blk.nCells(2); ++k)
            for (label j = 0; j <= blk.nCells(1); ++j)
            for (label i = 0; i <= blk.nCells(0); ++i)
            {
                const label p = blk.index(i, j, k);
                if (!move[b][p]) continue;
                const label c = g(i, j, k);

                const vector& x0 = g.dx[0][c];
                const vector& x1 = g.dx[1][c];
                const vector& x2 = g.dx[2][c];
                const symmTensor gCov
                (
                    x0 & x0, x0 & x1, x0 & x2,
                             x1 & x1, x1 & x2,
                                      x2 & x2
                );
                const scalar detG = det(gCov);
                if (!(detG > VSMALL*pow6(h[b])))
                {
                    continue;
                }
                const symmTensor gCon = inv(gCov);

                // starred cross derivatives (symmetrised)
                auto cross = [&](const label pd, const label qd) -> vector
                {
                    return 0.25*
                    (
                        g.dx[pd][c + s[qd]] - g.dx[pd][c - s[qd]]
                      + g.dx[qd][c + s[pd]] - g.dx[qd][c - s[pd]]
                    );
                };

                vector rhs =
                    2*
                    (
                        gCon.xy()*cross(0, 1)
                      + gCon.xz()*cross(0, 2)
                      + gCon.yz()*cross(1, 2)
                    );

                const scalar gd[3] = {gCon.xx(), gCon.yy(), gCon.zz()};
                const vector* xm[3] = {&x0, &x1, &x2};
                scalar diag = 0;
                for (label r = 0; r < 3; ++r)
                {
                    rhs += gd[r]*(g.x[c + s[r]] + g.x[c - s[r]]);
                    rhs += gd[r]*phi[b][r][p]*(*xm[r]);
                    diag += 2*gd[r];
                }

                const vector delta = rhs/diag - g.x[c];
                point xn = g.x[c] + omega*delta;

                // sliding faces: back onto the surface (twice on an edge
                // between two sliding faces: onto their intersection)
                const label q[3] = {i, j, k};
                for (label pass = 0; pass < 2; ++pass)
                for (label d = 0; d < 3; ++d)
                {
                    label f = -1;
                    if (q[d] == 0) f = 2*d;
                    else if (q[d] == blk.nCells(d)) f = 2*d + 1;
                    if (f >= 0 && kind[b][f] == 2)
                    {
                        xn = desc_.surfaces()[slideSurf[b][f]].project(xn);
                    }
                }

                sumSqr += magSqr(xn - g.x[c]);
                ++nMoved;
                g.x[c] = xn;
            }

            res[b] = std::sqrt(sumSqr/max(nMoved, 1))/h[b];
            if (first[b] < 0) first[b] = max(res[b], VSMALL);
            maxRes = max(maxRes, res[b]);
        }

        forAll(blocks, b) G[b].store(blocks[b]);
        interfaces_.copyFromOwner(blocks);

        if (edgePoints.size())
        {
            const pointField xg(interfaces_.globalPoints(blocks));
            pointField moved(xg);
            for (const label g : edgePoints)
            {
                point avg(Zero);
                for (const label gn : edgeNbrs[g]) avg += xg[gn];
                avg /= max(edgeNbrs[g].size(), 1);
                point xn = xg[g] + omega*(avg - xg[g]);
                for (label pass = 0; pass < 2; ++pass)
                {
                    for (const label sf : slideOf[g])
                    {
                        xn = desc_.surfaces()[sf].project(xn);
                    }
                }
                moved[g] = xn;
            }
            forAll(blocks, b)
            {
                pointField& x = blocks[b].points();
                forAll(x, p)
                {
                    x[p] = moved[interfaces_.globalPoint(b, p)];
                }
            }
        }

        history_.append(maxRes);
        nIter_ = iter;

        const bool last =
            maxRes < settings_.tolerance
         || maxRes < settings_.relTol*max(first)
         || iter == settings_.maxIter;

        if (report && (iter % settings_.reportInterval == 0 || iter == 1 || last))
        {
            Info<< "Time = " << iter << nl;
            forAll(blocks, b)
            {
                Info<< "elliptic:  Solving for points, block "
                    << blocks[b].name() << ", Initial residual = " << res[b]
                    << ", Final residual = " << res[b]
                    << ", No Iterations 1" << nl;
            }
            Info<< "ExecutionTime = " << clock.elapsedTime() << " s" << nl
                << endl;
        }

        forAll(blocks, b)
        {
            if
            (
                !std::isfinite(res[b])
             || res[b] > settings_.divergenceFactor*first[b]
            )
            {
                FatalErrorInFunction
                    << "elliptic iteration diverged in block "
                    << blocks[b].name() << " at iteration " << iter
                    << ": residual " << res[b] << " (first " << first[b]
                    << ", divergenceFactor " << settings_.divergenceFactor
                    << "); lower 'relaxation' or the attraction 'amplitude'"
                    << exit(FatalError);
            }
        }

        if (maxRes < settings_.tolerance || maxRes < settings_.relTol*max(first))
        {
            converged_ = true;
            break;
        }
    }

    // Never hand on a tangled mesh
    forAll(blocks, b)
    {
        const scalar J = minJacobian(blocks[b]);
        if (!(J > 0))
        {
            FatalErrorInFunction
                << "elliptic iteration tangled block " << blocks[b].name()
                << " (minimum Jacobian " << J << ") at iteration " << nIter_
                << ": the mesh is not written. Make the cell sizes on both"
                << " sides of the block interfaces similar ('cells',"
                << " 'grading'), set 'moveBlockEdges true', lower the"
                << " attraction 'amplitude', or use 'maxIter 0' (algebraic)"
                << exit(FatalError);
        }
    }

    if (report)
    {
        Info<< "elliptic: " << (converged_ ? "converged" : "stopped")
            << " after " << nIter_ << " iterations, residual "
            << history_.first() << " -> " << history_.last()
            << " (drop " << history_.first()/max(history_.last(), VSMALL)
            << ")" << nl << endl;
    }
}
