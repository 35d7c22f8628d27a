/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demUniformPressureGradient.H"
#include "demKeywordCheck.H"
#include "fvMatrices.H"


const Foam::dictionary& Foam::fv::demUniformPressureGradient::checkedOptionDict
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const wordList& driveKeys
)
{
    // What OpenFOAM v1912 reads: type and libs (fv::option::New), active,
    // log and <type>Coeffs (fv::option) from the option's dictionary;
    // selectionMode, its cellSet, cellZone or points, timeStart and duration
    // (cellSetOption) from the coefficients. Nothing reads 'name': the
    // option's name is its keyword in fvOptions.
    const word coeffsName(modelType + "Coeffs");
    const wordList outer{"type", "libs", "active", "log", coeffsName};
    wordList coeffs
    {
        "selectionMode", "cellSet", "cellZone", "points", "timeStart", "duration",
        "fields", "direction"
    };
    coeffs.append(driveKeys);
    const word context("fvOption " + sourceName);

    const entry* ce = dict.findEntry(coeffsName, keyType::LITERAL);
    if (!ce)
    {
        // the coefficients are the option's dictionary itself
        wordList valid(outer);
        valid.append(coeffs);
        checkDemKeywords(dict, valid, context, false);
        return dict;
    }
    if (!ce->isDict())
    {
        FatalIOErrorInFunction(dict)
            << context << ": keyword '" << coeffsName << "' must be a "
            << "sub-dictionary (the option's coefficients)" << exit(FatalIOError);
    }
    // with <type>Coeffs given, each keyword is read on one level only
    const dictionary& cd = ce->dict();
    for (const entry& e : dict)
    {
        if (coeffs.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << context << ": keyword '" << e.keyword() << "' is not read "
                << "here: with '" << coeffsName << "' given, it is read from "
                << "there; keywords here: " << demKeywords::list(outer).c_str()
                << exit(FatalIOError);
        }
    }
    for (const entry& e : cd)
    {
        if (outer.found(e.keyword()))
        {
            FatalIOErrorInFunction(cd)
                << context << ": keyword '" << e.keyword() << "' is not read in '"
                << coeffsName << "': it belongs to the option's dictionary; "
                << "keywords here: " << demKeywords::list(coeffs).c_str()
                << exit(FatalIOError);
        }
    }
    checkDemKeywords(dict, outer, context, false);
    checkDemKeywords(cd, coeffs, context + " " + coeffsName, false);
    return dict;
}


Foam::fv::demUniformPressureGradient::demUniformPressureGradient
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh,
    const wordList& driveKeys
)
:
    cellSetOption
    (
        sourceName, modelType,
        checkedOptionDict(sourceName, modelType, dict, driveKeys), mesh
    ),
    direction_(Zero),
    driveKeys_(driveKeys)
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
    const dictionary& dict
) const
{
    checkedOptionDict(name_, modelType_, dict, driveKeys_);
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
