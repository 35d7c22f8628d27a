/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demCloudIO.H"
#include "demParcel.H"
#include "Cloud.H"
#include "CompactIOField.H"
#include "IOField.H"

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
    historyKeys.clear();
    history.clear();
    force.clear();
    torque.clear();
    orderKey.clear();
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
        const label celli = mesh.findCell(x, polyMesh::CELL_TETS);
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

    // 17 significant digits in ASCII: every double reads back bit for bit
    // (restarts and decompositions continue exactly)
    const unsigned int precision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(max(precision, 17u));

    cloud.write();

    // Forces of the last evaluation (restart)
    label anyForce = particles.force.size() == particles.size() && particles.size() ? 1 : 0;
    reduce(anyForce, maxOp<label>());
    if (anyForce)
    {
        IOField<vector> f(cloud.fieldIOobject("f", IOobject::NO_READ), particles.size());
        IOField<vector> t(cloud.fieldIOobject("torque", IOobject::NO_READ), particles.size());
        if (particles.force.size() == particles.size())
        {
            forAll(f, i)
            {
                f[i] = particles.force[i];
                t[i] = particles.torque[i];
            }
        }
        f.write(particles.size() > 0);
        t.write(particles.size() > 0);
    }

    // Order keys of the pair sums (restart)
    label anyKey = particles.orderKey.size() == particles.size() && particles.size() ? 1 : 0;
    reduce(anyKey, maxOp<label>());
    if (anyKey)
    {
        IOField<label> k(cloud.fieldIOobject("orderKey", IOobject::NO_READ), particles.size());
        if (particles.orderKey.size() == particles.size())
        {
            forAll(k, i) k[i] = particles.orderKey[i];
        }
        k.write(particles.size() > 0);
    }

    // Contact history: one list per particle, in the cloud's order
    const bool withHistory = particles.history.size() == particles.size();
    if (withHistory && particles.historyKeys.size() != particles.size())
    {
        FatalErrorInFunction
            << "Contact history keys and values differ in size"
            << abort(FatalError);
    }
    label any = withHistory ? 1 : 0;
    reduce(any, maxOp<label>());
    if (any)
    {
        CompactIOField<labelField, label> keys
        (
            cloud.fieldIOobject("contactHistoryKeys", IOobject::NO_READ),
            particles.size()
        );
        CompactIOField<vectorField, vector> values
        (
            cloud.fieldIOobject("contactHistory", IOobject::NO_READ),
            particles.size()
        );
        if (withHistory)
        {
            forAll(keys, i)
            {
                keys[i] = particles.historyKeys[i];
                values[i] = particles.history[i];
            }
        }
        keys.write(particles.size() > 0);
        values.write(particles.size() > 0);
    }
    IOstream::defaultPrecision(precision);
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
            p.exactPosition(), p.U(), p.omega(), p.d(), p.speciesId(),
            p.origProc(), p.origId()
        );
    }

    const bool valid = cloud.size();

    // Forces of the last evaluation, if written
    IOobject fIO(cloud.fieldIOobject("f", IOobject::MUST_READ));
    label hasF = fIO.typeHeaderOk<IOField<vector>>(true) ? 1 : 0;
    reduce(hasF, maxOp<label>());
    if (hasF)
    {
        IOField<vector> f(fIO, valid);
        IOField<vector> t(cloud.fieldIOobject("torque", IOobject::MUST_READ), valid);
        if (f.size() != cloud.size() || t.size() != cloud.size())
        {
            FatalErrorInFunction
                << f.objectPath() << ": f/torque have " << f.size() << "/" << t.size()
                << " entries for " << cloud.size() << " particles"
                << exit(FatalError);
        }
        particles.force.append(f);
        particles.torque.append(t);
    }

    // Order keys of the pair sums, if written
    IOobject kIO(cloud.fieldIOobject("orderKey", IOobject::MUST_READ));
    label hasK = kIO.typeHeaderOk<IOField<label>>(true) ? 1 : 0;
    reduce(hasK, maxOp<label>());
    if (hasK)
    {
        IOField<label> k(kIO, valid);
        if (k.size() != cloud.size())
        {
            FatalErrorInFunction
                << k.objectPath() << ": orderKey has " << k.size()
                << " entries for " << cloud.size() << " particles" << exit(FatalError);
        }
        particles.orderKey.append(k);
    }

    // Contact history, if the cloud has it
    IOobject keysIO(cloud.fieldIOobject("contactHistoryKeys", IOobject::MUST_READ));
    // (no class check: the file says labelFieldField, the class labelFieldCompactIOField)
    label found = keysIO.typeHeaderOk<CompactIOField<labelField, label>>(false) ? 1 : 0;
    reduce(found, maxOp<label>());
    if (found)
    {
        CompactIOField<labelField, label> keys(keysIO, valid);
        CompactIOField<vectorField, vector> values
        (
            cloud.fieldIOobject("contactHistory", IOobject::MUST_READ),
            valid
        );
        if (keys.size() != cloud.size() || values.size() != cloud.size())
        {
            FatalErrorInFunction
                << keys.objectPath() << ": contactHistoryKeys/contactHistory have " << keys.size()
                << "/" << values.size() << " entries for " << cloud.size()
                << " particles" << exit(FatalError);
        }
        forAll(keys, i)
        {
            if (keys[i].size() != 5*values[i].size())
            {
                FatalErrorInFunction
                    << keys.objectPath() << ": particle " << i << ": "
                    << keys[i].size() << " history keys for " << values[i].size()
                    << " records (5 per record expected)" << exit(FatalError);
            }
            particles.historyKeys.append(keys[i]);
            particles.history.append(values[i]);
        }
    }
    return particles;
}
