/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    demMixingAnalysis

Group
    demFoam post-processing

Description
    Mixing and segregation of a DEM cloud, per species and over the written
    times: axial and radial distributions about a user axis, centres of mass,
    Lacey's mixing index, an axial segregation index and (optional 'bed'
    sub-dictionary) the vertical segregation and surface of a settled bed.
    Formulas: demMixingStatistics.H and docs/analysis.md.

    Every processor bins its own particles; only the bin counts and sums are
    reduced (no particle is gathered), so serial and -parallel runs write the
    same numbers.

    Settings: system/demMixingAnalysisDict
    \table
        Keyword          | Description                        | Required | Default
        cloudName        | cloud to read          | no | demCloudProperties' cloudName
        axis/origin      | a point on the axis (s = 0)        | yes |
        axis/direction   | axis direction (non-zero)          | yes |
        axis/length      | axial extent L of the bins [m]     | yes |
        axis/radius      | radial extent R of the bins [m]    | yes |
        axis/azimuthReference | direction of theta = 0        | no  | automatic
        nAxialBins       | bins of the axial histogram        | yes |
        nRadialBins      | bins (equal width) of the radial histogram | yes |
        sampling/type    | cylindrical or grid                | yes |
        sampling/nAxial, nRadial, nAzimuthal | cylindrical cells (equal-area rings) | cylindrical |
        sampling/min, max, n | box and cell numbers of a grid | grid |
        sampling/minParticlesPerSample | cells with fewer are left out | no | 10
        bed/up           | upward direction                   | no  | -g (constant/g)
        bed/topLayerPercentile | top layer: above the height below which X % lie | no | 80
        bed/surface      | max or percentile (per axial bin)  | no  | max
        bed/surfacePercentile | percentile for surface percentile | no | 95
        bed/largeSpecies | species whose top-layer share is reported | no | largest diameter present
        endZones/width   | zone at each end, centres within it [m], (0, L/2] | no |
        crossSection/up  | upward direction                   | no  | -g (constant/g)
        crossSection/rising | side of the rising wall (normal to axis and up) | crossSection |
        crossSection/nSectors | angle bins over (-180, 180] deg | no | 36
    \endtable

    Only the species with particles at one of the selected times get
    columns (a case may define species it does not insert).

    Output, in postProcessing/demMixingAnalysis/ (one row per time, or per
    time and bin): mixing.dat, centreOfMass.dat, axialDistribution.dat,
    radialDistribution.dat; with 'endZones' endZones.dat; with
    'crossSection' crossSection.dat and crossSectionDistribution.dat; with
    'bed' bed.dat, bedSurface.dat and bedform.dat.
    plotMixing.py turns them into PNG plots.

    The analysis itself is demMixingAnalyser (src/demCloud/analysis), shared
    with the run-time functionObject demMixingAnalysis (libdemAnalysis.so),
    which writes the same tables at the write times of a run.

Usage
    demMixingAnalysis [-time ranges | -latestTime | ...] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "timeSelector.H"
#include "demSpeciesDict.H"
#include "demMixingAnalyser.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Mixing and segregation of a DEM cloud over the written times "
        "(system/demMixingAnalysisDict): distributions, centres of mass, "
        "Lacey index, segregation index, bed surface."
    );
    timeSelector::addOptions(true, false);

    #include "setRootCase.H"
    #include "createTime.H"
    instantList timeDirs = timeSelector::select0(runTime, args);
    #include "createMesh.H"

    const IOdictionary cloudDict
    (
        IOobject
        (
            "demCloudProperties", runTime.constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    const IOdictionary dict
    (
        IOobject
        (
            "demMixingAnalysisDict", runTime.system(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );

    // Columns only for the species present in the cloud at one of the
    // selected times (a case may define species it does not use):
    // column[speciesId] is the species' column, -1 for an absent species
    const auto speciesParams = readDemSpeciesList(cloudDict);
    const labelList column = demMixingAnalyser::presentSpeciesColumns
    (
        runTime, timeDirs, mesh,
        demMixingAnalyser::cloudNameOf(dict, cloudDict),
        label(speciesParams.size())
    );
    const fileName outDir =
        runTime.globalPath()/"postProcessing"/"demMixingAnalysis";
    demMixingAnalyser analyser(mesh, cloudDict, dict, column, outDir);

    forAll(timeDirs, timei)
    {
        runTime.setTime(timeDirs[timei], timei);
        analyser.analyse();
    }

    Info<< nl << "Wrote " << outDir << nl << "End" << nl << endl;
    return 0;
}
