/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    The analysis of demMixingAnalysis (moved here verbatim from
    applications/utilities/postProcessing/demMixingAnalysis/demMixingAnalysis.C
    so that the utility and the run-time functionObject share it): settings,
    tables, and the per-time analysis (analyse(), the former body of the
    utility's time loop).
\*---------------------------------------------------------------------------*/

#include "demMixingAnalyser.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "uniformDimensionedFields.H"
#include "demCloudIO.H"
#include "demSpeciesDict.H"
#include "demMixingStatistics.H"

#include <memory>

using namespace Foam;
using namespace Foam::demAnalysis;

namespace
{

// * * * * * * * * * * * * * * * * Settings  * * * * * * * * * * * * * * * //

label positiveLabel(const dictionary& dict, const word& key)
{
    const label n = dict.get<label>(key);
    if (n < 1)
    {
        FatalIOErrorInFunction(dict)
            << "'" << key << "' must be a positive integer, got " << n
            << exit(FatalIOError);
    }
    return n;
}


scalar percentEntry(const dictionary& dict, const word& key, scalar deflt)
{
    const scalar v = dict.getOrDefault<scalar>(key, deflt);
    if (!(v > 0 && v <= 100))
    {
        FatalIOErrorInFunction(dict)
            << "'" << key << "' must be a percentage in (0, 100], got " << v
            << exit(FatalIOError);
    }
    return v;
}


vector nonZeroVector(const dictionary& dict, const word& key)
{
    const vector v = dict.get<vector>(key);
    if (mag(v) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "'" << key << "' must be a non-zero vector, got " << v
            << exit(FatalIOError);
    }
    return v;
}


struct samplingCells
{
    bool cylindrical = true;
    label nAxial = 1, nRadial = 1, nAzimuthal = 1;
    vector min = Zero, max = Zero;
    Vector<label> n = Vector<label>(1, 1, 1);
    scalar minPerSample = 10;

    label size() const
    {
        return cylindrical
            ? nAxial*nRadial*nAzimuthal : n.x()*n.y()*n.z();
    }

    //- The cell of x, or -1 outside the sampled volume
    label cell(const axisFrame& f, const vector& x) const
    {
        if (cylindrical)
        {
            const label a = binIndex(f.axial(x), 0, f.length, nAxial);
            const label r = equalAreaRing(f.radial(x), f.radius, nRadial);
            const label t =
                binIndex(f.azimuth(x), 0, constant::mathematical::twoPi, nAzimuthal);
            if (a < 0 || r < 0 || t < 0) return -1;
            return (a*nRadial + r)*nAzimuthal + t;
        }
        label ijk[3];
        for (direction d = 0; d < 3; ++d)
        {
            ijk[d] = binIndex(x[d], min[d], max[d], n[d]);
            if (ijk[d] < 0) return -1;
        }
        return (ijk[2]*n.y() + ijk[1])*n.x() + ijk[0];
    }
};


struct bedSettings
{
    bool enabled = false;
    vector up = vector(0, 0, 1);
    scalar topPercentile = 80;
    bool surfaceMax = true;
    scalar surfacePercentile = 95;
    label largeSpecies = -1;
};


struct endZoneSettings
{
    bool enabled = false;
    scalar width = 0;
};


struct crossSectionSettings
{
    bool enabled = false;
    vector up = vector(0, 1, 0);
    vector rising = vector(1, 0, 0);
    label nSectors = 36;
};


struct settings
{
    word cloudName;
    axisFrame frame;
    label nAxialBins = 1;
    label nRadialBins = 1;
    samplingCells sampling;
    bedSettings bed;
    endZoneSettings endZones;
    crossSectionSettings crossSection;
};


//- 'up' of a sub-dictionary, or -g of constant/g
vector upDirection(const dictionary& d, const fvMesh& mesh)
{
    if (d.found("up")) return nonZeroVector(d, "up");
    IOobject gIO
    (
        "g", mesh.time().constant(), mesh,
        IOobject::MUST_READ, IOobject::NO_WRITE
    );
    if (!gIO.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        FatalIOErrorInFunction(d)
            << "No 'up' direction given and no constant/g to take it "
            << "from" << exit(FatalIOError);
    }
    const uniformDimensionedVectorField g(gIO);
    if (mag(g.value()) < VSMALL)
    {
        FatalIOErrorInFunction(d)
            << "constant/g is zero: give the 'up' direction"
            << exit(FatalIOError);
    }
    return -g.value();
}


settings readSettings
(
    const dictionary& dict,
    const dictionary& cloudDict,
    const wordList& speciesNames,
    const scalarList& speciesDiameter,
    const fvMesh& mesh
)
{
    // every keyword is read below (a misspelt one would silently take a
    // default); the run-time functionObject's dictionary also holds the
    // functionObject's own controls
    checkDemKeywords
    (
        dict,
        {
            "cloudName", "axis", "nAxialBins", "nRadialBins", "sampling",
            "endZones", "crossSection", "bed",
            "type", "libs", "enabled", "log", "region", "writeControl",
            "writeInterval", "executeControl", "executeInterval", "timeStart",
            "timeEnd"
        },
        "demMixingAnalysis", true
    );
    const std::vector<std::pair<const char*, wordList>> subKeys
    {
        {"axis", {"origin", "direction", "azimuthReference", "length", "radius"}},
        {"sampling", {"type", "nAxial", "nRadial", "nAzimuthal", "min", "max", "n",
                      "minParticlesPerSample"}},
        {"endZones", {"width"}},
        {"crossSection", {"up", "rising", "nSectors"}},
        {"bed", {"enabled", "up", "topLayerPercentile", "surface",
                 "surfacePercentile", "largeSpecies"}}
    };
    for (const auto& sk : subKeys)
    {
        if (const dictionary* d = dict.findDict(sk.first))
        {
            checkDemKeywords(*d, sk.second, word("demMixingAnalysis ") + sk.first, false);
        }
    }

    settings s;
    s.cloudName = dict.getOrDefault<word>
    (
        "cloudName", cloudDict.getOrDefault<word>("cloudName", "demCloud")
    );

    const dictionary& ad = dict.subDict("axis");
    s.frame.origin = ad.get<point>("origin");
    s.frame.setAxis
    (
        nonZeroVector(ad, "direction"),
        ad.getOrDefault<vector>("azimuthReference", Zero)
    );
    s.frame.length = readPositiveScalar(ad, "length");
    s.frame.radius = readPositiveScalar(ad, "radius");

    s.nAxialBins = positiveLabel(dict, "nAxialBins");
    s.nRadialBins = positiveLabel(dict, "nRadialBins");

    const dictionary& sd = dict.subDict("sampling");
    const word type = sd.get<word>("type");
    if (type == "cylindrical")
    {
        s.sampling.cylindrical = true;
        s.sampling.nAxial = positiveLabel(sd, "nAxial");
        s.sampling.nRadial = positiveLabel(sd, "nRadial");
        s.sampling.nAzimuthal = positiveLabel(sd, "nAzimuthal");
    }
    else if (type == "grid")
    {
        s.sampling.cylindrical = false;
        s.sampling.min = sd.get<vector>("min");
        s.sampling.max = sd.get<vector>("max");
        s.sampling.n = sd.get<Vector<label>>("n");
        for (direction d = 0; d < 3; ++d)
        {
            if (s.sampling.n[d] < 1 || !(s.sampling.max[d] > s.sampling.min[d]))
            {
                FatalIOErrorInFunction(sd)
                    << "grid sampling needs max > min and n >= 1 in every "
                    << "direction; got min " << s.sampling.min << " max "
                    << s.sampling.max << " n " << s.sampling.n
                    << exit(FatalIOError);
            }
        }
    }
    else
    {
        FatalIOErrorInFunction(sd)
            << "Unknown sampling 'type' " << type
            << "; valid types: cylindrical grid" << exit(FatalIOError);
    }
    s.sampling.minPerSample =
        sd.getOrDefault<scalar>("minParticlesPerSample", 10);
    if (s.sampling.minPerSample < 1)
    {
        FatalIOErrorInFunction(sd)
            << "'minParticlesPerSample' must be >= 1, got "
            << s.sampling.minPerSample << exit(FatalIOError);
    }

    const dictionary* ezPtr = dict.findDict("endZones");
    if (ezPtr)
    {
        s.endZones.enabled = true;
        s.endZones.width = ezPtr->get<scalar>("width");
        if (!(s.endZones.width > 0 && s.endZones.width <= s.frame.length/2))
        {
            FatalIOErrorInFunction(*ezPtr)
                << "'width' must be in (0, L/2] = (0, " << s.frame.length/2
                << "] m (axis/length L), got " << s.endZones.width
                << exit(FatalIOError);
        }
    }

    const dictionary* csPtr = dict.findDict("crossSection");
    if (csPtr)
    {
        const dictionary& cd = *csPtr;
        crossSectionSettings& c = s.crossSection;
        c.enabled = true;
        c.up = upDirection(cd, mesh);
        c.rising = nonZeroVector(cd, "rising");
        const vector& a = s.frame.axis;
        const vector upN = c.up - (c.up & a)*a;
        if (mag(upN) < 1e-6*mag(c.up))
        {
            FatalIOErrorInFunction(cd)
                << "'up' " << c.up << " is along the axis " << a
                << ": the cross-section has no bottom" << exit(FatalIOError);
        }
        const vector riseN = c.rising - (c.rising & a)*a - (c.rising & upN)*upN/magSqr(upN);
        if (mag(riseN) < 1e-3*mag(c.rising))
        {
            FatalIOErrorInFunction(cd)
                << "'rising' " << c.rising << " must have a part normal to "
                << "the axis " << a << " and to 'up' " << c.up
                << exit(FatalIOError);
        }
        c.nSectors = cd.getOrDefault<label>("nSectors", 36);
        if (c.nSectors < 2)
        {
            FatalIOErrorInFunction(cd)
                << "'nSectors' must be an integer >= 2, got " << c.nSectors
                << exit(FatalIOError);
        }
    }

    const dictionary* bdPtr = dict.findDict("bed");
    if (bdPtr)
    {
        const dictionary& bd = *bdPtr;
        s.bed.enabled = bd.getOrDefault<bool>("enabled", true);
        s.bed.up = upDirection(bd, mesh);
        s.bed.up /= mag(s.bed.up);
        s.bed.topPercentile = percentEntry(bd, "topLayerPercentile", 80);
        const word surf = bd.getOrDefault<word>("surface", "max");
        if (surf != "max" && surf != "percentile")
        {
            FatalIOErrorInFunction(bd)
                << "Unknown 'surface' " << surf << "; valid: max percentile"
                << exit(FatalIOError);
        }
        s.bed.surfaceMax = (surf == "max");
        s.bed.surfacePercentile = percentEntry(bd, "surfacePercentile", 95);
        if (bd.found("largeSpecies"))
        {
            const word name = bd.get<word>("largeSpecies");
            s.bed.largeSpecies = speciesNames.find(name);
            if (s.bed.largeSpecies < 0)
            {
                FatalIOErrorInFunction(bd)
                    << "'largeSpecies' " << name << " is not a species of "
                    << "constant/demCloudProperties present in the cloud; "
                    << "species present: " << speciesNames
                    << exit(FatalIOError);
            }
        }
        else
        {
            s.bed.largeSpecies = findMax(speciesDiameter);
        }
    }

    return s;
}


// * * * * * * * * * * * * * * * *  Output  * * * * * * * * * * * * * * * * //

std::unique_ptr<OFstream> openTable
(
    const fileName& dir,
    const word& name,
    const string& header
)
{
    if (!Pstream::master()) return nullptr;
    std::unique_ptr<OFstream> os(new OFstream(dir/name));
    os->precision(12);
    *os << "# demMixingAnalysis: " << name.c_str() << nl
        << "# " << header.c_str() << nl;
    return os;
}


string perSpecies(const word& prefix, const wordList& names)
{
    string s;
    for (const word& n : names) s += " " + prefix + n;
    return s;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * *  State  * * * * * * * * * * * * * * * * //

struct Foam::demMixingAnalyser::state
{
    const fvMesh& mesh;
    labelList column;
    wordList names;
    label nSp;
    settings set;
    fileName outDir;
    std::unique_ptr<OFstream> mixingOs, comOs, axialOs, radialOs, bedOs, surfOs;
    std::unique_ptr<OFstream> endOs, csOs, csDistOs, formOs;
    scalarList diam;
};


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demMixingAnalyser::demMixingAnalyser
(
    const fvMesh& mesh,
    const dictionary& cloudDict,
    const dictionary& dict,
    const labelList& column,
    const fileName& outDir
)
{
    const Time& runTime = mesh.time();
    const auto speciesParams = readDemSpeciesList(cloudDict);
    label nSp = 0;
    for (const label c : column) nSp = max(nSp, c + 1);
    wordList names(nSp);
    scalarList diam(nSp);
    forAll(column, k)
    {
        if (column[k] < 0) continue;
        names[column[k]] = word(speciesParams[k].name);
        diam[column[k]] = speciesParams[k].diameter;
    }

    const settings set = readSettings(dict, cloudDict, names, diam, mesh);
    const label nA = set.nAxialBins;
    const label nR = set.nRadialBins;
    const label nCells = set.sampling.size();

    if (Pstream::master()) mkDir(outDir);

    auto mixingOs = openTable
    (
        outDir, "mixing.dat",
        "time nParticles nOutside nSamples meanPerSample"
      + perSpecies("Lacey_", names) + perSpecies("segIndex_", names)
      + perSpecies("dAxialCoM_", names)
      + "   (Lacey: sampling cells with >= minParticlesPerSample; dAxialCoM = "
        "(s_k - s_all)/L)"
    );
    string comHeader = "time";
    for (const word& n : names)
    {
        comHeader += " n_" + n + " x_" + n + " y_" + n + " z_" + n
          + " s_" + n + " r_" + n;
    }
    auto comOs = openTable(outDir, "centreOfMass.dat", comHeader);
    auto axialOs = openTable
    (
        outDir, "axialDistribution.dat",
        "time s" + perSpecies("n_", names) + "   (counts per axial bin, s = bin centre)"
    );
    auto radialOs = openTable
    (
        outDir, "radialDistribution.dat",
        "time r" + perSpecies("n_", names)
      + "   (counts per equal-width radial bin, r = bin centre)"
    );
    std::unique_ptr<OFstream> bedOs, surfOs;
    if (set.bed.enabled)
    {
        bedOs = openTable
        (
            outDir, "bed.dat",
            "time nParticles hTopLayer nTopLayer"
          + perSpecies("meanHeight_", names) + perSpecies("topShare_", names)
          + " largeTopShare largeShareAll   (heights along 'up' from the axis "
            "origin; top layer: h > hTopLayer)"
        );
        surfOs = openTable
        (
            outDir, "bedSurface.dat",
            string("time s height nParticles   (height: ")
          + (set.bed.surfaceMax ? "max" : "percentile")
          + " of particle tops h + d/2 per axial bin; NaN: empty bin)"
        );
    }

    std::unique_ptr<OFstream> endOs, csOs, csDistOs, formOs;
    if (set.endZones.enabled)
    {
        endOs = openTable
        (
            outDir, "endZones.dat",
            "time nEnd nMiddle" + perSpecies("endShare_", names)
          + perSpecies("middleShare_", names) + perSpecies("endFraction_", names)
          + perSpecies("endExcess_", names)
          + "   (end zones: centres within width of s = 0 or L; share: of the "
            "particles in the zones; fraction: of the species' particles; "
            "excess: fraction over its value for centres uniform in [d/2, L - d/2])"
        );
    }
    if (set.crossSection.enabled)
    {
        csOs = openTable
        (
            outDir, "crossSection.dat",
            "time" + perSpecies("meanAngle_", names) + perSpecies("dAngle_", names)
          + "   (angle about the axis in degrees, 0 at the bottom, > 0 toward "
            "the rising wall; dAngle = mean of k - mean of all)"
        );
        csDistOs = openTable
        (
            outDir, "crossSectionDistribution.dat",
            "time angle" + perSpecies("n_", names)
          + "   (counts per angle sector, angle = sector centre in degrees)"
        );
    }
    if (set.bed.enabled)
    {
        string modes;
        for (label m = 1; m <= nA/2; ++m) modes += " a_" + Foam::name(m);
        formOs = openTable
        (
            outDir, "bedform.dat",
            "time meanSurface rmsSurface halfRange dominantMode dominantAmplitude"
            " dominantWavelength" + modes
          + "   (surface of bedSurface.dat about its mean; a_m: amplitude of "
            "mode m, wavelength L/m, profile periodic over L; nan with an empty bin)"
        );
    }

    Info<< "demMixingAnalysis of cloud " << set.cloudName << ": "
        << nSp << " species " << names << ", " << nA << " axial and " << nR
        << " radial bins, " << nCells << " sampling cells" << nl << endl;

    (void)runTime;
    state* st = new state{mesh, column, names, nSp, set, outDir, nullptr, nullptr,
                          nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                          nullptr, nullptr, scalarList()};
    st->mixingOs = std::move(mixingOs);
    st->comOs = std::move(comOs);
    st->axialOs = std::move(axialOs);
    st->radialOs = std::move(radialOs);
    st->bedOs = std::move(bedOs);
    st->surfOs = std::move(surfOs);
    st->endOs = std::move(endOs);
    st->csOs = std::move(csOs);
    st->csDistOs = std::move(csDistOs);
    st->formOs = std::move(formOs);
    st->diam = diam;
    s_.reset(st);
}


Foam::demMixingAnalyser::~demMixingAnalyser()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::word& Foam::demMixingAnalyser::cloudName() const
{
    return s_->set.cloudName;
}


const Foam::fileName& Foam::demMixingAnalyser::outputDir() const
{
    return s_->outDir;
}


Foam::word Foam::demMixingAnalyser::cloudNameOf
(
    const dictionary& dict,
    const dictionary& cloudDict
)
{
    return dict.getOrDefault<word>
    (
        "cloudName", cloudDict.getOrDefault<word>("cloudName", "demCloud")
    );
}


//- Per species of constant/demCloudProperties: its column in the tables
//  (species numbered in order among those with particles at one of the
//  times), or -1 where no time has one of its particles
labelList Foam::demMixingAnalyser::presentSpeciesColumns
(
    Time& runTime,
    const instantList& timeDirs,
    const fvMesh& mesh,
    const word& cloudName,
    const label nSpecies
)
{
    labelList count(nSpecies, 0);
    forAll(timeDirs, timei)
    {
        runTime.setTime(timeDirs[timei], timei);
        for (const label k : readDemCloud(mesh, cloudName).speciesId)
        {
            if (k >= 0 && k < nSpecies) ++count[k];
        }
    }
    reduce(count, sumOp<labelList>());
    labelList column(nSpecies, -1);
    label n = 0;
    forAll(count, k)
    {
        if (count[k] > 0) column[k] = n++;
    }
    return column;
}



Foam::labelList Foam::demMixingAnalyser::presentSpeciesColumns
(
    const fvMesh& mesh,
    const word& cloudName,
    const label nSpecies
)
{
    labelList count(nSpecies, 0);
    for (const label k : readDemCloud(mesh, cloudName).speciesId)
    {
        if (k >= 0 && k < nSpecies) ++count[k];
    }
    reduce(count, sumOp<labelList>());
    labelList column(nSpecies, -1);
    label n = 0;
    forAll(count, k)
    {
        if (count[k] > 0) column[k] = n++;
    }
    return column;
}


void Foam::demMixingAnalyser::analyse()
{
    const fvMesh& mesh = s_->mesh;
    const Time& runTime = mesh.time();
    const labelList& column = s_->column;
    const label nSp = s_->nSp;
    const settings& set = s_->set;
    const axisFrame& f = set.frame;
    const label nA = set.nAxialBins;
    const label nR = set.nRadialBins;
    const label nCells = set.sampling.size();
    (void)nCells;
    std::unique_ptr<OFstream>& mixingOs = s_->mixingOs;
    std::unique_ptr<OFstream>& comOs = s_->comOs;
    std::unique_ptr<OFstream>& axialOs = s_->axialOs;
    std::unique_ptr<OFstream>& radialOs = s_->radialOs;
    std::unique_ptr<OFstream>& bedOs = s_->bedOs;
    std::unique_ptr<OFstream>& surfOs = s_->surfOs;
    std::unique_ptr<OFstream>& endOs = s_->endOs;
    std::unique_ptr<OFstream>& csOs = s_->csOs;
    std::unique_ptr<OFstream>& csDistOs = s_->csDistOs;
    std::unique_ptr<OFstream>& formOs = s_->formOs;
    const scalarList& diam = s_->diam;
    const scalar NaN = std::numeric_limits<scalar>::quiet_NaN();

    demParticleColumns p = readDemCloud(mesh, set.cloudName);
    for (label& k : p.speciesId)
    {
        k = (k >= 0 && k < column.size()) ? column[k] : -1;
    }

    label nTotal = p.size();
    reduce(nTotal, sumOp<label>());
    Info<< "Time = " << runTime.timeName() << ": " << nTotal
        << " particles" << endl;
    if (nTotal == 0)
    {
        Info<< "    no cloud " << set.cloudName << ": skipped" << endl;
        return;
    }

    // Local accumulation, then one reduce per quantity
    scalarField axialN(nA*nSp, 0), radialN(nR*nSp, 0), cellN(nCells*nSp, 0);
    scalarField n(nSp, 0), sumS(nSp, 0), sumR(nSp, 0);
    vectorField sumX(nSp, Zero);
    label nOutside = 0;
    label nBadSpecies = 0;
    scalarField nEnd(nSp, 0), sumAngle(nSp, 0);
    const label nSec = set.crossSection.nSectors;
    scalarField secN(set.crossSection.enabled ? nSec*nSp : 0, 0);

    for (label i = 0; i < p.size(); ++i)
    {
        const label k = p.speciesId[i];
        if (k < 0 || k >= nSp)
        {
            ++nBadSpecies;
            continue;
        }
        const vector& x = p.position[i];
        const scalar s = f.axial(x);
        const scalar r = f.radial(x);
        n[k] += 1;
        sumX[k] += x;
        sumS[k] += s;
        sumR[k] += r;

        const label a = binIndex(s, 0, f.length, nA);
        const label rb = binIndex(r, 0, f.radius, nR);
        if (a < 0 || rb < 0) ++nOutside;
        if (a >= 0) axialN[a*nSp + k] += 1;
        if (rb >= 0) radialN[rb*nSp + k] += 1;
        const label c = set.sampling.cell(f, x);
        if (c >= 0) cellN[c*nSp + k] += 1;
        if (set.endZones.enabled && inEndZone(s, set.endZones.width, f.length))
        {
            nEnd[k] += 1;
        }
        if (set.crossSection.enabled)
        {
            const scalar psi = bedAngle
            (
                f, x, set.crossSection.up, set.crossSection.rising
            );
            sumAngle[k] += psi;
            const label b = binIndex
            (
                psi, -constant::mathematical::pi,
                constant::mathematical::pi, nSec
            );
            if (b >= 0) secN[b*nSp + k] += 1;
        }
    }
    reduce(nBadSpecies, sumOp<label>());
    if (nBadSpecies)
    {
        FatalErrorInFunction
            << nBadSpecies << " particles at time " << runTime.timeName()
            << " have a speciesId outside 0.." << column.size() - 1
            << " (the species of constant/demCloudProperties)"
            << exit(FatalError);
    }
    reduce(nOutside, sumOp<label>());
    reduce(axialN, sumOp<scalarField>());
    reduce(radialN, sumOp<scalarField>());
    reduce(cellN, sumOp<scalarField>());
    reduce(n, sumOp<scalarField>());
    reduce(sumS, sumOp<scalarField>());
    reduce(sumR, sumOp<scalarField>());
    reduce(sumX, sumOp<vectorField>());
    reduce(nEnd, sumOp<scalarField>());
    reduce(sumAngle, sumOp<scalarField>());
    reduce(secN, sumOp<scalarField>());

    const scalar sAll = sum(sumS)/sum(n);
    if (mixingOs)
    {
        OFstream& os = *mixingOs;
        const indexResult l0 = laceyIndex(cellN, nSp, 0, set.sampling.minPerSample);
        os  << runTime.timeName() << ' ' << nTotal << ' ' << nOutside
            << ' ' << l0.nCells << ' ' << l0.meanPerCell;
        for (label k = 0; k < nSp; ++k)
        {
            os << ' ' << laceyIndex(cellN, nSp, k, set.sampling.minPerSample).value;
        }
        for (label k = 0; k < nSp; ++k)
        {
            os << ' ' << segregationIndex(axialN, nSp, k, set.sampling.minPerSample).value;
        }
        for (label k = 0; k < nSp; ++k)
        {
            os << ' ' << (n[k] > 0 ? (sumS[k]/n[k] - sAll)/f.length : NaN);
        }
        os << endl;

        OFstream& cs = *comOs;
        cs << runTime.timeName();
        for (label k = 0; k < nSp; ++k)
        {
            const bool any = n[k] > 0;
            const vector c = any ? sumX[k]/n[k] : vector::uniform(NaN);
            cs  << ' ' << n[k] << ' ' << c.x() << ' ' << c.y() << ' '
                << c.z() << ' ' << (any ? sumS[k]/n[k] : NaN) << ' '
                << (any ? sumR[k]/n[k] : NaN);
        }
        cs << endl;

        for (label a = 0; a < nA; ++a)
        {
            *axialOs << runTime.timeName() << ' ' << (a + 0.5)*f.length/nA;
            for (label k = 0; k < nSp; ++k) *axialOs << ' ' << axialN[a*nSp + k];
            *axialOs << nl;
        }
        axialOs->flush();
        for (label b = 0; b < nR; ++b)
        {
            *radialOs << runTime.timeName() << ' ' << (b + 0.5)*f.radius/nR;
            for (label k = 0; k < nSp; ++k) *radialOs << ' ' << radialN[b*nSp + k];
            *radialOs << nl;
        }
        radialOs->flush();
    }

    if (endOs)
    {
        OFstream& os = *endOs;
        const scalar nE = sum(nEnd);
        const scalar nM = sum(n) - nE;
        os << runTime.timeName() << ' ' << nE << ' ' << nM;
        for (label k = 0; k < nSp; ++k) os << ' ' << (nE > 0 ? nEnd[k]/nE : NaN);
        for (label k = 0; k < nSp; ++k)
        {
            os << ' ' << (nM > 0 ? (n[k] - nEnd[k])/nM : NaN);
        }
        for (label k = 0; k < nSp; ++k) os << ' ' << (n[k] > 0 ? nEnd[k]/n[k] : NaN);
        for (label k = 0; k < nSp; ++k)
        {
            const scalar fU =
                uniformEndFraction(set.endZones.width, diam[k], f.length);
            os << ' ' << (n[k] > 0 && fU > 0 ? nEnd[k]/n[k]/fU : NaN);
        }
        os << endl;
    }
    if (csOs)
    {
        const scalar deg = 180/constant::mathematical::pi;
        const scalar meanAll = sum(sumAngle)/sum(n);
        OFstream& os = *csOs;
        os << runTime.timeName();
        for (label k = 0; k < nSp; ++k)
        {
            os << ' ' << (n[k] > 0 ? deg*sumAngle[k]/n[k] : NaN);
        }
        for (label k = 0; k < nSp; ++k)
        {
            os << ' ' << (n[k] > 0 ? deg*(sumAngle[k]/n[k] - meanAll) : NaN);
        }
        os << endl;
        for (label b = 0; b < nSec; ++b)
        {
            *csDistOs << runTime.timeName() << ' ' << -180 + (b + 0.5)*360.0/nSec;
            for (label k = 0; k < nSp; ++k) *csDistOs << ' ' << secN[b*nSp + k];
            *csDistOs << nl;
        }
        csDistOs->flush();
    }

    if (!set.bed.enabled) return;

    // Bed: heights along 'up' from the axis origin
    const vector& up = set.bed.up;
    scalarField h(p.size()), top(p.size());
    labelList bin(p.size());
    scalar hMin = GREAT, hMax = -GREAT;
    scalarField sumH(nSp, 0);
    scalarField surfMax(nA, -GREAT), binN(nA, 0);
    for (label i = 0; i < p.size(); ++i)
    {
        h[i] = (p.position[i] - f.origin) & up;
        top[i] = h[i] + 0.5*p.d[i];
        bin[i] = binIndex(f.axial(p.position[i]), 0, f.length, nA);
        hMin = min(hMin, min(h[i], top[i]));
        hMax = max(hMax, top[i]);
        sumH[p.speciesId[i]] += h[i];
        if (bin[i] >= 0)
        {
            surfMax[bin[i]] = max(surfMax[bin[i]], top[i]);
            binN[bin[i]] += 1;
        }
    }
    reduce(hMin, minOp<scalar>());
    reduce(hMax, maxOp<scalar>());
    reduce(sumH, sumOp<scalarField>());
    reduce(surfMax, maxOp<scalarField>());
    reduce(binN, sumOp<scalarField>());
    const scalar tol = 1e-12*max(scalar(1), hMax - hMin);

    // Top layer threshold: the height below which X % of the particles lie
    auto countBelow = [&](scalar t)
    {
        label c = 0;
        for (const scalar hi : h) if (hi <= t) ++c;
        reduce(c, sumOp<label>());
        return scalar(c);
    };
    const scalar hTop = bisectPercentile
    (
        countBelow, hMin - tol, hMax + tol, set.bed.topPercentile/100,
        scalar(nTotal), tol
    );
    scalarField nTop(nSp, 0);
    forAll(h, i)
    {
        if (h[i] > hTop) nTop[p.speciesId[i]] += 1;
    }
    reduce(nTop, sumOp<scalarField>());
    const scalar nTopAll = sum(nTop);

    // Surface per axial bin: max, or a percentile by a bisection done for
    // all bins at once (one reduce of the bin counts per iteration)
    scalarField surf(nA, NaN);
    if (set.bed.surfaceMax)
    {
        forAll(surf, a) if (binN[a] > 0) surf[a] = surfMax[a];
    }
    else
    {
        scalarField lo(nA, hMin - tol), hi(surfMax + tol);
        const scalar q = set.bed.surfacePercentile/100;
        for (int it = 0; it < 200; ++it)
        {
            if (max(hi - lo) <= tol) break;
            const scalarField mid(0.5*(lo + hi));
            scalarField c(nA, 0);
            forAll(top, i)
            {
                if (bin[i] >= 0 && top[i] <= mid[bin[i]]) c[bin[i]] += 1;
            }
            reduce(c, sumOp<scalarField>());
            forAll(c, a)
            {
                if (c[a] >= std::ceil(q*binN[a] - 1e-9)) hi[a] = mid[a];
                else lo[a] = mid[a];
            }
        }
        forAll(surf, a) if (binN[a] > 0) surf[a] = hi[a];
    }

    if (bedOs)
    {
        OFstream& os = *bedOs;
        os << runTime.timeName() << ' ' << nTotal << ' ' << hTop << ' ' << nTopAll;
        for (label k = 0; k < nSp; ++k)
        {
            os << ' ' << (n[k] > 0 ? sumH[k]/n[k] : NaN);
        }
        for (label k = 0; k < nSp; ++k)
        {
            os << ' ' << (nTopAll > 0 ? nTop[k]/nTopAll : NaN);
        }
        const label L = set.bed.largeSpecies;
        os  << ' ' << (nTopAll > 0 ? nTop[L]/nTopAll : NaN) << ' '
            << n[L]/sum(n) << endl;

        for (label a = 0; a < nA; ++a)
        {
            *surfOs << runTime.timeName() << ' ' << (a + 0.5)*f.length/nA
                << ' ' << surf[a] << ' ' << binN[a] << nl;
        }
        surfOs->flush();

        // Bedform: the surface profile about its mean and its spectrum
        OFstream& fs = *formOs;
        fs << runTime.timeName();
        bool complete = true;
        for (const scalar x : surf) complete = complete && !std::isnan(x);
        const label nModes = nA/2;
        if (!complete || nModes < 1)
        {
            for (label i = 0; i < 6 + nModes; ++i) fs << ' ' << NaN;
        }
        else
        {
            const scalar mean = average(surf);
            const scalarField a = profileSpectrum(surf);
            label mDom = 1;
            for (label m = 1; m <= nModes; ++m) if (a[m] > a[mDom]) mDom = m;
            fs  << ' ' << mean << ' ' << std::sqrt(average(sqr(surf - mean)))
                << ' ' << 0.5*(max(surf) - min(surf)) << ' ' << mDom << ' '
                << a[mDom] << ' ' << f.length/mDom;
            for (label m = 1; m <= nModes; ++m) fs << ' ' << a[m];
        }
        fs << endl;
    }
}


// ************************************************************************* //
