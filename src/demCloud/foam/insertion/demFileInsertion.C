/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demFileInsertion.H"
#include "demRandomInsertion.H"
#include "demSpeciesDict.H"
#include "IFstream.H"
#include "Time.H"
#include "cloud.H"
#include "OSspecific.H"
#include "stringOps.H"
#include "ListOps.H"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

namespace
{

using namespace Foam;

//- One particle as read, with where it came from (file and line, or the
//  particle's index in a field file)
struct record
{
    vector x = Zero;
    vector U = Zero;
    vector omega = Zero;
    word species;
    scalar d = -1;          // < 0: the species' diameter
    label line = -1;
};


//- Where the records came from, for the messages
struct source
{
    fileName file;          // the data file (case: the cloud's x field)
    bool byIndex = false;   // case: 'line' is the particle's index
};


std::string where(const source& src, const record& r)
{
    return src.byIndex
        ? "particle " + std::to_string(r.line) + " of " + std::string(src.file)
        : std::string(src.file) + " line " + std::to_string(r.line);
}


fileName expandedFile(const fvMesh& mesh, const dictionary& dict, const word& key)
{
    fileName f(dict.get<fileName>(key));
    f.expand();
    if (!f.isAbsolute())
    {
        f = mesh.time().globalPath()/f;
    }
    return f;
}


// * * * * * * * * * * * * * * * * *  CSV  * * * * * * * * * * * * * * * * * //

std::vector<record> readCsv(const fileName& file, const word& defaultSpecies)
{
    std::ifstream is(file);
    if (!is.good())
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file)
            << "Cannot open the particle file " << file << exit(FatalIOError);
    }
    static const wordList allowed
    ({"x", "y", "z", "u", "v", "w", "wx", "wy", "wz", "species", "d"});

    std::vector<record> out;
    labelList column(allowed.size(), -1);
    bool haveHeader = false;
    label nColumns = 0;
    std::string line;
    label lineNo = 0;
    while (std::getline(is, line))
    {
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::replace(line.begin(), line.end(), ',', ' ');
        std::replace(line.begin(), line.end(), ';', ' ');
        std::replace(line.begin(), line.end(), '\t', ' ');
        std::istringstream ls(line);
        std::vector<std::string> cells;
        for (std::string c; ls >> c; ) cells.push_back(c);
        if (cells.empty()) continue;

        if (!haveHeader)
        {
            haveHeader = true;
            nColumns = label(cells.size());
            forAll(cells, i)
            {
                std::string name = cells[i];
                std::transform
                (
                    name.begin(), name.end(), name.begin(),
                    [](unsigned char c) { return std::tolower(c); }
                );
                const label k = allowed.find(word(name));
                if (k < 0 || column[k] >= 0)
                {
                    FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file, lineNo)
                        << (k < 0 ? "Unknown" : "Repeated") << " column '"
                        << cells[i].c_str() << "' in the header of " << file
                        << " line " << lineNo << "; allowed columns: "
                        << allowed << exit(FatalIOError);
                }
                column[k] = i;
            }
            for (const label k : {0, 1, 2})
            {
                if (column[k] < 0)
                {
                    FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file, lineNo)
                        << "The header of " << file << " line " << lineNo
                        << " has no column '" << allowed[k] << "' (required: x y z;"
                        << " optional: u v w wx wy wz species d)"
                        << exit(FatalIOError);
                }
            }
            if (column[9] < 0 && defaultSpecies.empty())
            {
                FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file, lineNo)
                    << "The header of " << file << " line " << lineNo
                    << " has no column 'species' and the insertion dictionary"
                    << " gives no 'species'" << exit(FatalIOError);
            }
            continue;
        }

        if (label(cells.size()) != nColumns)
        {
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file, lineNo)
                << file << " line " << lineNo << " has " << label(cells.size())
                << " values for the header's " << nColumns << " columns"
                << exit(FatalIOError);
        }
        auto number = [&](label k, scalar deflt)
        {
            if (column[k] < 0) return deflt;
            const std::string& c = cells[column[k]];
            char* end = nullptr;
            const double v = std::strtod(c.c_str(), &end);
            if (end == c.c_str() || *end != '\0' || !std::isfinite(v))
            {
                FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file, lineNo)
                    << file << " line " << lineNo << ": column '" << allowed[k]
                    << "' = '" << c.c_str() << "' is not a finite number"
                    << exit(FatalIOError);
            }
            return scalar(v);
        };
        record r;
        r.line = lineNo;
        r.x = vector(number(0, 0), number(1, 0), number(2, 0));
        r.U = vector(number(3, 0), number(4, 0), number(5, 0));
        r.omega = vector(number(6, 0), number(7, 0), number(8, 0));
        r.species = column[9] >= 0 ? word(cells[column[9]]) : defaultSpecies;
        r.d = column[10] >= 0 ? number(10, 0) : -1;
        if (column[10] >= 0 && !(r.d > 0))
        {
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file, lineNo)
                << file << " line " << lineNo << ": diameter d = " << r.d
                << " is out of range: allowed range (0, inf)" << exit(FatalIOError);
        }
        out.push_back(r);
    }
    if (!haveHeader)
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file)
            << "The particle file " << file << " has no header line"
            << " (x y z [u v w] [wx wy wz] [species] [d])" << exit(FatalIOError);
    }
    return out;
}


// * * * * * * * * * * * * * * * * * List  * * * * * * * * * * * * * * * * * //

//- Skip an optional FoamFile header, taking its format (ascii/binary)
void skipOptionalHeader(Istream& is)
{
    token first(is);
    if (first.isWord() && first.wordToken() == "FoamFile")
    {
        const dictionary header(is);
        is.format(header.getOrDefault<word>("format", "ascii"));
    }
    else
    {
        is.putBack(first);
    }
}


std::vector<record> readList(const fileName& file, const word& defaultSpecies)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file)
            << "Cannot open the particle file " << file << exit(FatalIOError);
    }
    skipOptionalHeader(is);
    label expected = -1;
    token t(is);
    if (t.isLabel())
    {
        expected = t.labelToken();
    }
    else
    {
        is.putBack(t);
    }
    is.readBegin("List");

    std::vector<record> out;
    while (true)
    {
        token next(is);
        if (!is.good())
        {
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file, is.lineNumber())
                << file << ": the list of particles is not closed by ')'"
                << exit(FatalIOError);
        }
        if (next.isPunctuation() && next.pToken() == token::END_LIST) break;
        is.putBack(next);
        record r;
        r.line = is.lineNumber();
        is.readBegin("particle");
        is >> r.x >> r.U >> r.omega;
        token sp(is);
        if (sp.isWord())
        {
            r.species = sp.wordToken();
        }
        else if (sp.isPunctuation() && sp.pToken() == token::END_LIST && !defaultSpecies.empty())
        {
            is.putBack(sp);
            r.species = defaultSpecies;
        }
        else
        {
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file, r.line)
                << file << " line " << r.line << ": expected the species name"
                << " after (x y z) (u v w) (wx wy wz), got " << sp.info()
                << exit(FatalIOError);
        }
        token dt(is);
        if (dt.isNumber())
        {
            r.d = dt.number();
            if (!(r.d > 0))
            {
                FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file, r.line)
                    << file << " line " << r.line << ": diameter d = " << r.d
                    << " is out of range: allowed range (0, inf)"
                    << exit(FatalIOError);
            }
        }
        else
        {
            is.putBack(dt);
        }
        is.readEnd("particle");
        out.push_back(r);
    }
    if (expected >= 0 && expected != label(out.size()))
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file, is.lineNumber())
            << file << ": the list announces " << expected << " particles and"
            << " holds " << label(out.size()) << exit(FatalIOError);
    }
    return out;
}


// * * * * * * * * * * * * * * * * * Case  * * * * * * * * * * * * * * * * * //

//- An IOField file of a cloud read without a registry (ASCII or binary)
template<class Type>
Field<Type> readFieldFile(const fileName& file)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file)
            << "Cannot read the cloud field " << file << exit(FatalIOError);
    }
    skipOptionalHeader(is);
    return Field<Type>(is);
}

} // End anonymous namespace


namespace
{

//- Check and place the records on this mesh (see demFileInsertion.H)
demParticleColumns place
(
    const fvMesh& mesh,
    const dictionary& dict,
    const source& src,
    const std::vector<record>& recs,
    const std::vector<dem::speciesParams>& species
)
{
    const scalar tol = dict.getOrDefault<scalar>("overlapTolerance", 0.005);
    if (!(tol >= 0 && tol < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'overlapTolerance' = " << tol << " is out of range: "
            << "allowed range [0, 1)" << exit(FatalIOError);
    }
    const label n = label(recs.size());
    List<vector> x(n);
    scalarField r(n);
    labelList sp(n);
    scalar dLargest = SMALL;
    for (label i = 0; i < n; ++i)
    {
        const record& p = recs[i];
        const auto it = std::find_if
        (
            species.begin(), species.end(),
            [&](const dem::speciesParams& s) { return s.name == p.species; }
        );
        if (it == species.end())
        {
            std::string names;
            for (const auto& s : species) names += " " + s.name;
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, src.file, src.byIndex ? -1 : p.line)
                << where(src, p).c_str() << ": unknown species '" << p.species
                << "'; species of constant/demCloudProperties:" << names.c_str()
                << exit(FatalIOError);
        }
        sp[i] = label(it - species.begin());
        x[i] = p.x;
        r[i] = 0.5*(p.d > 0 ? p.d : it->diameter);
        dLargest = max(dLargest, 2*r[i]);
    }

    // Overlaps: a hash grid of cells of the largest diameter
    {
        const scalar h = dLargest;
        std::map<std::tuple<long, long, long>, std::vector<label>> grid;
        auto cellOf = [&](const vector& p)
        {
            return std::make_tuple
            (
                long(std::floor(p.x()/h)), long(std::floor(p.y()/h)),
                long(std::floor(p.z()/h))
            );
        };
        for (label i = 0; i < n; ++i)
        {
            const auto c = cellOf(x[i]);
            for (long a = -1; a <= 1; ++a)
            for (long b = -1; b <= 1; ++b)
            for (long e = -1; e <= 1; ++e)
            {
                const auto it = grid.find
                (
                    std::make_tuple(std::get<0>(c) + a, std::get<1>(c) + b, std::get<2>(c) + e)
                );
                if (it == grid.end()) continue;
                for (const label j : it->second)
                {
                    const scalar gap = mag(x[i] - x[j]) - (r[i] + r[j]);
                    const scalar allowed = tol*2*min(r[i], r[j]);
                    if (gap < -allowed)
                    {
                        FatalIOError
                        (
                            FUNCTION_NAME, __FILE__, __LINE__, src.file,
                            src.byIndex ? -1 : recs[i].line
                        )   << where(src, recs[i]).c_str() << ": the particle at " << x[i]
                            << " (d = " << 2*r[i] << ") overlaps the one of "
                            << where(src, recs[j]).c_str() << " at " << x[j] << " (d = "
                            << 2*r[j] << ") by " << -gap << " m; allowed overlap: "
                            << allowed << " m (overlapTolerance " << tol
                            << " of the smaller diameter)" << exit(FatalIOError);
                    }
                }
            }
            grid[c].push_back(i);
        }
    }

    // Inside the mesh: centre and six extreme points (pulled in by the
    // tolerance: a settled particle overlaps its wall a little), over all
    // processors; a centre on a processor boundary goes to the lowest one
    labelList found(6*n, Zero);
    labelList owner(n, labelMax);
    for (label i = 0; i < n; ++i)
    {
        const scalar reach = r[i]*(1 - 2*tol);
        for (direction c = 0; c < 6; ++c)
        {
            vector dx = Zero;
            dx[c/2] = (c % 2 ? -reach : reach);
            if (mesh.findCell(x[i] + dx, polyMesh::CELL_TETS) >= 0) found[6*i + c] = 1;
        }
        if (mesh.findCell(x[i], polyMesh::CELL_TETS) >= 0) owner[i] = Pstream::myProcNo();
    }
    Pstream::listCombineGather(found, plusEqOp<label>());
    Pstream::listCombineScatter(found);
    Pstream::listCombineGather(owner, minEqOp<label>());
    Pstream::listCombineScatter(owner);
    for (label i = 0; i < n; ++i)
    {
        bool inside = owner[i] != labelMax;
        for (direction c = 0; c < 6; ++c) inside = inside && found[6*i + c] > 0;
        if (!inside)
        {
            const boundBox bb(mesh.points(), true);
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, src.file, src.byIndex ? -1 : recs[i].line)
                << where(src, recs[i]).c_str() << ": the particle at " << x[i] << " (d = "
                << 2*r[i] << ") is (partly) outside the mesh (bounding box "
                << bb.min() << " " << bb.max() << ")" << exit(FatalIOError);
        }
    }

    demParticleColumns particles;
    for (label i = 0; i < n; ++i)
    {
        if (owner[i] == Pstream::myProcNo())
        {
            particles.append(x[i], recs[i].U, recs[i].omega, 2*r[i], sp[i], 0, i);
        }
    }
    return particles;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::demParticleColumns Foam::insertDemParticlesFromFile
(
    const fvMesh& mesh,
    const dictionary& dict,
    const std::vector<dem::speciesParams>& species
)
{
    source src;
    src.file = expandedFile(mesh, dict, "file");
    const word deflt = src.file.ext() == "csv" ? "csv" : "list";
    const word format = dict.getOrDefault<word>("format", deflt);
    const word defaultSpecies = dict.getOrDefault<word>("species", word::null);
    std::vector<record> recs;
    if (format == "csv")
    {
        recs = readCsv(src.file, defaultSpecies);
    }
    else if (format == "list")
    {
        recs = readList(src.file, defaultSpecies);
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Unknown 'format' " << format << "; allowed: csv list"
            << exit(FatalIOError);
    }
    Info<< "Read " << label(recs.size()) << " particles from " << src.file
        << " (" << format << ")" << endl;
    return place(mesh, dict, src, recs, species);
}


Foam::demParticleColumns Foam::insertDemParticlesFromCase
(
    const fvMesh& mesh,
    const dictionary& dict,
    const std::vector<dem::speciesParams>& species
)
{
    const fileName srcCase = expandedFile(mesh, dict, "case");
    if (!isDir(srcCase/"constant"))
    {
        FatalIOErrorInFunction(dict)
            << "The source 'case' " << srcCase << " is not a case folder (no constant/)"
            << exit(FatalIOError);
    }
    const instantList times = Time::findTimes(srcCase);
    // 'time': latestTime (default) or one of the source's times
    token timeTok(word("latestTime"));
    if (dict.found("time"))
    {
        dict.lookup("time") >> timeTok;
    }
    label ti = -1;
    if (timeTok.isWord() && timeTok.wordToken() == "latestTime")
    {
        ti = times.size() - 1;
    }
    else if (timeTok.isNumber())
    {
        const scalar t = timeTok.number();
        forAll(times, i)
        {
            if (mag(times[i].value() - t) <= 1e-9*max(scalar(1), mag(t))) ti = i;
        }
    }
    if (ti < 0)
    {
        std::string names;
        for (const instant& t : times)
        {
            if (t.name() != "constant") names += " " + std::string(t.name());
        }
        FatalIOErrorInFunction(dict)
            << "Time ";
        if (timeTok.isNumber()) FatalIOError << timeTok.number();
        else FatalIOError << timeTok;
        FatalIOError
            << " is not a time of the source case " << srcCase
            << "; its times:" << names.c_str() << " (or: latestTime)"
            << exit(FatalIOError);
    }

    // the source's species, by name
    IFstream propsIs(srcCase/"constant"/"demCloudProperties");
    if (!propsIs.good())
    {
        FatalIOErrorInFunction(dict)
            << "The source case has no constant/demCloudProperties: " << srcCase
            << exit(FatalIOError);
    }
    const dictionary srcProps(propsIs);
    const auto srcSpecies = readDemSpeciesList(srcProps);
    const word srcCloud = dict.getOrDefault<word>
    (
        "cloudName", srcProps.getOrDefault<word>("cloudName", "demCloud")
    );
    const fileName dir = srcCase/times[ti].name()/cloud::prefix/srcCloud;
    if (!isDir(dir))
    {
        FatalIOErrorInFunction(dict)
            << "No cloud " << srcCloud << " at time " << times[ti].name()
            << " of the source case " << srcCase
            << (isDir(srcCase/"processor0") ? " (decomposed: run reconstructPar there first)" : "")
            << exit(FatalIOError);
    }
    const vectorField x(readFieldFile<vector>(dir/"x"));
    const vectorField U(readFieldFile<vector>(dir/"U"));
    const vectorField omega(readFieldFile<vector>(dir/"omega"));
    const scalarField d(readFieldFile<scalar>(dir/"d"));
    const labelField sid(readFieldFile<label>(dir/"speciesId"));
    const label n = x.size();
    if (U.size() != n || omega.size() != n || d.size() != n || sid.size() != n)
    {
        FatalIOErrorInFunction(dict)
            << "The fields x U omega d speciesId of " << dir << " differ in length ("
            << n << " " << U.size() << " " << omega.size() << " " << d.size()
            << " " << sid.size() << ")" << exit(FatalIOError);
    }
    const vector shift = dict.getOrDefault<vector>("translate", Zero);

    source src;
    src.file = dir/"speciesId";
    src.byIndex = true;
    std::vector<record> recs(n);
    for (label i = 0; i < n; ++i)
    {
        record& r = recs[i];
        r.line = i;
        if (sid[i] < 0 || sid[i] >= label(srcSpecies.size()))
        {
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, src.file)
                << where(src, r).c_str() << ": speciesId " << sid[i] << " is not a species"
                << " of the source case (0.." << label(srcSpecies.size()) - 1 << ")"
                << exit(FatalIOError);
        }
        r.x = x[i] + shift;
        r.U = U[i];
        r.omega = omega[i];
        r.d = d[i];
        r.species = word(srcSpecies[sid[i]].name);
    }
    src.file = dir/"x";
    Info<< "Read " << n << " particles of cloud " << srcCloud << " at time "
        << times[ti].name() << " of case " << srcCase << endl;
    return place(mesh, dict, src, recs, species);
}


Foam::demParticleColumns Foam::insertDemParticles
(
    const fvMesh& mesh,
    const dictionary& dict,
    const std::vector<dem::speciesParams>& species
)
{
    const word type = dict.getOrDefault<word>("type", "random");
    // each type's keywords (demRandomInsertion.C, the file and case readers
    // above and place())
    static const HashTable<wordList> keywords
    {
        {"random", {"type", "region", "particles", "seed", "U", "UFluctuation",
                    "maxAttemptsPerParticle"}},
        {"file", {"type", "file", "format", "species", "overlapTolerance"}},
        {"case", {"type", "case", "time", "cloudName", "translate", "overlapTolerance"}}
    };
    if (keywords.found(type))
    {
        checkDemKeywords(dict, keywords[type], "insertion type " + type, false);
    }
    if (type == "random")
    {
        return insertDemParticlesRandomly(mesh, dict, species);
    }
    else if (type == "file")
    {
        return insertDemParticlesFromFile(mesh, dict, species);
    }
    else if (type == "case")
    {
        return insertDemParticlesFromCase(mesh, dict, species);
    }
    FatalIOErrorInFunction(dict)
        << "Unknown insertion 'type' " << type << "; allowed: random file case"
        << exit(FatalIOError);
    return demParticleColumns();
}


// ************************************************************************* //
