/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The DEM walls of a case: the mesh's wall patches named in the 'walls'
    sub-dictionary of constant/demCloudProperties, each with a material and a
    prescribed surface motion. The geometry never moves; the motion only sets
    the wall's surface velocity (a rotating drum keeps its mesh).

    \verbatim
    wallMaterials
    {
        acrylic { E 5.0e4; nu 0.46; e 0.8; mu 0.4; }   // kn optional
    }
    walls
    {
        drumWall                     // a wall patch of the mesh
        {
            material    acrylic;
            geometry    patch;       // patch: its faces, triangulated (default)
                                     // cylinder: exact (origin axis radius)
                                     // plane: exact (point normal)
            motion      rotating;    // fixed | translating | rotating
            origin      (0 0 0);     // rotating: a point on the axis
            axis        (0 0 1);     //           (normalised)
            omega       5.843;       //           rad/s, or
            // revolutionsPerSecond 0.93;
            startTime   0.5;         // optional: at rest before (settling)
            // U        (0 0 0);     // translating: surface velocity
        }
    }
    \endverbatim

    Every processor holds the whole wall geometry (gathered once at start:
    walls are small next to the particles), so a particle near a processor
    boundary sees the wall faces of its neighbour too.

SourceFiles
    demWallPatches.C
\*---------------------------------------------------------------------------*/

#ifndef demWallPatches_H
#define demWallPatches_H

#include "fvMesh.H"
#include "demWalls.H"
#include "demSpecies.H"

namespace Foam
{

//- Read the wall materials into the table; returns name -> material index
HashTable<label> readDemWallMaterials
(
    const dictionary& cloudDict,
    dem::demSpeciesTable& table
);

//- A wall's motion and the time it starts (at rest before)
struct demScheduledMotion
{
    enum class kind { plane, cylinder, surface };
    kind type;
    label index;
    dem::demWallMotion motion;
    scalar startTime;
};

//- Add the walls of the 'walls' sub-dictionary to 'walls'; returns the
//  motions that start later than time 'now'
List<demScheduledMotion> addDemWallPatches
(
    const fvMesh& mesh,
    const dictionary& cloudDict,
    const HashTable<label>& materials,
    dem::demWalls& walls
);

//- Switch on the scheduled motions whose start time has come
void applyDemWallMotions
(
    const List<demScheduledMotion>& motions,
    scalar time,
    dem::demWalls& walls
);

//- Read a wall motion (fixed | translating | rotating) from a wall dict
dem::demWallMotion readDemWallMotion(const dictionary& dict);

//- A 'walls' entry's motion (default fixed) and geometry (default patch)
word demWallMotionName(const dictionary& dict);
word demWallGeometryName(const dictionary& dict);

//- The keywords of a 'walls' entry that only some motions or geometries
//  read, and those that this motion (readDemWallMotion) or this geometry
//  (addDemWallPatches) reads
const wordList& demWallChoiceKeywords();
wordList demWallMotionKeywords(const word& motion);
wordList demWallGeometryKeywords(const word& geometry);

} // End namespace Foam

#endif
