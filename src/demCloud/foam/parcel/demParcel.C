/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demParcel.H"
#include "Cloud.H"

namespace Foam
{
    defineTemplateTypeNameAndDebugWithName(Cloud<demParcel>, "Cloud<demParcel>", 0);
}

Foam::demParcel::demParcel
(
    const polyMesh& mesh,
    const vector& position,
    const label celli,
    const scalar d,
    const vector& U,
    const vector& omega,
    const label speciesId
)
:
    particle(mesh, position, celli),
    d_(d),
    U_(U),
    omega_(omega),
    speciesId_(speciesId),
    x_(position)
{}
