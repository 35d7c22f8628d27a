/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demGraphicsSettings

Description
    The 'graphics' sub-dictionary of constant/demCloudProperties: when the
    solver hands a frame to the graphic process (demGraphicsFeed) and what
    the graphic process draws.

    \table
        Keyword      | Description                              | Default
        interval     | DEM steps between frames (whole, >= 1)   | 100
        timeInterval | or: simulated seconds between frames     | -
        fluidSlice   | coupled runs: liquid U and alphac of the cells cut by a plane | yes
        slicePoint   | a point of that plane                    | centre of the mesh
        sliceNormal  | its normal                               | (1 0 0)
        axis         | the end view looks along it: x, y or z   | z
        outline      | drawn around the particles: cylinder or box | box
        colours      | species name -> (r g b), each in [0, 1]  | graphic process's
    \endtable

    A colour for a name that is not a species of 'species' is refused (it
    would never be drawn), naming the species and the closest one.

    Only one of interval and timeInterval may be given. Frames are taken at
    the end of a case time step, so an interval shorter than the case time
    step gives one frame per case time step (the log says so).

    The older 'snapshots { interval <s>; }' (ASCII VTK written by the solver
    itself, demSnapshotWriter) is independent of this and still read.

SourceFiles
    demGraphicsSettings.C
\*---------------------------------------------------------------------------*/

#ifndef demGraphicsSettings_H
#define demGraphicsSettings_H

#include "dictionary.H"
#include "vector.H"
#include "HashTable.H"

namespace Foam
{

struct demGraphicsSettings
{
    //- DEM steps between frames (0 when timeInterval is used)
    label interval = 100;

    //- Simulated seconds between frames (0 when interval is used)
    scalar timeInterval = 0;

    bool fluidSlice = true;
    bool hasSlicePoint = false;
    vector slicePoint = Zero;
    vector sliceNormal = vector(1, 0, 0);

    word axis = "z";
    word outline = "box";
    HashTable<vector> colours;
};


//- Read and check the 'graphics' dictionary (FatalIOError naming the file,
//  the keyword and the allowed values on a bad entry); species: the names
//  that 'colours' may give a colour
demGraphicsSettings readDemGraphicsSettings
(
    const dictionary& dict,
    const wordList& species
);

} // End namespace Foam

#endif
