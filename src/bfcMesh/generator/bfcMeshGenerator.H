/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::bfc::meshGenerator

Description
    The bfcMesh pipeline on a system/bfcMeshDict: read and check the input,
    algebraic start (transfinite interpolation), elliptic solve of Eq. (1),
    polyMesh with cell zones, block decomposition and quality report.

    \verbatim
        bfc::meshGenerator gen(dict);
        gen.algebraic();                  // TFI, interfaces checked, merged
        gen.elliptic();                   // Eq. (1), residual logged
        autoPtr<polyMesh> mesh = gen.mesh(io);
    \endverbatim

SourceFiles
    bfcMeshGenerator.C
\*---------------------------------------------------------------------------*/

#ifndef bfcMeshGenerator_H
#define bfcMeshGenerator_H

#include "bfcMeshDescription.H"
#include "bfcInterfaces.H"
#include "bfcEllipticSolver.H"
#include "bfcQuality.H"

namespace Foam
{
namespace bfc
{

class meshGenerator
{
    meshDescription desc_;
    interfaces interfaces_;
    ellipticSolver solver_;
    List<pointField> algebraicPoints_;

public:

    explicit meshGenerator(const dictionary& dict);

    const meshDescription& description() const { return desc_; }
    const interfaces& blockInterfaces() const { return interfaces_; }
    const ellipticSolver& solver() const { return solver_; }
    const PtrList<block>& blocks() const { return desc_.blocks(); }

    //- Transfinite interpolation of every block; interfaces checked and
    //  merged; FatalError if a block is tangled
    void algebraic();

    //- Elliptic iteration from the current points
    void elliptic(const bool report = true);

    //- Go back to the algebraic start
    void restoreAlgebraic();

    //- The polyMesh of the current points
    autoPtr<polyMesh> mesh(const IOobject& io, const bool withZones = true) const;

    //- Quality per block of the current points (builds a mesh in memory)
    List<blockQuality> quality(const IOobject& io) const;
};

} // End namespace bfc
} // End namespace Foam

#endif
