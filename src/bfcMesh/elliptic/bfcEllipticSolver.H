/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::bfc::ellipticSolver

Description
    Iterative solution of Eq. (1) of the reference in every block,

        sum_{p != q} g^{pq} (x_{,pq})* + sum_r g^{rr} x_{,rr}
      + sum_m P_m (x_{,m})* = 0,        g^{pq} = (xi_p,j)* (xi_q,j)*

    The starred first derivatives come from cubic splines along the grid
    lines (bfcCubicSpline.H), the cross derivatives are central differences
    of them, and the contravariant metric g^{pq} is the inverse of the
    covariant one x_,p . x_,q; all starred terms are taken from the previous
    iterate. The diagonal second derivatives x_,rr are central differences
    in the unknowns, solved by point Gauss-Seidel with relaxation.
    P_m = g^{mm} phi_m with phi_m from bfcControlFunctions.H.

    Which points move: interior points; points of interface faces (with
    ghost points copied from the neighbour block, then averaged over the
    blocks that share them); points of faces on a sliding surface (a plane:
    the stencil is mirrored across it and the point projected back). Points
    of faces that are neither (walls on a cylinder, unprojected patches),
    block edges where two interfaces meet and block corners stay fixed.
    With 'moveBlockEdges true' the block edges where two interfaces meet
    (valence-3 lines such as the corners of an O-grid's central block) move
    to the average of their neighbours in all blocks: the interior gets
    better (drumOGrid: non-orthogonality 7.6 -> 3.5 deg, min Jacobian
    0.77 -> 0.85) and meshes with very different cell sizes across the
    interfaces no longer fold, but the wall orthogonality is then worse
    and, with sliding walls, the iteration converges slowly.

    The residual is the RMS point correction of one sweep divided by the
    block's mean cell size; it is reported per iteration in OpenFOAM's log
    style ("Time = <iteration>"). The iteration stops when the largest
    block residual falls below 'tolerance', or below relTol times its first
    value, or at maxIter. A residual that grows above divergenceFactor
    times its first value, or is not finite, or a tangled result (a cell
    with a non-positive Jacobian) is reported as a FatalError naming the
    block and the iteration; the mesh is then not written.

    \verbatim
    elliptic
    {
        maxIter          2000;
        tolerance        1e-6;
        relTol           0;
        relaxation       1.5;
        controlFunctions boundary;   // none | boundary
        divergenceFactor 1e3;
        reportInterval   10;
        moveBlockEdges   false;
    }
    \endverbatim

SourceFiles
    bfcEllipticSolver.C
\*---------------------------------------------------------------------------*/

#ifndef bfcEllipticSolver_H
#define bfcEllipticSolver_H

#include "bfcMeshDescription.H"
#include "bfcInterfaces.H"
#include "scalarList.H"

namespace Foam
{
namespace bfc
{

class ellipticSolver
{
public:

    struct settings
    {
        label maxIter;
        scalar tolerance;
        scalar relTol;
        scalar relaxation;
        bool boundaryControl;
        scalar divergenceFactor;
        label reportInterval;
        bool moveBlockEdges;

        explicit settings(const dictionary& dict);
    };

private:

    const meshDescription& desc_;
    const interfaces& interfaces_;
    settings settings_;

    //- Residual history (largest block residual per iteration)
    DynamicList<scalar> history_;
    label nIter_;
    bool converged_;

public:

    ellipticSolver
    (
        const meshDescription& desc,
        const interfaces& ifaces,
        const dictionary& ellipticDict
    );

    //- Iterate on the blocks' points; log to 'os' if report is true
    void solve(PtrList<block>& blocks, const bool report = true);

    const settings& controls() const { return settings_; }
    const DynamicList<scalar>& history() const { return history_; }
    label nIterations() const { return nIter_; }
    bool converged() const { return converged_; }
};

} // End namespace bfc
} // End namespace Foam

#endif
