/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demCloudIO.H"
#include "demParcel.H"
#include "Cloud.H"

void Foam::demParticleColumns::append
(
    const vector& x,
    const vector& u,
    const vector& w,
    scalar diameter,
    label species,
    label origProc,
    label id
)
{
    position.append(x);
    U.append(u);
    omega.append(w);
    d.append(diameter);
    speciesId.append(species);
    origProcId.append(origProc);
    origId.append(id);
}


void Foam::demParticleColumns::clear()
{
    position.clear();
    U.clear();
    omega.clear();
    d.clear();
    speciesId.clear();
    origProcId.clear();
    origId.clear();
}


void Foam::writeDemCloud
(
    const fvMesh& mesh,
    const word& cloudName,
    const demParticleColumns& particles
)
{
    Cloud<demParcel> cloud(mesh, cloudName, IDLList<demParcel>());

    forAll(particles.position, i)
    {
        const vector& x = particles.position[i];
        const label celli = mesh.findCell(x);
        if (celli < 0)
        {
            FatalErrorInFunction
                << "Particle origProcId " << particles.origProcId[i]
                << " origId " << particles.origId[i] << " at " << x
                << " is outside the mesh of processor " << Pstream::myProcNo()
                << "; cloud " << cloudName << " not written at time "
                << mesh.time().timeName() << exit(FatalError);
        }
        demParcel* p = new demParcel
        (
            mesh, x, celli, particles.d[i], particles.U[i],
            particles.omega[i], particles.speciesId[i]
        );
        p->origProc() = particles.origProcId[i];
        p->origId() = particles.origId[i];
        cloud.addParticle(p);
    }

    cloud.write();
}


Foam::demParticleColumns Foam::readDemCloud
(
    const fvMesh& mesh,
    const word& cloudName
)
{
    // The constructor reads the positions; the other fields follow
    Cloud<demParcel> cloud(mesh, cloudName, false);
    demParcel::readFields(cloud);

    demParticleColumns particles;
    for (const demParcel& p : cloud)
    {
        particles.append
        (
            p.position(), p.U(), p.omega(), p.d(), p.speciesId(),
            p.origProc(), p.origId()
        );
    }
    return particles;
}
