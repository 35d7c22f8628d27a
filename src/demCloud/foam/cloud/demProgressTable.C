/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demProgressTable.H"
#include "error.H"

#include <cmath>
#include <cstdio>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demProgressTable::demProgressTable
(
    const std::string& prefix,
    label headerEvery
)
:
    prefix_(prefix),
    headerEvery_(headerEvery > 0 ? headerEvery : 20)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demProgressTable::addColumn(const std::string& name, int width)
{
    if (nRows_ > 0)
    {
        FatalErrorInFunction
            << "Column " << name.c_str() << " added after the first row"
            << abort(FatalError);
    }
    names_.push_back(name);
    widths_.push_back(std::max(width, int(name.size())));
}


namespace
{

std::string padLeft(const std::string& s, int width)
{
    return int(s.size()) < width ? std::string(width - s.size(), ' ') + s : s;
}

} // End anonymous namespace


std::string Foam::demProgressTable::header() const
{
    std::string line = prefix_;
    for (std::size_t i = 0; i < names_.size(); ++i)
    {
        line += "  " + padLeft(names_[i], widths_[i]);
    }
    return line;
}


std::string Foam::demProgressTable::row
(
    const std::vector<std::string>& cells
) const
{
    if (cells.size() != names_.size())
    {
        FatalErrorInFunction
            << "A row of " << label(cells.size()) << " cells for "
            << label(names_.size()) << " columns" << abort(FatalError);
    }
    std::string line = prefix_;
    for (std::size_t i = 0; i < cells.size(); ++i)
    {
        line += "  " + padLeft(cells[i], widths_[i]);
    }
    return line;
}


void Foam::demProgressTable::print
(
    Ostream& os,
    const std::vector<std::string>& cells
)
{
    const std::string r = row(cells);
    if (nRows_ % headerEvery_ == 0)
    {
        os << header().c_str() << nl;
    }
    os << r.c_str() << endl;
    ++nRows_;
}


std::string Foam::demProgressTable::sig(double v, int digits)
{
    if (!std::isfinite(v)) return "-";
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
    return buf;
}


std::string Foam::demProgressTable::count(long long n)
{
    return std::to_string(n);
}


std::string Foam::demProgressTable::hms(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0 || seconds > 1e15) return "-";
    const long long s = std::llround(seconds);
    char buf[64];
    std::snprintf
    (
        buf, sizeof(buf), "%lld:%02lld:%02lld", s/3600, (s/60) % 60, s % 60
    );
    return buf;
}


// ************************************************************************* //
