/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demSinusoidalPressureGradient.H"
#include "fvMatrices.H"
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
    coeffs_.readEntry("fields", fieldNames_);
    if (fieldNames_.size() != 1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword 'fields' of " << name_ << " must name exactly one "
            << "velocity field, e.g. (U); got " << fieldNames_
            << exit(FatalIOError);
    }
    applied_.setSize(fieldNames_.size(), false);

    direction_ = coeffs_.get<vector>("direction");
    if (mag(direction_) < VSMALL)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword 'direction' of " << name_ << " is a zero vector"
            << exit(FatalIOError);
    }
    direction_ /= mag(direction_);

    amplitude_ = coeffs_.get<scalar>("amplitude");
    frequency_ = coeffs_.get<scalar>("frequency");
    for (const auto& kv : {std::make_pair("amplitude", amplitude_),
                           std::make_pair("frequency", frequency_)})
    {
        if (!(kv.second > 0))
        {
            FatalIOErrorInFunction(coeffs_)
                << "Keyword '" << kv.first << "' of " << name_ << " = "
                << kv.second << " is out of range: allowed range (0, inf)"
                << exit(FatalIOError);
        }
    }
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
    cellSetOption(sourceName, modelType, dict, mesh),
    direction_(Zero),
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


void Foam::fv::demSinusoidalPressureGradient::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    volVectorField::Internal Su
    (
        IOobject
        (
            name_ + fieldNames_[fieldi] + "Sup",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh_,
        dimensionedVector(eqn.dimensions()/dimVolume, Zero)
    );
    const vector s = gradient(mesh_.time().value());
    for (const label celli : cells_)
    {
        Su[celli] = s;
    }
    eqn += Su;
}


void Foam::fv::demSinusoidalPressureGradient::addSup
(
    const volScalarField&,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    addSup(eqn, fieldi);
}


bool Foam::fv::demSinusoidalPressureGradient::read(const dictionary& dict)
{
    if (cellSetOption::read(dict))
    {
        readCoeffs();
        return true;
    }
    return false;
}
