/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Reading and writing DEM particles in OpenFOAM's lagrangian layout.

    demParticleColumns is the exchange format between the DEM kernel's
    storage and OpenFOAM's I/O: one plain array per quantity. Writing locates
    every particle in this processor's part of the mesh; a particle outside it
    is a fatal error naming the particle (nothing is dropped silently).

SourceFiles
    demCloudIO.C
\*---------------------------------------------------------------------------*/

#ifndef demCloudIO_H
#define demCloudIO_H

#include "fvMesh.H"
#include "DynamicList.H"

namespace Foam
{

//- One array per particle quantity (all of the same length)
struct demParticleColumns
{
    DynamicList<vector> position;
    DynamicList<vector> U;
    DynamicList<vector> omega;
    DynamicList<scalar> d;
    DynamicList<label> speciesId;
    DynamicList<label> origProcId;
    DynamicList<label> origId;

    //- Tangential contact history per particle (may be empty for all):
    //  5 labels per record (kind, a high/low 32 bits, b high/low 32 bits,
    //  see demExchange.H historyRecord) and the spring vector of each record
    DynamicList<labelList> historyKeys;
    DynamicList<vectorField> history;

    //- Total force and torque of the last evaluation (optional): a restart
    //  continues the velocity-Verlet step with them instead of recomputing
    DynamicList<vector> force;
    DynamicList<vector> torque;

    //- The pair sums' order keys (optional, see demSystem::setOrderKeys): a
    //  restart sums in the order of the run it continues
    DynamicList<label> orderKey;

    label size() const { return position.size(); }

    void append
    (
        const vector& x,
        const vector& u,
        const vector& w,
        scalar diameter,
        label species,
        label origProc,
        label id
    );

    void clear();
};


//- Write the particles as cloud 'cloudName' at the mesh's current time.
//  Each processor writes its own particles (they must lie in its cells).
//  The contact history, when given, goes to the per-particle list fields
//  contactHistoryKeys (labelFieldCompactIOField) and contactHistory
//  (vectorFieldCompactIOField), which decomposePar and reconstructPar carry.
void writeDemCloud
(
    const fvMesh& mesh,
    const word& cloudName,
    const demParticleColumns& particles
);

//- Read cloud 'cloudName' at the mesh's current time (this processor's part);
//  an absent cloud gives no particles.
demParticleColumns readDemCloud(const fvMesh& mesh, const word& cloudName);

} // End namespace Foam

#endif
