/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcDecomposition.H"
#include "labelIOList.H"
#include "IOdictionary.H"
#include "Time.H"

Foam::labelList Foam::bfc::cellDecomposition(const PtrList<block>& blocks)
{
    label n = 0;
    for (const block& b : blocks) n += b.nCells();

    labelList proc(n);
    label c = 0;
    for (const block& blk : blocks)
    {
        for (label k = 0; k < blk.nCells(2); ++k)
        for (label j = 0; j < blk.nCells(1); ++j)
        for (label i = 0; i < blk.nCells(0); ++i)
        {
            proc[c++] = blk.subDomain(i, j, k);
        }
    }
    return proc;
}


void Foam::bfc::writeDecomposition
(
    const polyMesh& mesh,
    const labelList& cellToProc,
    const label nDomains
)
{
    labelIOList decomp
    (
        IOobject
        (
            "cellDecomposition",
            mesh.facesInstance(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        cellToProc
    );
    decomp.note() = "cell-to-processor list written by bfcMesh";
    decomp.write();

    IOdictionary decompDict
    (
        IOobject
        (
            "decomposeParDict",
            mesh.time().system(),
            mesh.time(),
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    decompDict.note() = "written by bfcMesh: one sub-block per processor";
    decompDict.add("numberOfSubdomains", nDomains);
    decompDict.add("method", word("manual"));
    dictionary coeffs;
    coeffs.add("dataFile", fileName("cellDecomposition"));
    decompDict.add("manualCoeffs", coeffs);
    decompDict.regIOobject::write();
}
