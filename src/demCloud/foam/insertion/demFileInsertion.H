/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Insertion of given particles: from a file (a CSV table with a header, or
    an OpenFOAM List) or from the cloud of another case at one of its times,
    placed on this case's mesh. insertDemParticles dispatches on the
    'insertion' sub-dictionary's 'type' (random: demRandomInsertion.H).

    \verbatim
    insertion
    {
        type    file;
        file    "<constant>/bed.csv";  // relative to the case; $FOAM_CASE,
                                       // <constant>, <system> expanded
        format  csv;                   // csv or list (default: csv for a
                                       // .csv file, else list)
        species N3;                    // optional: for rows without one
        overlapTolerance 0.005;        // optional, see below
    }
    insertion
    {
        type    case;
        case    "../settledBed";       // the source case (relative to this)
        time    latestTime;            // or a time of the source, e.g. 0.5
        cloudName demCloud;            // optional: the source's cloud name
        translate (0 0 0);             // optional: added to the positions
        overlapTolerance 0.005;
    }
    \endverbatim

    CSV: a header line naming the columns, then one particle per line, values
    separated by commas and/or blanks; '#' starts a comment. Columns: x y z
    (required), u v w (velocity, default 0), wx wy wz (spin, default 0),
    species (name; required unless 'species' is given), d (diameter; default
    the species' diameter).

    List: an optional FoamFile header, then an OpenFOAM list of particles,
    each ( (x y z) (u v w) (wx wy wz) species [d] ):
    \verbatim
    2
    (
        ((0.01 0.01 0.01) (0 0 0) (0 0 0) N3)
        ((0.02 0.01 0.01) (0 0 -1) (0 0 0) A3 0.004)
    )
    \endverbatim

    Case: the fields x (else the legacy positions are not accepted), U, omega,
    d, speciesId of <case>/<time>/lagrangian/<cloudName>, ASCII or binary; a
    decomposed source must be reconstructed first. Species are matched by
    name through the source's constant/demCloudProperties.

    Every particle is checked, and the first offender of each check refused
    with a FatalIOError naming the file and its line (for a case, the field
    file and the particle's index): an unknown species, a diameter <= 0, a
    sphere not inside this mesh (its centre and six extreme points, these
    pulled in by overlapTolerance times the diameter: a settled particle
    overlaps its wall a little), two
    spheres that overlap by more than overlapTolerance times the smaller
    diameter (default 0.005: a settled bed has contact overlaps of about
    1e-5 d). origId is the index in the file (or the source's order).

SourceFiles
    demFileInsertion.C
\*---------------------------------------------------------------------------*/

#ifndef demFileInsertion_H
#define demFileInsertion_H

#include "demCloudIO.H"
#include "demSpecies.H"
#include "dictionary.H"

#include <vector>

namespace Foam
{

//- Insert the particles of a file ('type file')
demParticleColumns insertDemParticlesFromFile
(
    const fvMesh& mesh,
    const dictionary& insertionDict,
    const std::vector<dem::speciesParams>& species
);

//- Insert the particles of another case's cloud ('type case')
demParticleColumns insertDemParticlesFromCase
(
    const fvMesh& mesh,
    const dictionary& insertionDict,
    const std::vector<dem::speciesParams>& species
);

//- Dispatch on 'type': random (default), file or case
demParticleColumns insertDemParticles
(
    const fvMesh& mesh,
    const dictionary& insertionDict,
    const std::vector<dem::speciesParams>& species
);

} // End namespace Foam

#endif
