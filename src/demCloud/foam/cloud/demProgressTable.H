/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demProgressTable

Description
    The progress table of the solver log (like LIGGGHTS' thermo output): one
    aligned row per write, cells right-aligned in fixed-width columns, the
    header before the first row and again every 'headerEvery' rows. Every
    line starts with a prefix (the cloud name and '|'), so that the table can
    be picked out of a busy solver log with grep.

    \verbatim
    demCloud |       Time      steps  particles   contacts  kinetic [J] ...
    demCloud |       0.05       2500        300        412   2.1035e-05 ...
    \endverbatim

    A column is one addColumn() before the first row and one cell in the same
    place of every row; the helpers format numbers at a few significant
    digits (sig), counts in full (count) and durations as h:mm:ss (hms).

SourceFiles
    demProgressTable.C
\*---------------------------------------------------------------------------*/

#ifndef demProgressTable_H
#define demProgressTable_H

#include "Ostream.H"

#include <string>
#include <vector>

namespace Foam
{

class demProgressTable
{
    // Private data

        std::string prefix_;
        label headerEvery_;
        std::vector<std::string> names_;
        std::vector<int> widths_;
        label nRows_ = 0;


public:

    //- Construct with the line prefix and the rows between headers
    explicit demProgressTable(const std::string& prefix, label headerEvery = 20);


    // Member functions

        //- Append a column (before the first row): header text and width;
        //  the width grows to fit the header
        void addColumn(const std::string& name, int width);

        //- The header line (without newline)
        std::string header() const;

        //- One row (without newline): the cells, in the order of the
        //  columns, right-aligned (a wider cell pushes the rest along)
        std::string row(const std::vector<std::string>& cells) const;

        //- Write a row to os, the header first when it is due
        void print(Ostream& os, const std::vector<std::string>& cells);

        label nColumns() const { return label(names_.size()); }
        label nRows() const { return nRows_; }


    // Cell formatting

        //- A number at 'digits' significant digits (%g); "-" if not finite
        static std::string sig(double v, int digits = 5);

        //- A count in full
        static std::string count(long long n);

        //- A duration as h:mm:ss (hours not limited); "-" if negative or
        //  not finite
        static std::string hms(double seconds);
};

} // End namespace Foam

#endif
