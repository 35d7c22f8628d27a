/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demGraphicsFrame.H"

#include <cstdio>
#include <cstring>
#include <fstream>

namespace
{

const char magic[8] = {'D', 'E', 'M', 'F', 'R', 'M', '0', '1'};

template<class T>
void put(std::ofstream& os, const T& v)
{
    os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template<class T>
void putArray(std::ofstream& os, const std::vector<T>& v)
{
    if (!v.empty())
    {
        os.write
        (
            reinterpret_cast<const char*>(v.data()),
            std::streamsize(v.size()*sizeof(T))
        );
    }
}

template<class T>
bool get(std::ifstream& is, T& v)
{
    return bool(is.read(reinterpret_cast<char*>(&v), sizeof(T)));
}

template<class T>
bool getArray(std::ifstream& is, std::vector<T>& v, std::int64_t n)
{
    v.resize(std::size_t(n));
    return n == 0
        || is.read
           (
               reinterpret_cast<char*>(v.data()),
               std::streamsize(v.size()*sizeof(T))
           );
}

// Write with 'fill' to '<dir>/.<name>.tmp', then rename onto <dir>/<name>
template<class Fill>
bool atomicWrite(const std::string& dir, const std::string& name, Fill fill)
{
    const std::string tmp = dir + "/." + name + ".tmp";
    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        if (!os)
        {
            return false;
        }
        fill(os);
        os.flush();
        if (!os)
        {
            std::remove(tmp.c_str());
            return false;
        }
    }
    return std::rename(tmp.c_str(), (dir + "/" + name).c_str()) == 0;
}

} // End anonymous namespace


void Foam::demGraphicsFrame::clear()
{
    position.clear();
    d.clear();
    U.clear();
    omega.clear();
    speciesId.clear();
    origProcId.clear();
    origId.clear();
    sliceCentre.clear();
    sliceU.clear();
    sliceAlpha.clear();
}


std::string Foam::demGraphicsFrameName(std::int64_t index, std::int32_t rank)
{
    char buf[64];
    std::snprintf
    (
        buf, sizeof(buf), "frame_%08lld.p%d.bin",
        static_cast<long long>(index), int(rank)
    );
    return buf;
}


bool Foam::writeDemGraphicsFrame
(
    const std::string& dir,
    const demGraphicsFrame& f
)
{
    return atomicWrite
    (
        dir, demGraphicsFrameName(f.index, f.rank),
        [&f](std::ofstream& os)
        {
            os.write(magic, sizeof(magic));
            put(os, f.rank);
            put(os, f.nRanks);
            put(os, f.index);
            put(os, f.step);
            put(os, f.time);
            put(os, f.nParticles());
            put(os, f.nGlobal);
            put(os, f.nSlice());
            putArray(os, f.position);
            putArray(os, f.d);
            putArray(os, f.U);
            putArray(os, f.omega);
            putArray(os, f.speciesId);
            putArray(os, f.origProcId);
            putArray(os, f.origId);
            putArray(os, f.sliceCentre);
            putArray(os, f.sliceU);
            putArray(os, f.sliceAlpha);
        }
    );
}


bool Foam::readDemGraphicsFrame(const std::string& file, demGraphicsFrame& f)
{
    std::ifstream is(file, std::ios::binary);
    char m[8];
    if (!is.read(m, sizeof(m)) || std::memcmp(m, magic, sizeof(m)) != 0)
    {
        return false;
    }
    std::int64_t n = 0, nSlice = 0;
    bool ok =
        get(is, f.rank) && get(is, f.nRanks) && get(is, f.index)
     && get(is, f.step) && get(is, f.time) && get(is, n) && get(is, f.nGlobal)
     && get(is, nSlice) && n >= 0 && nSlice >= 0;
    ok = ok
     && getArray(is, f.position, 3*n) && getArray(is, f.d, n)
     && getArray(is, f.U, 3*n) && getArray(is, f.omega, 3*n)
     && getArray(is, f.speciesId, n) && getArray(is, f.origProcId, n)
     && getArray(is, f.origId, n)
     && getArray(is, f.sliceCentre, 3*nSlice) && getArray(is, f.sliceU, 3*nSlice)
     && getArray(is, f.sliceAlpha, nSlice);
    return ok;
}


bool Foam::writeFileAtomically
(
    const std::string& dir,
    const std::string& name,
    const std::string& text
)
{
    return atomicWrite
    (
        dir, name,
        [&text](std::ofstream& os) { os << text; }
    );
}
