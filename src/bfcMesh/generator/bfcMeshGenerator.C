/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcMeshGenerator.H"
#include "bfcTransfinite.H"
#include "bfcPolyMeshWriter.H"

Foam::bfc::meshGenerator::meshGenerator(const dictionary& dict)
:
    desc_(dict),
    interfaces_(desc_),
    solver_
    (
        desc_,
        interfaces_,
        dict.isDict("elliptic") ? dict.subDict("elliptic") : dictionary::null
    )
{}


void Foam::bfc::meshGenerator::algebraic()
{
    PtrList<block>& blocks = desc_.blocks();
    forAll(blocks, b)
    {
        transfinite(desc_, b, blocks[b]);
    }
    interfaces_.checkAndMerge(blocks);

    forAll(blocks, b)
    {
        const scalar J = minJacobian(blocks[b]);
        if (!(J > 0))
        {
            FatalIOErrorInFunction(desc_.dict())
                << "block " << blocks[b].name() << ": the algebraic start is"
                << " tangled (minimum Jacobian " << J << "): check keywords"
                << " 'vertices', 'edges' and 'grading'" << exit(FatalIOError);
        }
    }

    algebraicPoints_.setSize(blocks.size());
    forAll(blocks, b)
    {
        algebraicPoints_[b] = blocks[b].points();
    }
}


void Foam::bfc::meshGenerator::elliptic(const bool report)
{
    solver_.solve(desc_.blocks(), report);
}


void Foam::bfc::meshGenerator::restoreAlgebraic()
{
    PtrList<block>& blocks = desc_.blocks();
    forAll(algebraicPoints_, b)
    {
        blocks[b].points() = algebraicPoints_[b];
    }
}


Foam::autoPtr<Foam::polyMesh> Foam::bfc::meshGenerator::mesh
(
    const IOobject& io,
    const bool withZones
) const
{
    return makePolyMesh(io, desc_, interfaces_, desc_.blocks(), withZones);
}


Foam::List<Foam::bfc::blockQuality> Foam::bfc::meshGenerator::quality
(
    const IOobject& io
) const
{
    autoPtr<polyMesh> m = mesh(io, false);
    return evaluateQuality(m(), desc_.blocks());
}
