/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Random insertion without overlap: the given number of particles of each
    species, placed uniformly at random inside a region (box or cylinder),
    larger species first, each new sphere tested against the ones already
    placed through a hash grid (cost linear in the number of particles).

    Repeatable: the sequence depends only on 'seed'. In parallel every
    processor draws the same global sequence and keeps the particles whose
    centre lies in its cells, so the particle set (and origId, the insertion
    index) does not depend on the decomposition.

    Every sphere must lie inside the mesh: its centre and six extreme points
    are located; a region that sticks out of the mesh is a fatal error.

    \verbatim
    insertion
    {
        type        random;            // optional (the default); file, case:
                                       // demFileInsertion.H
        seed        2021;
        region
        {
            type    cylinder;          // or: box  { min (..); max (..); }
            p1      (0 0 0.001);       // axis start
            p2      (0 0 0.089);       // axis end
            radius  0.024;
        }
        particles   { N3 150; A3 150; }  // species name -> count
        U           (0 0 0);           // initial velocity (optional)
        UFluctuation 0;                // + uniform random in [-a, a]^3 (optional)
        maxAttemptsPerParticle 10000;  // optional
    }
    \endverbatim

SourceFiles
    demRandomInsertion.C
\*---------------------------------------------------------------------------*/

#ifndef demRandomInsertion_H
#define demRandomInsertion_H

#include "demCloudIO.H"
#include "demSpecies.H"
#include "dictionary.H"

#include <vector>

namespace Foam
{

//- Insert the particles described by 'insertionDict' (this processor's part)
demParticleColumns insertDemParticlesRandomly
(
    const fvMesh& mesh,
    const dictionary& insertionDict,
    const std::vector<dem::speciesParams>& species
);

} // End namespace Foam

#endif
