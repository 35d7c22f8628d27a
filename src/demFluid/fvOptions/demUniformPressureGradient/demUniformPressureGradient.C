/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demUniformPressureGradient.H"
#include "demKeywordCheck.H"
#include "fvMatrices.H"


Foam::fv::demUniformPressureGradient::demUniformPressureGradient
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    cellSetOption(sourceName, modelType, dict, mesh),
    direction_(Zero)
{}


void Foam::fv::demUniformPressureGradient::readDriveCoeffs()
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
}


void Foam::fv::demUniformPressureGradient::checkDriveKeywords
(
    const wordList& driveKeys
) const
{
    // the keywords fv::option and cellSetOption read (coeffs_ is the option's
    // dictionary itself unless a <type>Coeffs sub-dictionary is given)
    wordList valid
    {
        "type", "active", "log", "selectionMode", "cellSet", "cellZone", "points",
        "timeStart", "duration", word(modelType_ + "Coeffs"), "fields", "direction"
    };
    valid.append(driveKeys);
    checkDemKeywords(coeffs_, valid, "fvOption " + name_, false);
}


Foam::scalar Foam::fv::demUniformPressureGradient::readPositive
(
    const word& key
) const
{
    const scalar v = coeffs_.get<scalar>(key);
    if (!(v > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword '" << key << "' of " << name_ << " = " << v
            << " is out of range: allowed range (0, inf)" << exit(FatalIOError);
    }
    return v;
}


void Foam::fv::demUniformPressureGradient::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    const vector s = drive(eqn.psi());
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
    for (const label celli : cells_)
    {
        Su[celli] = s;
    }
    eqn += Su;
}


void Foam::fv::demUniformPressureGradient::addSup
(
    const volScalarField&,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    addSup(eqn, fieldi);
}
