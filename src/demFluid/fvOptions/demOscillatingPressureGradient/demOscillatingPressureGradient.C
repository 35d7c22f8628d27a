/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demOscillatingPressureGradient.H"
#include "fvMatrices.H"
#include "IFstream.H"
#include "IOdictionary.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(demOscillatingPressureGradient, 0);
    addToRunTimeSelectionTable
    (
        option,
        demOscillatingPressureGradient,
        dictionary
    );
}
}


void Foam::fv::demOscillatingPressureGradient::readCoeffs()
{
    readDriveCoeffs();
    gradient_ = readPositive("gradient");
    switchVelocity_ = readPositive("switchVelocity");

    probeLocation_ = coeffs_.get<point>("probeLocation");
    probeCell_ = mesh_.findCell(probeLocation_);
    label found = probeCell_ >= 0 ? 1 : 0;
    reduce(found, sumOp<label>());
    if (found == 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword 'probeLocation' of " << name_ << " = "
            << probeLocation_ << " is outside the mesh" << exit(FatalIOError);
    }
    if (found > 1)
    {
        // on a processor boundary: keep the lowest processor's cell
        label owner = probeCell_ >= 0 ? Pstream::myProcNo() : labelMax;
        reduce(owner, minOp<label>());
        if (owner != Pstream::myProcNo()) probeCell_ = -1;
    }
}


Foam::scalar Foam::fv::demOscillatingPressureGradient::probeVelocity
(
    const volVectorField& U
) const
{
    scalar u = probeCell_ >= 0 ? (U[probeCell_] & direction_) : -GREAT;
    reduce(u, maxOp<scalar>());
    return u;
}


void Foam::fv::demOscillatingPressureGradient::checkSwitch
(
    const volVectorField& U
)
{
    const Time& time = mesh_.time();
    if (time.timeIndex() == lastCheckedTimeIndex_)
    {
        return;
    }
    lastCheckedTimeIndex_ = time.timeIndex();

    // The velocity reached in the previous step decides this step's sign
    const scalar u = probeVelocity(U);
    if (sign_*u >= switchVelocity_)
    {
        sign_ = -sign_;
        ++nSwitches_;
        Info<< type() << ' ' << name_ << ": probe velocity " << u
            << " reached " << switchVelocity_ << "; pressure gradient reversed"
            << " (reversal " << nSwitches_ << ", sign now " << sign_ << ")"
            << endl;
        if (Pstream::master())
        {
            if (!historyFile_.valid())
            {
                const fileName dir =
                    time.globalPath()/"postProcessing"/name_/time.timeName();
                mkDir(dir);
                historyFile_.reset(new OFstream(dir/"switching.dat"));
                historyFile_()
                    << "# time  probeVelocity  newSign  reversal" << nl;
            }
            historyFile_()
                << time.value() << ' ' << u << ' ' << sign_ << ' '
                << nSwitches_ << endl;
        }
    }
}


void Foam::fv::demOscillatingPressureGradient::writeProps() const
{
    IOdictionary props
    (
        IOobject
        (
            name_ + "Properties",
            mesh_.time().timeName(),
            "uniform",
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    );
    props.add("sign", sign_);
    props.add("nSwitches", nSwitches_);
    props.regIOobject::write();
}


Foam::fv::demOscillatingPressureGradient::demOscillatingPressureGradient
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
        {"gradient", "switchVelocity", "probeLocation", "initialSign"}
    ),
    gradient_(0),
    probeLocation_(Zero),
    switchVelocity_(0),
    probeCell_(-1),
    sign_(1),
    nSwitches_(0),
    lastCheckedTimeIndex_(-1)
{
    readCoeffs();

    const scalar s0 = coeffs_.getOrDefault<scalar>("initialSign", 1);
    if (s0 != 1 && s0 != -1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Keyword 'initialSign' of " << name_ << " = " << s0
            << ": allowed values 1 or -1" << exit(FatalIOError);
    }
    sign_ = s0;

    // Restart: continue with the sign and count written at this time
    IFstream propsFile(mesh.time().timePath()/"uniform"/(name_ + "Properties"));
    if (propsFile.good())
    {
        const dictionary props(dictionary::null, propsFile);
        props.readEntry("sign", sign_);
        props.readEntry("nSwitches", nSwitches_);
        Info<< "    Restarting with sign " << sign_ << " after " << nSwitches_
            << " reversals" << endl;
    }
    lastCheckedTimeIndex_ = mesh.time().timeIndex();

    Info<< "    Pressure gradient " << sign_*gradient_ << " along "
        << direction_ << ", reversed at |u| = " << switchVelocity_
        << " at " << probeLocation_ << nl << endl;
}


Foam::vector Foam::fv::demOscillatingPressureGradient::drive
(
    const volVectorField& U
)
{
    checkSwitch(U);
    return sign_*gradient_*direction_;
}


void Foam::fv::demOscillatingPressureGradient::correct(volVectorField&)
{
    if (mesh_.time().writeTime())
    {
        writeProps();
    }
}


bool Foam::fv::demOscillatingPressureGradient::read(const dictionary& dict)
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
