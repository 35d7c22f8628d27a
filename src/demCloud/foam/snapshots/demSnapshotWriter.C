/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demSnapshotWriter.H"
#include "OFstream.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "Pstream.H"

#include <cstdio>
#include <string>

namespace
{

// The value of attribute 'key' in an XML line, or "" if absent
std::string xmlAttribute(const std::string& line, const std::string& key)
{
    const std::string tag = key + "=\"";
    const auto start = line.find(tag);
    if (start == std::string::npos) return "";
    const auto from = start + tag.size();
    const auto end = line.find('"', from);
    return end == std::string::npos ? "" : line.substr(from, end - from);
}


std::string indexed(const Foam::word& name, Foam::label index)
{
    char buf[32];
    std::snprintf(buf, sizeof(buf), "_%06d", int(index));
    return name + buf;
}


// The PointData declarations and arrays shared by .vtp and .pvtp
const char* const fieldNames[] = {"d", "U", "speciesId", "origId", "origProcId"};
const char* const fieldTypes[] = {"Float64", "Float64", "Int32", "Int32", "Int32"};
const int fieldComponents[] = {1, 3, 1, 1, 1};


void writePiece
(
    const Foam::fileName& file,
    const Foam::demParticleColumns& p,
    Foam::scalar time
)
{
    using namespace Foam;
    OFstream os(file);
    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot write the particle snapshot " << file << exit(FatalError);
    }
    os.precision(12);
    const label n = p.size();

    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\""
        << " header_type=\"UInt64\">\n<PolyData>\n"
        << "<FieldData>\n<DataArray type=\"Float64\" Name=\"TimeValue\""
        << " NumberOfTuples=\"1\" format=\"ascii\">" << time
        << "</DataArray>\n</FieldData>\n"
        << "<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
        << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        << "<PointData Scalars=\"d\" Vectors=\"U\">\n";

    auto open = [&](int f)
    {
        os  << "<DataArray type=\"" << fieldTypes[f] << "\" Name=\""
            << fieldNames[f] << "\" NumberOfComponents=\""
            << fieldComponents[f] << "\" format=\"ascii\">\n";
    };
    const char* const close = "\n</DataArray>\n";

    open(0);
    for (label i = 0; i < n; ++i) os << p.d[i] << (i % 8 == 7 ? '\n' : ' ');
    os << close;
    open(1);
    for (label i = 0; i < n; ++i)
    {
        os << p.U[i].x() << ' ' << p.U[i].y() << ' ' << p.U[i].z() << '\n';
    }
    os << close;
    open(2);
    for (label i = 0; i < n; ++i) os << p.speciesId[i] << (i % 16 == 15 ? '\n' : ' ');
    os << close;
    open(3);
    for (label i = 0; i < n; ++i) os << p.origId[i] << (i % 16 == 15 ? '\n' : ' ');
    os << close;
    open(4);
    for (label i = 0; i < n; ++i) os << p.origProcId[i] << (i % 16 == 15 ? '\n' : ' ');
    os << close << "</PointData>\n";

    os  << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\""
        << " format=\"ascii\">\n";
    for (label i = 0; i < n; ++i)
    {
        const vector& x = p.position[i];
        os << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    }
    os << close << "</Points>\n";

    // One vertex cell per particle, so that ParaView draws the points
    os  << "<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\""
        << " format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << i << (i % 16 == 15 ? '\n' : ' ');
    os  << close << "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << i + 1 << (i % 16 == 15 ? '\n' : ' ');
    os  << close << "</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}


void writeParallelIndex
(
    const Foam::fileName& file,
    const Foam::fileName& pieceDir,
    const Foam::word& stem,
    Foam::label nProcs
)
{
    using namespace Foam;
    OFstream os(file);
    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"LittleEndian\""
        << " header_type=\"UInt64\">\n<PPolyData GhostLevel=\"0\">\n"
        << "<PPointData Scalars=\"d\" Vectors=\"U\">\n";
    for (int f = 0; f < 5; ++f)
    {
        os  << "<PDataArray type=\"" << fieldTypes[f] << "\" Name=\""
            << fieldNames[f] << "\" NumberOfComponents=\""
            << fieldComponents[f] << "\"/>\n";
    }
    os  << "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\""
        << " NumberOfComponents=\"3\"/>\n</PPoints>\n";
    for (label proci = 0; proci < nProcs; ++proci)
    {
        os  << "<Piece Source=\"" << pieceDir.c_str() << '/' << stem.c_str()
            << "_p" << proci << ".vtp\"/>\n";
    }
    os << "</PPolyData>\n</VTKFile>\n";
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

Foam::demSnapshotWriter::demSnapshotWriter
(
    const fileName& dir,
    const word& name,
    scalar restartTime
)
:
    dir_(dir),
    name_(name)
{
    if (restartTime > -GREAT)
    {
        readCollection(restartTime);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demSnapshotWriter::readCollection(scalar restartTime)
{
    // Every processor reads it (a small file), so all agree on the numbering
    const fileName pvd = collectionFile();
    if (!isFile(pvd)) return;

    IFstream is(pvd);
    std::string line;
    while (is.good() && is.getLine(line))
    {
        const std::string t = xmlAttribute(line, "timestep");
        const std::string f = xmlAttribute(line, "file");
        if (line.find("<DataSet") == std::string::npos || t.empty() || f.empty())
        {
            continue;
        }
        const scalar time = std::stod(t);
        if (time < restartTime)
        {
            times_.append(time);
            files_.append(fileName(f));
        }
    }
}


void Foam::demSnapshotWriter::writeCollection() const
{
    const fileName pvd = collectionFile();
    const fileName tmp = pvd + ".tmp";
    {
        OFstream os(tmp);
        os.precision(12);
        os  << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"Collection\" version=\"1.0\""
            << " byte_order=\"LittleEndian\">\n<Collection>\n";
        forAll(times_, i)
        {
            os  << "<DataSet timestep=\"" << times_[i]
                << "\" group=\"\" part=\"0\" file=\"" << files_[i].c_str()
                << "\"/>\n";
        }
        os << "</Collection>\n</VTKFile>\n";
    }
    // Replace in one step, so a viewer never reads half a collection
    mv(tmp, pvd);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::demSnapshotWriter::write
(
    const demParticleColumns& particles,
    scalar time
)
{
    const label index = times_.size();
    const word stem(indexed(name_, index));
    fileName listed;

    if (Pstream::parRun())
    {
        const fileName pieceDir(stem);
        mkDir(dir_/pieceDir);
        writePiece
        (
            dir_/pieceDir/(stem + "_p" + Foam::name(Pstream::myProcNo()) + ".vtp"),
            particles, time
        );
        listed = stem + ".pvtp";
        if (Pstream::master())
        {
            writeParallelIndex(dir_/listed, pieceDir, stem, Pstream::nProcs());
        }
    }
    else
    {
        mkDir(dir_);
        listed = stem + ".vtp";
        writePiece(dir_/listed, particles, time);
    }

    times_.append(time);
    files_.append(listed);
    if (Pstream::master())
    {
        writeCollection();
    }
    return listed;
}
