/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demMixingAnalysisFunctionObject.H"
#include "demSpeciesDict.H"
#include "IOdictionary.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(demMixingAnalysisFunctionObject, 0);
    addToRunTimeSelectionTable
    (
        functionObject, demMixingAnalysisFunctionObject, dictionary
    );
}
}


Foam::functionObjects::demMixingAnalysisFunctionObject::
demMixingAnalysisFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    dict_(dict)
{}


bool Foam::functionObjects::demMixingAnalysisFunctionObject::read
(
    const dictionary& dict
)
{
    fvMeshFunctionObject::read(dict);
    dict_ = dict;
    return true;
}


bool Foam::functionObjects::demMixingAnalysisFunctionObject::execute()
{
    return true;
}


bool Foam::functionObjects::demMixingAnalysisFunctionObject::write()
{
    if (!analyser_)
    {
        // not registered: the solver's cloud holds the registered one
        const IOdictionary cloudDict
        (
            IOobject
            (
                "demCloudProperties", mesh_.time().constant(), mesh_,
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            )
        );
        const labelList column = demMixingAnalyser::presentSpeciesColumns
        (
            mesh_, demMixingAnalyser::cloudNameOf(dict_, cloudDict),
            label(readDemSpeciesList(cloudDict).size())
        );
        analyser_.reset
        (
            new demMixingAnalyser
            (
                mesh_, cloudDict, dict_, column,
                time_.globalPath()/"postProcessing"/name()
            )
        );
    }
    analyser_->analyse();
    return true;
}


// ************************************************************************* //
