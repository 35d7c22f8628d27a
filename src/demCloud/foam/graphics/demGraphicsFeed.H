/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demGraphicsFeed

Description
    The solver's side of the graphic process (the reference's graphic
    process as a parallel job): at every frame interval each processor puts
    its particles (and, in coupled runs, a slice of the liquid) into a frame
    piece and hands it to a background writer thread (demGraphicsSpool); the
    piece goes to the spool folder as a compact binary file. The separate
    program demGraphicProcess watches that folder, draws the frames and
    makes the VTK series and the movie. No processor ever waits for it.

    Spool folder <case>/postProcessing/demGraphics/frames (global path):
    \verbatim
        demGraphics.json            case description (master, at the start)
        frame_<index>.p<rank>.bin   one piece per processor and frame
        end.p<rank>                 written at the end of the run, with the
                                    processor's counts (JSON)
    \endverbatim

    The frame index is the DEM step divided by the interval (or the time
    divided by timeInterval), so a restart continues the series; pieces of
    a later index left by an earlier run are removed at the start.

    The particle count of the whole frame (a sum over the processors, one
    reduction per frame among the solver's processors) goes into every
    piece, so the graphic process can check that the frame is complete.

SourceFiles
    demGraphicsFeed.C
\*---------------------------------------------------------------------------*/

#ifndef demGraphicsFeed_H
#define demGraphicsFeed_H

#include "demGraphicsSettings.H"
#include "demGraphicsSpool.H"
#include "demCloudIO.H"
#include "fvMesh.H"

#include <memory>
#include <string>


namespace Foam
{

class demGraphicsFeed
{
    // Private data

        const fvMesh& mesh_;
        demGraphicsSettings settings_;

        //- The case's DEM step [s] (frame indices count these)
        scalar timeStep_;

        //- Spool folder (global path)
        fileName dir_;

        //- Index of the last frame handed over
        std::int64_t lastIndex_;
        scalar lastTime_;

        //- Cells cut by the slice plane (coupled runs)
        labelList sliceCells_;

        //- Said once that the interval is shorter than the case step
        bool warnedShortInterval_;

        //- Wall time the solver's thread spent handing frames over [s]
        scalar handOverTime_;

        std::unique_ptr<demGraphicsSpool> spool_;


    // Private Member Functions

        //- The frame index at time t
        std::int64_t frameIndex(scalar t) const;

        //- Remove end markers and pieces after 'index' left by a run
        //  before this one (master)
        void cleanSpool(std::int64_t index) const;

        //- The liquid's U and alphac on the slice, if the fields exist
        void fillSlice(demGraphicsFrame& f) const;


public:

    //- From the 'graphics' dictionary; writes the case description.
    //  speciesNames/diameters describe the cloud for the graphic process.
    demGraphicsFeed
    (
        const fvMesh& mesh,
        const dictionary& dict,
        scalar timeStep,
        const word& cloudName,
        const wordList& speciesNames,
        const scalarList& diameters
    );

    demGraphicsFeed(const demGraphicsFeed&) = delete;
    void operator=(const demGraphicsFeed&) = delete;

    //- Writes what is pending and this processor's end marker
    ~demGraphicsFeed();


    // Member Functions

        //- Whether a frame is due at the end of a case step ending at t
        bool due(scalar t, scalar deltaT);

        //- Hand over this processor's particles at time t; nGlobal is
        //  the count on all processors (collective only through it)
        void post(const demParticleColumns& particles, label nGlobal, scalar t);

        //- Add the solver thread's wall time of one hand-over (the copy
        //  into the frame included), for the report
        void addHandOverTime(scalar seconds) { handOverTime_ += seconds; }

        //- One log line with the counts over all processors and the
        //  largest hand-over time of a processor (collective)
        void report() const;

        const fileName& dir() const { return dir_; }

        const demGraphicsSettings& settings() const { return settings_; }
};

} // End namespace Foam

#endif
