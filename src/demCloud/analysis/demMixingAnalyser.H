/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demMixingAnalyser

Description
    The mixing and segregation analysis of a DEM cloud (keys, formulas and
    tables: the demMixingAnalysis utility's header and docs/analysis.md),
    shared by the utility demMixingAnalysis (over written times) and the
    run-time functionObject demMixingAnalysis (at the write times of a run).

    Construction reads the settings and opens the tables (header rows) in
    outDir; analyse() reads the cloud at the mesh's current time and appends
    its rows. Only the species with a column (presentSpeciesColumns) get one.

SourceFiles
    demMixingAnalyser.C
\*---------------------------------------------------------------------------*/

#ifndef demMixingAnalyser_H
#define demMixingAnalyser_H

#include "fvMesh.H"
#include "instantList.H"

#include <memory>

namespace Foam
{

class demMixingAnalyser
{
    struct state;
    std::unique_ptr<state> s_;

public:

    //- Read the settings ('dict': demMixingAnalysisDict's keys) and open
    //  the tables in outDir. column[speciesId]: the species' column in the
    //  tables, -1 for a species without one
    demMixingAnalyser
    (
        const fvMesh& mesh,
        const dictionary& cloudDict,
        const dictionary& dict,
        const labelList& column,
        const fileName& outDir
    );

    ~demMixingAnalyser();

    demMixingAnalyser(const demMixingAnalyser&) = delete;
    void operator=(const demMixingAnalyser&) = delete;


    // Member functions

        const word& cloudName() const;
        const fileName& outputDir() const;

        //- Analyse the cloud at the mesh's current time: one row per table
        //  (and per bin), on the master processor
        void analyse();


    // Helpers

        //- The cloud analysed: 'cloudName' of dict, else of the cloud's
        //  dictionary, else demCloud
        static word cloudNameOf(const dictionary& dict, const dictionary& cloudDict);

        //- Per species: its column (species numbered in order among those
        //  with particles at one of the times), or -1 where no time has one
        //  of its particles. Sets runTime to each of the times in turn
        static labelList presentSpeciesColumns
        (
            Time& runTime,
            const instantList& timeDirs,
            const fvMesh& mesh,
            const word& cloudName,
            const label nSpecies
        );

        //- The same for the cloud at the mesh's current time only
        static labelList presentSpeciesColumns
        (
            const fvMesh& mesh,
            const word& cloudName,
            const label nSpecies
        );
};

} // End namespace Foam

#endif
