/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Dictionaries for the bfcMesh tests: the tutorials' bfcMeshDicts with
    their resolution parameters replaced, and small boxes for bad input.
\*---------------------------------------------------------------------------*/

#ifndef bfcTestDicts_H
#define bfcTestDicts_H

#include "dictionary.H"
#include "IStringStream.H"
#include "demTestCase.H"

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace bfcTest
{

inline std::string readText(const std::string& path)
{
    std::ifstream is(path);
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

//- The bfcMeshDict of tutorials/meshes/<name>
inline std::string tutorialDict(const std::string& name)
{
    return readText
    (
        Foam::demTest::projectDir() + "/tutorials/meshes/" + name
      + "/system/bfcMeshDict"
    );
}

//- Replace the top-level entry 'key value;' (a line starting with key)
inline std::string setEntry
(
    const std::string& text,
    const std::string& key,
    const std::string& value
)
{
    const std::regex re("(^|\n)" + key + "[ \t]+[^;\n]*;");
    return std::regex_replace
    (
        text, re, "$1" + key + " " + value + ";",
        std::regex_constants::format_first_only
    );
}

inline Foam::dictionary toDict(const std::string& text)
{
    Foam::IStringStream is(text);
    return Foam::dictionary(is);
}

//- The O-grid drum with n cells per square side, nr radial, nz axial
inline std::string oGrid(int n, int nr, int nz)
{
    std::string t = tutorialDict("drumOGrid");
    t = setEntry(t, "n", std::to_string(n));
    t = setEntry(t, "nr", std::to_string(nr));
    t = setEntry(t, "nz", std::to_string(nz));
    return t;
}

//- Two unit boxes side by side in x, sharing the face (1 2 6 5)
//  (vertices 0..11); 'blocks' and 'extra' may be replaced by the caller
inline std::string twoBoxes
(
    const std::string& blocks =
        "left  { vertices (0 1 2 3 6 7 8 9); cells (4 4 4); }\n"
        "right { vertices (1 4 5 2 7 10 11 8); cells (4 4 4); }\n",
    const std::string& patches =
        "walls { type wall; faces ((0 6 9 3) (4 5 11 10) (0 1 7 6) (1 4 10 7)"
        " (3 9 8 2) (2 8 11 5) (0 3 2 1) (1 2 5 4) (6 7 8 9) (7 10 11 8)); }\n",
    const std::string& extra = ""
)
{
    return
        "vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (2 0 0) (2 1 0)"
        " (0 0 1) (1 0 1) (1 1 1) (0 1 1) (2 0 1) (2 1 1));\n"
        "blocks {\n" + blocks + "}\n"
        "patches {\n" + patches + "}\n" + extra;
}

} // End namespace bfcTest

#endif
