/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The shared test harness: a temporary copy of a read-only case under
    tests/cases, and the OpenFOAM objects (argList, Time, fvMesh) built on it.

    A test that needs a mesh writes:
    \code
        Foam::demTest::foamCase c("channel2D");   // copies tests/cases/channel2D
        c.run("blockMesh");                        // runs a utility in the copy
        const Foam::fvMesh& mesh = c.mesh();
    \endcode
    FatalError and FatalIOError throw Foam::error in tests (set in main), so
    bad-input tests use EXPECT_THROW(..., Foam::error).

SourceFiles
    demTestCase.C
    demTestMain.C
\*---------------------------------------------------------------------------*/

#ifndef demTestCase_H
#define demTestCase_H

#include "argList.H"
#include "Time.H"
#include "fvMesh.H"

#include <memory>
#include <string>

namespace Foam
{
namespace demTest
{

//- The project's top folder ($DEM_PROJECT_DIR, else from the binary's path)
std::string projectDir();

//- Path of a read-only fixture case: tests/cases/<name>
std::string fixtureCase(const std::string& name);

//- Run a shell command with 'cwd' as working folder; output to 'logFile'
//  (relative to cwd). Returns the exit status.
int runIn
(
    const std::string& cwd,
    const std::string& command,
    const std::string& logFile = "log.command"
);

//- A private, writable copy of a fixture case, removed at destruction
//  (kept when DEM_KEEP_TEST_CASES is set, for debugging).
class temporaryCase
{
    std::string dir_;

public:

    explicit temporaryCase(const std::string& fixtureName);
    ~temporaryCase();

    temporaryCase(const temporaryCase&) = delete;
    temporaryCase& operator=(const temporaryCase&) = delete;

    const std::string& dir() const { return dir_; }

    //- Run a command inside the case folder; log to log.<first word>
    int run(const std::string& command) const;
};


//- A temporary case plus lazily built Time and fvMesh (the process's one
//  argList is made by the harness main)
class foamCase
:
    public temporaryCase
{
    std::unique_ptr<Time> runTime_;
    std::unique_ptr<fvMesh> mesh_;

public:

    explicit foamCase(const std::string& fixtureName);
    ~foamCase();

    //- The run time of the case (built on first use)
    Time& runTime();

    //- The mesh of the case (its polyMesh must exist: run blockMesh first)
    fvMesh& mesh();
};

} // End namespace demTest
} // End namespace Foam

#endif
