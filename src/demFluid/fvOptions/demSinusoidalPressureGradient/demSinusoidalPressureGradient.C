/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demSinusoidalPressureGradient.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(demSinusoidalPressureGradient, 0);
    addToRunTimeSelectionTable
    (
        option,
        demSinusoidalPressureGradient,
        dictionary
    );
}
}


void Foam::fv::demSinusoidalPressureGradient::readCoeffs()
{
    readDriveCoeffs();
    amplitude_ = readPositive("amplitude");
    frequency_ = readPositive("frequency");
    phase_ = coeffs_.getOrDefault<scalar>("phase", 0);
}


Foam::fv::demSinusoidalPressureGradient::demSinusoidalPressureGradient
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    demUniformPressureGradient
    (
        sourceName, modelType, dict, mesh,
        {"amplitude", "frequency", "phase"}
    ),
    amplitude_(0),
    frequency_(0),
    phase_(0)
{
    readCoeffs();
    Info<< "    Pressure gradient " << amplitude_ << " cos(2 pi "
        << frequency_ << " t + " << phase_ << ") along " << direction_
        << nl << endl;
}


Foam::vector Foam::fv::demSinusoidalPressureGradient::gradient
(
    const scalar t
) const
{
    const scalar w = constant::mathematical::twoPi*frequency_;
    return amplitude_*std::cos(w*t + phase_)*direction_;
}


Foam::vector Foam::fv::demSinusoidalPressureGradient::drive
(
    const volVectorField&
)
{
    return gradient(mesh_.time().value());
}


bool Foam::fv::demSinusoidalPressureGradient::read(const dictionary& dict)
{
    // a changed fvOptions is checked as at the start
    checkDriveKeywords(dict);
    if (cellSetOption::read(dict))
    {
        readCoeffs();
        return true;
    }
    return false;
}
