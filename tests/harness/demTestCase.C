/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demTestCase.H"

#include <cstdlib>
#include <stdexcept>
#include <unistd.h>

namespace
{

std::string shellQuote(const std::string& s)
{
    std::string q = "'";
    for (const char c : s)
    {
        if (c == '\'') q += "'\\''"; else q += c;
    }
    return q + "'";
}

} // End anonymous namespace


std::string Foam::demTest::projectDir()
{
    const char* env = std::getenv("DEM_PROJECT_DIR");
    if (!env || !*env)
    {
        throw std::runtime_error
        (
            "DEM_PROJECT_DIR is not set: source etc/bashrc before running tests"
        );
    }
    return env;
}


std::string Foam::demTest::fixtureCase(const std::string& name)
{
    return projectDir() + "/tests/cases/" + name;
}


int Foam::demTest::runIn
(
    const std::string& cwd,
    const std::string& command,
    const std::string& logFile
)
{
    const std::string cmd =
        "cd " + shellQuote(cwd) + " && ( " + command + " ) > "
      + shellQuote(logFile) + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}


Foam::demTest::temporaryCase::temporaryCase(const std::string& fixtureName)
{
    const std::string src = fixtureCase(fixtureName);
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern =
        std::string(tmp && *tmp ? tmp : "/tmp") + "/demTest-" + fixtureName
      + "-XXXXXX";
    if (!mkdtemp(&pattern[0]))
    {
        throw std::runtime_error("cannot create a temporary folder " + pattern);
    }
    dir_ = pattern;
    if (runIn("/", "cp -r " + shellQuote(src) + "/. " + shellQuote(dir_),
              "/dev/null") != 0)
    {
        throw std::runtime_error("cannot copy the fixture case " + src);
    }
}


Foam::demTest::temporaryCase::~temporaryCase()
{
    if (!std::getenv("DEM_KEEP_TEST_CASES") && !dir_.empty())
    {
        runIn("/", "rm -rf " + shellQuote(dir_), "/dev/null");
    }
}


int Foam::demTest::temporaryCase::run(const std::string& command) const
{
    const std::string first = command.substr(0, command.find(' '));
    const std::string name = first.substr(first.rfind('/') + 1);
    return runIn(dir_, command, "log." + name);
}


Foam::demTest::foamCase::foamCase(const std::string& fixtureName)
:
    temporaryCase(fixtureName)
{}


Foam::demTest::foamCase::~foamCase()
{
    mesh_.reset();
    runTime_.reset();
}


Foam::Time& Foam::demTest::foamCase::runTime()
{
    if (!runTime_)
    {
        const fileName caseDir(dir());
        runTime_.reset
        (
            new Time(Time::controlDictName, caseDir.path(), fileName(caseDir.name()))
        );
    }
    return *runTime_;
}


Foam::fvMesh& Foam::demTest::foamCase::mesh()
{
    if (!mesh_)
    {
        Time& t = runTime();
        mesh_.reset
        (
            new fvMesh
            (
                IOobject
                (
                    fvMesh::defaultRegion,
                    t.timeName(),
                    t,
                    IOobject::MUST_READ
                )
            )
        );
    }
    return *mesh_;
}
