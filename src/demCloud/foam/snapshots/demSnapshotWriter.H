/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demSnapshotWriter

Description
    Run-time particle snapshots (the reference's "graphic process"): every
    call writes the particles (position, d, U, speciesId, origId, origProcId)
    as a VTK XML PolyData file and rewrites a ParaView collection (.pvd) that
    lists every snapshot with its time, so ParaView plays them as a movie.

    Layout, in the folder given to the constructor (a global path, e.g.
    <case>/VTK/demSnapshots; the same for every processor):
    \verbatim
        serial:    <name>.pvd, <name>_000000.vtp, <name>_000001.vtp, ...
        parallel:  <name>.pvd, <name>_000000.pvtp (lists the pieces),
                   <name>_000000/<name>_000000_p0.vtp, ..._p1.vtp, ...
    \endverbatim
    In parallel each processor writes its own piece (no particle is sent to
    another processor) and the master writes the .pvtp and the .pvd; write()
    must then be called on every processor.

    Restart: a writer built with a restart time keeps the snapshots of an
    existing .pvd that are older than that time and continues their
    numbering; later ones are dropped from the list (their files are
    overwritten as the run writes new ones).

    Files are ASCII (readable, about 100 bytes per particle).

SourceFiles
    demSnapshotWriter.C
\*---------------------------------------------------------------------------*/

#ifndef demSnapshotWriter_H
#define demSnapshotWriter_H

#include "demCloudIO.H"
#include "fileName.H"
#include "DynamicList.H"

namespace Foam
{

class demSnapshotWriter
{
    // Private data

        //- Output folder (global)
        fileName dir_;

        //- File name stem
        word name_;

        //- Times and files (relative to dir_) of the snapshots listed
        DynamicList<scalar> times_;
        DynamicList<fileName> files_;


    // Private Member Functions

        //- Read the snapshots of an existing .pvd older than restartTime
        void readCollection(scalar restartTime);

        //- Rewrite the .pvd (master)
        void writeCollection() const;


public:

    //- Snapshots go to folder 'dir', files named '<name>_<index>'.
    //  With a restart time, an existing <name>.pvd keeps its entries with
    //  time < restartTime and the numbering continues after them.
    demSnapshotWriter
    (
        const fileName& dir,
        const word& name = "demCloud",
        scalar restartTime = -GREAT
    );


    // Member Functions

        //- Write one snapshot of this processor's particles at 'time'
        //  (collective in parallel). Returns the file listed in the .pvd.
        fileName write(const demParticleColumns& particles, scalar time);

        //- Number of snapshots listed in the collection
        label size() const { return times_.size(); }

        //- The collection file
        fileName collectionFile() const { return dir_/(name_ + ".pvd"); }

        //- The output folder
        const fileName& dir() const { return dir_; }
};

} // End namespace Foam

#endif
