/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demGraphicsFrame

Description
    One processor's piece of a graphics frame: the particles (position, d,
    species, U, omega, ids) and optionally a slice of the liquid (cell
    centres, U, liquid fraction), in plain arrays so that a background
    thread can write it without touching OpenFOAM's (not thread-safe) I/O.

    File layout (demGraphicProcess reads it; native little-endian, no
    padding), all arrays by column:
    \verbatim
        char[8]   "DEMFRM01"
        int32     rank, nRanks
        int64     index, step
        float64   time
        int64     nParticles (this piece), nGlobal (all ranks, this step)
        int64     nSlice
        float64   position[3n], d[n], U[3n], omega[3n]
        int32     speciesId[n], origProcId[n], origId[n]
        float64   sliceCentre[3m], sliceU[3m], sliceAlpha[m]
    \endverbatim

    writeDemGraphicsFrame writes '.<name>.tmp' and renames it to <name>,
    so a reader never sees half a frame.

SourceFiles
    demGraphicsFrame.C
\*---------------------------------------------------------------------------*/

#ifndef demGraphicsFrame_H
#define demGraphicsFrame_H

#include <cstdint>
#include <string>
#include <vector>

namespace Foam
{

struct demGraphicsFrame
{
    std::int32_t rank = 0;
    std::int32_t nRanks = 1;
    std::int64_t index = 0;
    std::int64_t step = 0;
    double time = 0;
    std::int64_t nGlobal = 0;

    std::vector<double> position;   // 3 per particle
    std::vector<double> d;
    std::vector<double> U;          // 3 per particle
    std::vector<double> omega;      // 3 per particle
    std::vector<std::int32_t> speciesId;
    std::vector<std::int32_t> origProcId;
    std::vector<std::int32_t> origId;

    std::vector<double> sliceCentre;    // 3 per cell
    std::vector<double> sliceU;         // 3 per cell
    std::vector<double> sliceAlpha;

    std::int64_t nParticles() const { return std::int64_t(d.size()); }
    std::int64_t nSlice() const { return std::int64_t(sliceAlpha.size()); }

    //- Empty the arrays, keeping their capacity (the buffers are reused)
    void clear();
};


//- The file name of a piece: frame_<index, 8 digits>.p<rank>.bin
std::string demGraphicsFrameName(std::int64_t index, std::int32_t rank);

//- Write the piece atomically into folder 'dir'; false on an I/O error.
//  Thread-safe (standard library only).
bool writeDemGraphicsFrame(const std::string& dir, const demGraphicsFrame& f);

//- Read a piece written by writeDemGraphicsFrame; false if the file is
//  missing or not a frame
bool readDemGraphicsFrame(const std::string& file, demGraphicsFrame& f);

//- Write 'text' to dir/name atomically (temporary file, then rename)
bool writeFileAtomically
(
    const std::string& dir,
    const std::string& name,
    const std::string& text
);

} // End namespace Foam

#endif
