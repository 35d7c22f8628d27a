/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demGraphicsFeed.H"
#include "volFields.H"
#include "OSspecific.H"
#include "Time.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace
{

std::string jsonVector(const Foam::vector& v)
{
    std::ostringstream os;
    os << std::setprecision(17) << '[' << v.x() << ", " << v.y() << ", "
       << v.z() << ']';
    return os.str();
}


// The case description the graphic process reads (species, bounds, views)
std::string caseDescription
(
    const Foam::fvMesh& mesh,
    const Foam::boundBox& bb,
    const Foam::demGraphicsSettings& s,
    Foam::scalar timeStep,
    const Foam::word& cloudName,
    const Foam::wordList& speciesNames,
    const Foam::scalarList& diameters
)
{
    using namespace Foam;
    std::ostringstream os;
    os  << std::setprecision(17)
        << "{\n  \"format\": \"demGraphics 1\",\n"
        << "  \"case\": \"" << mesh.time().globalCaseName().c_str() << "\",\n"
        << "  \"cloud\": \"" << cloudName.c_str() << "\",\n"
        << "  \"nRanks\": " << Pstream::nProcs() << ",\n"
        << "  \"timeStep\": " << timeStep << ",\n"
        << "  \"interval\": " << s.interval << ",\n"
        << "  \"timeInterval\": " << s.timeInterval << ",\n"
        << "  \"axis\": \"" << s.axis.c_str() << "\",\n"
        << "  \"outline\": \"" << s.outline.c_str() << "\",\n"
        << "  \"sliceNormal\": " << jsonVector(s.sliceNormal) << ",\n"
        << "  \"boundsMin\": " << jsonVector(bb.min()) << ",\n"
        << "  \"boundsMax\": " << jsonVector(bb.max()) << ",\n"
        << "  \"species\": [";
    forAll(speciesNames, i)
    {
        os  << (i ? ", " : "") << "{\"name\": \"" << speciesNames[i].c_str()
            << "\", \"diameter\": " << diameters[i];
        if (s.colours.found(speciesNames[i]))
        {
            os << ", \"colour\": " << jsonVector(s.colours[speciesNames[i]]);
        }
        os << '}';
    }
    os << "]\n}\n";
    return os.str();
}


void appendVector(std::vector<double>& v, const Foam::vector& x)
{
    v.push_back(x.x());
    v.push_back(x.y());
    v.push_back(x.z());
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

Foam::demGraphicsFeed::demGraphicsFeed
(
    const fvMesh& mesh,
    const dictionary& dict,
    scalar timeStep,
    const word& cloudName,
    const wordList& speciesNames,
    const scalarList& diameters
)
:
    mesh_(mesh),
    settings_(readDemGraphicsSettings(dict, speciesNames)),
    timeStep_(timeStep),
    dir_(mesh.time().globalPath()/"postProcessing"/"demGraphics"/"frames"),
    lastIndex_(-1),
    lastTime_(-GREAT),
    sliceCells_(),
    warnedShortInterval_(false),
    handOverTime_(0),
    spool_()
{
    const scalar t = mesh_.time().value();
    // collective: every processor, before the master alone writes
    const boundBox bounds(mesh_.points(), true);
    mkDir(dir_);
    if (Pstream::master())
    {
        cleanSpool(frameIndex(t));
        writeFileAtomically
        (
            dir_, "demGraphics.json",
            caseDescription
            (
                mesh_, bounds, settings_, timeStep_, cloudName, speciesNames,
                diameters
            )
        );
    }
    if (settings_.fluidSlice)
    {
        const point p0 =
            settings_.hasSlicePoint
          ? settings_.slicePoint
          : bounds.centre();
        const vector& n = settings_.sliceNormal;
        DynamicList<label> cut;
        const pointField& pts = mesh_.points();
        forAll(mesh_.cells(), celli)
        {
            scalar lo = GREAT, hi = -GREAT;
            for (const label pointi : mesh_.cellPoints(celli))
            {
                const scalar s = (pts[pointi] - p0) & n;
                lo = min(lo, s);
                hi = max(hi, s);
            }
            if (lo <= 0 && hi >= 0)
            {
                cut.append(celli);
            }
        }
        sliceCells_.transfer(cut);
    }

    const std::string spoolDir(dir_);
    spool_.reset
    (
        new demGraphicsSpool
        (
            [spoolDir](const demGraphicsFrame& f)
            {
                return writeDemGraphicsFrame(spoolDir, f);
            }
        )
    );

    Info<< "demCloud " << cloudName << ": graphics frames every ";
    if (settings_.interval)
    {
        Info<< settings_.interval << " DEM steps";
    }
    else
    {
        Info<< settings_.timeInterval << " s";
    }
    Info<< " into " << dir_ << " (demGraphicProcess draws them)" << endl;
}


Foam::demGraphicsFeed::~demGraphicsFeed()
{
    spool_->flush();
    const demGraphicsSpool::counters c = spool_->count();
    std::ostringstream os;
    os  << std::setprecision(17)
        << "{\"rank\": " << Pstream::myProcNo()
        << ", \"nRanks\": " << Pstream::nProcs()
        << ", \"submitted\": " << c.submitted
        << ", \"written\": " << c.written
        << ", \"coalesced\": " << c.coalesced
        << ", \"failed\": " << c.failed
        << ", \"lastIndex\": " << lastIndex_
        << ", \"time\": " << lastTime_ << "}\n";
    writeFileAtomically
    (
        dir_, "end.p" + std::to_string(Pstream::myProcNo()), os.str()
    );
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::int64_t Foam::demGraphicsFeed::frameIndex(scalar t) const
{
    if (settings_.interval)
    {
        return std::llround(t/timeStep_)/settings_.interval;
    }
    return std::int64_t(std::floor(t/settings_.timeInterval + 1e-6));
}


void Foam::demGraphicsFeed::cleanSpool(std::int64_t index) const
{
    for (const fileName& f : readDir(dir_, fileName::FILE))
    {
        const std::string& s = f;
        long long k = -1;
        if (s.compare(0, 5, "end.p") == 0)
        {
            rm(dir_/f);
        }
        else if
        (
            std::sscanf(s.c_str(), "frame_%lld.p", &k) == 1
         && k > index
        )
        {
            rm(dir_/f);
        }
    }
}


void Foam::demGraphicsFeed::fillSlice(demGraphicsFrame& f) const
{
    if (sliceCells_.empty() || !mesh_.foundObject<volVectorField>("U"))
    {
        return;
    }
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    const volScalarField* alpha =
        mesh_.findObject<volScalarField>("alphac");
    const vectorField& C = mesh_.C();
    for (const label celli : sliceCells_)
    {
        appendVector(f.sliceCentre, C[celli]);
        appendVector(f.sliceU, U[celli]);
        f.sliceAlpha.push_back(alpha ? (*alpha)[celli] : 1.0);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::demGraphicsFeed::due(scalar t, scalar deltaT)
{
    if
    (
        !warnedShortInterval_ && settings_.interval
     && deltaT > settings_.interval*timeStep_*(1 + 1e-9)
    )
    {
        warnedShortInterval_ = true;
        Info<< "graphics: the frame interval (" << settings_.interval
            << " DEM steps) is shorter than the case time step ("
            << deltaT/timeStep_ << " DEM steps): one frame per case time step"
            << endl;
    }
    return frameIndex(t) > lastIndex_;
}


void Foam::demGraphicsFeed::post
(
    const demParticleColumns& p,
    label nGlobal,
    scalar t
)
{
    demGraphicsFrame& f = spool_->fill();
    f.clear();
    f.rank = Pstream::myProcNo();
    f.nRanks = Pstream::nProcs();
    f.index = frameIndex(t);
    f.step = std::llround(t/timeStep_);
    f.time = t;
    f.nGlobal = nGlobal;

    const label n = p.size();
    f.position.reserve(3*n);
    f.U.reserve(3*n);
    f.omega.reserve(3*n);
    for (label i = 0; i < n; ++i)
    {
        appendVector(f.position, p.position[i]);
        appendVector(f.U, p.U[i]);
        appendVector(f.omega, p.omega[i]);
        f.d.push_back(p.d[i]);
        f.speciesId.push_back(p.speciesId[i]);
        f.origProcId.push_back(p.origProcId[i]);
        f.origId.push_back(p.origId[i]);
    }
    if (settings_.fluidSlice)
    {
        fillSlice(f);
    }

    lastIndex_ = f.index;
    lastTime_ = t;
    spool_->submit();
}


void Foam::demGraphicsFeed::report() const
{
    const demGraphicsSpool::counters c = spool_->count();
    label submitted = c.submitted, written = c.written;
    label coalesced = c.coalesced, failed = c.failed;
    reduce(submitted, sumOp<label>());
    reduce(written, sumOp<label>());
    reduce(coalesced, sumOp<label>());
    reduce(failed, sumOp<label>());
    const scalar handOver = returnReduce(handOverTime_, maxOp<scalar>());
    // a log line, not data: 6 digits whatever writePrecision the case sets
    std::ostringstream os;
    os  << std::setprecision(6) << "graphics: frame " << lastIndex_
        << " at t = " << lastTime_ << "; pieces handed over " << submitted
        << ", written " << written << ", coalesced (writer busy) " << coalesced
        << ", failed " << failed << "; solver time handing over " << handOver
        << " s (" << 1e6*handOver/std::max(c.submitted, 1L) << " us per frame)";
    Info<< os.str().c_str() << endl;
}
