/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demParcel.H"
#include "Cloud.H"
#include "IOField.H"
#include "IOstreams.H"

// The extra fields are contiguous after the particle base: d_, U_, omega_,
// speciesId_, x_ (binary streaming writes them as one block)
const std::size_t Foam::demParcel::sizeofFields
(
    sizeof(demParcel) - sizeof(particle)
);


Foam::demParcel::demParcel
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    particle(mesh, is, readFields, newFormat),
    d_(0),
    U_(Zero),
    omega_(Zero),
    speciesId_(-1),
    x_(position())
{
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is >> d_ >> U_ >> omega_ >> speciesId_ >> x_;
        }
        else
        {
            is.read(reinterpret_cast<char*>(&d_), sizeofFields);
        }
    }
    is.check(FUNCTION_NAME);
}


void Foam::demParcel::readFields(Cloud<demParcel>& c)
{
    const bool valid = c.size();

    particle::readFields(c);

    IOField<scalar> d(c.fieldIOobject("d", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, d);
    IOField<vector> U(c.fieldIOobject("U", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, U);
    IOField<vector> omega(c.fieldIOobject("omega", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, omega);
    IOField<label> speciesId
    (
        c.fieldIOobject("speciesId", IOobject::MUST_READ),
        valid
    );
    c.checkFieldIOobject(c, speciesId);

    // Exact positions: optional (clouds from other tools have none)
    IOobject xIO(c.fieldIOobject("x", IOobject::MUST_READ));
    label hasX = xIO.typeHeaderOk<IOField<vector>>(true) ? 1 : 0;
    reduce(hasX, maxOp<label>());
    IOField<vector> x(xIO, hasX && valid);
    if (hasX) c.checkFieldIOobject(c, x);

    label i = 0;
    for (demParcel& p : c)
    {
        p.d_ = d[i];
        p.U_ = U[i];
        p.omega_ = omega[i];
        p.speciesId_ = speciesId[i];
        p.x_ = hasX ? x[i] : p.position();
        ++i;
    }
}


void Foam::demParcel::writeFields(const Cloud<demParcel>& c)
{
    particle::writeFields(c);

    const label np = c.size();

    IOField<scalar> d(c.fieldIOobject("d", IOobject::NO_READ), np);
    IOField<vector> U(c.fieldIOobject("U", IOobject::NO_READ), np);
    IOField<vector> omega(c.fieldIOobject("omega", IOobject::NO_READ), np);
    IOField<label> speciesId(c.fieldIOobject("speciesId", IOobject::NO_READ), np);
    IOField<vector> x(c.fieldIOobject("x", IOobject::NO_READ), np);

    label i = 0;
    for (const demParcel& p : c)
    {
        d[i] = p.d_;
        U[i] = p.U_;
        omega[i] = p.omega_;
        speciesId[i] = p.speciesId_;
        x[i] = p.x_;
        ++i;
    }

    d.write(np > 0);
    U.write(np > 0);
    omega.write(np > 0);
    speciesId.write(np > 0);
    x.write(np > 0);
}


Foam::Ostream& Foam::operator<<(Ostream& os, const demParcel& p)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const particle&>(p)
            << token::SPACE << p.d_
            << token::SPACE << p.U_
            << token::SPACE << p.omega_
            << token::SPACE << p.speciesId_
            << token::SPACE << p.x_;
    }
    else
    {
        os  << static_cast<const particle&>(p);
        os.write(reinterpret_cast<const char*>(&p.d_), demParcel::sizeofFields);
    }
    os.check(FUNCTION_NAME);
    return os;
}
