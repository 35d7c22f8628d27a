/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::demMixingAnalysisFunctionObject

Description
    demMixingAnalysis as a run-time functionObject: the same analysis
    (demMixingAnalyser, shared with the utility) of the cloud written at each
    write time of the run, the same tables in postProcessing/<name>/
    (mixing.dat, centreOfMass.dat, axialDistribution.dat,
    radialDistribution.dat; bed.dat and bedSurface.dat with 'bed').

    The functionObject's dictionary takes the keys of demMixingAnalysisDict
    (or #include it). The species with columns are those present in the
    cloud at the first write (the solvers insert no particles while they
    run). The tables are opened at the first write of each run (a restart
    starts them again).

    \verbatim
    functions
    {
        mixing
        {
            type            demMixingAnalysis;
            libs            ("libdemAnalysis.so");
            writeControl    writeTime;      // analyse the written clouds
            #include        "demMixingAnalysisDict"
        }
    }
    \endverbatim

SourceFiles
    demMixingAnalysisFunctionObject.C
\*---------------------------------------------------------------------------*/

#ifndef demMixingAnalysisFunctionObject_H
#define demMixingAnalysisFunctionObject_H

#include "fvMeshFunctionObject.H"
#include "demMixingAnalyser.H"

#include <memory>

namespace Foam
{
namespace functionObjects
{

class demMixingAnalysisFunctionObject
:
    public fvMeshFunctionObject
{
    dictionary dict_;
    std::unique_ptr<demMixingAnalyser> analyser_;

public:

    TypeName("demMixingAnalysis");

    demMixingAnalysisFunctionObject
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~demMixingAnalysisFunctionObject() = default;

    virtual bool read(const dictionary& dict);

    //- Nothing: the analysis runs in write()
    virtual bool execute();

    //- Analyse the cloud at the current (write) time
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
