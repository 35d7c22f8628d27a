/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    demPathlines

Group
    demFoam post-processing

Description
    Particle pathlines per species (section 3.3 of the reference): the
    particle velocities are averaged over the selected written times and over
    the cells of a regular grid, then lines are traced from seed points
    through the averaged field (RK4 or RK2 on the trilinear interpolation of
    the cell averages) and written as VTK polylines, one file per species.

    Averaged velocity of grid cell c, species k:
        U_ck = sum over times t, particles i of k in c of U_i / N_ck
    (every particle sample has the same weight). Cells with N_ck below
    minSamples are empty: the interpolation drops them (weights
    renormalised) and a line stops where all surrounding cells are empty.

    Every processor sums its own particles into the grid; only the grid sums
    are reduced (no particle is gathered) and the master traces and writes.

    Settings: system/demPathlinesDict
    \table
        Keyword      | Description                              | Required | Default
        cloudName    | cloud to read           | no | demCloudProperties' cloudName
        grid/min, grid/max | box of the averaging grid          | no  | mesh bounds
        grid/n       | cells of the grid in x, y, z             | yes |
        minSamples   | samples for a non-empty cell             | no  | 3
        seeding/type | points (seeding/points) or cells         | yes |
        seeding/stride | cells: seed at every stride-th non-empty cell | no | 2
        scheme       | RK4 or RK2                               | no  | RK4
        stepFraction | step = stepFraction x cell size / max speed | no | 0.2
        maxSteps     | steps per line                           | no  | 2000
        maxTime      | pathline time per line [s]               | no  | unlimited
        stopSpeed    | stop below this fraction of the max speed | no | 1e-3
    \endtable

    Output in postProcessing/demPathlines/, for each species with particles
    at one of the selected times: pathlines_<species>.vtk (legacy
    ASCII POLYDATA: lines with point data U, speed, time; cell data seed) and
    averagedVelocity_<species>.vtk (STRUCTURED_POINTS, cell data U, samples).

Usage
    demPathlines [-time ranges | -latestTime | ...] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "timeSelector.H"
#include "OFstream.H"
#include "demCloudIO.H"
#include "demSpeciesDict.H"

#include <functional>

using namespace Foam;

namespace
{

struct regularGrid
{
    vector min = Zero;
    vector max = Zero;
    Vector<label> n = Vector<label>(1, 1, 1);

    label size() const { return n.x()*n.y()*n.z(); }
    vector delta() const
    {
        return vector
        (
            (max.x() - min.x())/n.x(), (max.y() - min.y())/n.y(),
            (max.z() - min.z())/n.z()
        );
    }
    label index(label i, label j, label k) const
    {
        return (k*n.y() + j)*n.x() + i;
    }
    //- Cell holding x, or -1 outside
    label cell(const vector& x) const
    {
        label ijk[3];
        for (direction d = 0; d < 3; ++d)
        {
            if (!(x[d] >= min[d]) || x[d] > max[d]) return -1;
            ijk[d] = label((x[d] - min[d])/(max[d] - min[d])*n[d]);
            if (ijk[d] >= n[d]) ijk[d] = n[d] - 1;
        }
        return index(ijk[0], ijk[1], ijk[2]);
    }
    vector centre(label i, label j, label k) const
    {
        const vector dx = delta();
        return min + vector((i + 0.5)*dx.x(), (j + 0.5)*dx.y(), (k + 0.5)*dx.z());
    }
    bool inside(const vector& x) const
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (!(x[d] >= min[d]) || x[d] > max[d]) return false;
        }
        return true;
    }
};


//- Trilinear interpolation of cell-centred values, empty cells left out
//  (fewer than minSamples). Returns false outside the grid or where every
//  surrounding cell is empty.
bool interpolate
(
    const regularGrid& g,
    const vectorField& U,
    const scalarField& samples,
    scalar minSamples,
    const vector& x,
    vector& result
)
{
    if (!g.inside(x)) return false;
    const vector dx = g.delta();
    label i0[3];
    scalar t[3];
    for (direction d = 0; d < 3; ++d)
    {
        const scalar u = (x[d] - g.min[d])/dx[d] - 0.5;
        if (g.n[d] == 1)
        {
            i0[d] = 0;
            t[d] = 0;
            continue;
        }
        i0[d] = label(std::floor(u));
        i0[d] = Foam::max(label(0), Foam::min(i0[d], g.n[d] - 2));
        t[d] = Foam::max(scalar(0), Foam::min(scalar(1), u - i0[d]));
    }
    vector sum = Zero;
    scalar wSum = 0;
    for (label c = 0; c < 8; ++c)
    {
        const label o[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
        scalar w = 1;
        label ijk[3];
        for (direction d = 0; d < 3; ++d)
        {
            ijk[d] = Foam::min(i0[d] + o[d], g.n[d] - 1);
            w *= (o[d] ? t[d] : 1 - t[d]);
        }
        const label celli = g.index(ijk[0], ijk[1], ijk[2]);
        if (w > 0 && samples[celli] >= minSamples)
        {
            sum += w*U[celli];
            wSum += w;
        }
    }
    if (wSum < 1e-9) return false;
    result = sum/wSum;
    return true;
}


struct pathline
{
    DynamicList<point> x;
    DynamicList<vector> U;
    DynamicList<scalar> t;
};


void writePathlines
(
    const fileName& file,
    const word& speciesName,
    const List<pathline>& lines,
    const labelList& seedIds
)
{
    OFstream os(file);
    os.precision(10);
    label nPoints = 0;
    for (const pathline& l : lines) nPoints += l.x.size();

    os  << "# vtk DataFile Version 3.0\n"
        << "demPathlines: time- and cell-averaged particle pathlines of species "
        << speciesName.c_str() << "\nASCII\nDATASET POLYDATA\n"
        << "POINTS " << nPoints << " double\n";
    for (const pathline& l : lines)
    {
        for (const point& p : l.x) os << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    os << "LINES " << lines.size() << ' ' << nPoints + lines.size() << '\n';
    label start = 0;
    for (const pathline& l : lines)
    {
        os << l.x.size();
        for (label i = 0; i < l.x.size(); ++i) os << ' ' << start + i;
        os << '\n';
        start += l.x.size();
    }
    os << "POINT_DATA " << nPoints << "\nVECTORS U double\n";
    for (const pathline& l : lines)
    {
        for (const vector& u : l.U) os << u.x() << ' ' << u.y() << ' ' << u.z() << '\n';
    }
    os << "SCALARS speed double 1\nLOOKUP_TABLE default\n";
    for (const pathline& l : lines)
    {
        for (const vector& u : l.U) os << mag(u) << '\n';
    }
    os << "SCALARS time double 1\nLOOKUP_TABLE default\n";
    for (const pathline& l : lines)
    {
        for (const scalar t : l.t) os << t << '\n';
    }
    os << "CELL_DATA " << lines.size() << "\nSCALARS seed int 1\nLOOKUP_TABLE default\n";
    for (const label s : seedIds) os << s << '\n';
}


void writeAveragedField
(
    const fileName& file,
    const word& speciesName,
    const regularGrid& g,
    const vectorField& U,
    const scalarField& samples
)
{
    OFstream os(file);
    os.precision(10);
    const vector dx = g.delta();
    os  << "# vtk DataFile Version 3.0\n"
        << "demPathlines: time- and cell-averaged particle velocity of species "
        << speciesName.c_str() << "\nASCII\nDATASET STRUCTURED_POINTS\n"
        << "DIMENSIONS " << g.n.x() + 1 << ' ' << g.n.y() + 1 << ' '
        << g.n.z() + 1 << '\n'
        << "ORIGIN " << g.min.x() << ' ' << g.min.y() << ' ' << g.min.z() << '\n'
        << "SPACING " << dx.x() << ' ' << dx.y() << ' ' << dx.z() << '\n'
        << "CELL_DATA " << g.size() << "\nVECTORS U double\n";
    for (const vector& u : U) os << u.x() << ' ' << u.y() << ' ' << u.z() << '\n';
    os << "SCALARS samples double 1\nLOOKUP_TABLE default\n";
    for (const scalar s : samples) os << s << '\n';
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Time- and cell-averaged particle velocities per species and the "
        "pathlines traced through them (system/demPathlinesDict), as VTK."
    );
    timeSelector::addOptions(true, false);

    #include "setRootCase.H"
    #include "createTime.H"
    instantList timeDirs = timeSelector::select0(runTime, args);
    #include "createMesh.H"

    const IOdictionary cloudDict
    (
        IOobject
        (
            "demCloudProperties", runTime.constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    const IOdictionary dict
    (
        IOobject
        (
            "demPathlinesDict", runTime.system(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );

    const auto speciesParams = readDemSpeciesList(cloudDict);
    const label nSp = label(speciesParams.size());
    wordList names(nSp);
    for (label k = 0; k < nSp; ++k) names[k] = word(speciesParams[k].name);

    // every keyword is read below: a misspelt one is refused, not defaulted
    checkDemKeywords
    (
        dict,
        {"cloudName", "grid", "minSamples", "scheme", "stepFraction", "maxSteps",
         "maxTime", "stopSpeed", "seeding"},
        "demPathlines", true
    );
    if (dict.isDict("grid"))
    {
        checkDemKeywords(dict.subDict("grid"), {"min", "max", "n"}, "demPathlines grid", false);
    }
    if (dict.isDict("seeding"))
    {
        checkDemKeywords
        (
            dict.subDict("seeding"), {"type", "points", "stride"}, "demPathlines seeding", false
        );
    }

    const word cloudName = dict.getOrDefault<word>
    (
        "cloudName", cloudDict.getOrDefault<word>("cloudName", "demCloud")
    );

    // Grid (default box: the mesh bounds over all processors)
    regularGrid g;
    {
        const dictionary& gd = dict.subDict("grid");
        boundBox bb(mesh.points(), true);
        g.min = gd.getOrDefault<vector>("min", bb.min());
        g.max = gd.getOrDefault<vector>("max", bb.max());
        g.n = gd.get<Vector<label>>("n");
        for (direction d = 0; d < 3; ++d)
        {
            if (g.n[d] < 1 || !(g.max[d] > g.min[d]))
            {
                FatalIOErrorInFunction(gd)
                    << "The grid needs max > min and n >= 1 in every direction;"
                    << " got min " << g.min << " max " << g.max << " n " << g.n
                    << exit(FatalIOError);
            }
        }
    }
    const scalar minSamples = dict.getOrDefault<scalar>("minSamples", 3);
    if (minSamples < 1)
    {
        FatalIOErrorInFunction(dict)
            << "'minSamples' must be >= 1, got " << minSamples
            << exit(FatalIOError);
    }
    const word scheme = dict.getOrDefault<word>("scheme", "RK4");
    if (scheme != "RK4" && scheme != "RK2")
    {
        FatalIOErrorInFunction(dict)
            << "Unknown 'scheme' " << scheme << "; valid: RK4 RK2"
            << exit(FatalIOError);
    }
    const scalar stepFraction = dict.getOrDefault<scalar>("stepFraction", 0.2);
    const label maxSteps = dict.getOrDefault<label>("maxSteps", 2000);
    const scalar maxTime = dict.getOrDefault<scalar>("maxTime", GREAT);
    const scalar stopSpeed = dict.getOrDefault<scalar>("stopSpeed", 1e-3);
    if (!(stepFraction > 0) || maxSteps < 1 || !(maxTime > 0) || stopSpeed < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Need stepFraction > 0, maxSteps >= 1, maxTime > 0 and "
            << "stopSpeed >= 0; got " << stepFraction << ", " << maxSteps
            << ", " << maxTime << ", " << stopSpeed << exit(FatalIOError);
    }
    const dictionary& sd = dict.subDict("seeding");
    const word seedType = sd.get<word>("type");
    pointField seedPoints;
    label stride = 2;
    if (seedType == "points")
    {
        seedPoints = sd.get<pointField>("points");
    }
    else if (seedType == "cells")
    {
        stride = sd.getOrDefault<label>("stride", 2);
        if (stride < 1)
        {
            FatalIOErrorInFunction(sd)
                << "'stride' must be >= 1, got " << stride << exit(FatalIOError);
        }
    }
    else
    {
        FatalIOErrorInFunction(sd)
            << "Unknown seeding 'type' " << seedType << "; valid: points cells"
            << exit(FatalIOError);
    }

    // Accumulate over the selected times
    List<vectorField> sumU(nSp, vectorField(g.size(), Zero));
    List<scalarField> nU(nSp, scalarField(g.size(), 0));
    labelList nOfSpecies(nSp, 0);
    label nTimes = 0;
    forAll(timeDirs, timei)
    {
        runTime.setTime(timeDirs[timei], timei);
        const demParticleColumns p = readDemCloud(mesh, cloudName);
        label nTotal = p.size();
        reduce(nTotal, sumOp<label>());
        if (nTotal == 0) continue;
        ++nTimes;
        Info<< "Time = " << runTime.timeName() << ": " << nTotal
            << " particles" << endl;
        for (label i = 0; i < p.size(); ++i)
        {
            const label k = p.speciesId[i];
            if (k >= 0 && k < nSp) ++nOfSpecies[k];
            const label c = g.cell(p.position[i]);
            if (k < 0 || k >= nSp || c < 0) continue;
            sumU[k][c] += p.U[i];
            nU[k][c] += 1;
        }
    }
    for (label k = 0; k < nSp; ++k)
    {
        reduce(sumU[k], sumOp<vectorField>());
        reduce(nU[k], sumOp<scalarField>());
    }
    reduce(nOfSpecies, sumOp<labelList>());
    if (nTimes == 0)
    {
        FatalErrorInFunction
            << "No time with particles of cloud " << cloudName
            << " among the selected times" << exit(FatalError);
    }

    const fileName outDir = runTime.globalPath()/"postProcessing"/"demPathlines";
    if (Pstream::master()) mkDir(outDir);

    const vector dx = g.delta();
    const scalar hCell = Foam::min(dx.x(), Foam::min(dx.y(), dx.z()));

    for (label k = 0; k < nSp; ++k)
    {
        // Only the species present (a case may define species it does not use)
        if (nOfSpecies[k] == 0)
        {
            Info<< "Species " << names[k] << ": no particles at the selected "
                << "times, no pathlines" << endl;
            continue;
        }
        vectorField U(sumU[k].size(), Zero);
        scalar uMax = 0;
        forAll(U, c)
        {
            if (nU[k][c] >= minSamples)
            {
                U[c] = sumU[k][c]/nU[k][c];
                uMax = Foam::max(uMax, mag(U[c]));
            }
        }

        // Seeds
        pointField seeds(seedPoints);
        if (seedType == "cells")
        {
            DynamicList<point> s;
            for (label kk = 0; kk < g.n.z(); kk += stride)
            for (label j = 0; j < g.n.y(); j += stride)
            for (label i = 0; i < g.n.x(); i += stride)
            {
                if (nU[k][g.index(i, j, kk)] >= minSamples) s.append(g.centre(i, j, kk));
            }
            seeds.transfer(s);
        }

        // Trace
        DynamicList<pathline> lines;
        DynamicList<label> seedIds;
        const scalar dt = uMax > 0 ? stepFraction*hCell/uMax : 0;
        auto vel = [&](const point& x, vector& u)
        {
            return interpolate(g, U, nU[k], minSamples, x, u);
        };
        forAll(seeds, seedi)
        {
            pathline l;
            point x = seeds[seedi];
            vector u;
            if (dt <= 0 || !vel(x, u)) continue;
            scalar t = 0;
            l.x.append(x); l.U.append(u); l.t.append(t);
            for (label step = 0; step < maxSteps && t < maxTime; ++step)
            {
                if (mag(u) < stopSpeed*uMax) break;
                point xNew;
                vector k2, k3, k4;
                if (scheme == "RK2")
                {
                    if (!vel(x + 0.5*dt*u, k2)) break;
                    xNew = x + dt*k2;
                }
                else
                {
                    if (!vel(x + 0.5*dt*u, k2)) break;
                    if (!vel(x + 0.5*dt*k2, k3)) break;
                    if (!vel(x + dt*k3, k4)) break;
                    xNew = x + dt/6*(u + 2*k2 + 2*k3 + k4);
                }
                vector uNew;
                if (!vel(xNew, uNew)) break;
                x = xNew;
                u = uNew;
                t += dt;
                l.x.append(x); l.U.append(u); l.t.append(t);
            }
            if (l.x.size() >= 2)
            {
                lines.append(l);
                seedIds.append(seedi);
            }
        }

        label nFilled = 0;
        for (const scalar s : nU[k]) if (s >= minSamples) ++nFilled;
        Info<< "Species " << names[k] << ": " << nFilled << " of " << g.size()
            << " grid cells with >= " << minSamples << " samples, max |U| "
            << uMax << ", " << lines.size() << " pathlines from "
            << seeds.size() << " seeds (" << scheme << ", step " << dt
            << " s)" << endl;

        if (Pstream::master())
        {
            writePathlines
            (
                outDir/("pathlines_" + names[k] + ".vtk"), names[k], lines, seedIds
            );
            writeAveragedField
            (
                outDir/("averagedVelocity_" + names[k] + ".vtk"), names[k], g, U,
                nU[k]
            );
        }
    }

    Info<< nl << "Averaged over " << nTimes << " times; wrote " << outDir
        << nl << "End" << nl << endl;
    return 0;
}
