/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The one GoogleTest main of all demFoam test binaries. OpenFOAM's fatal
    errors throw Foam::error instead of ending the process, so that a test
    can assert that bad input is refused with a clear message.
\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "error.H"
#include "IOstreams.H"

#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);

    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();

    // One argList for the whole process (its destructor ends the process
    // through UPstream::exit, so it is never destroyed). Cases are opened by
    // their path (demTestCase.H), not through -case.
    Foam::argList::noBanner();
    Foam::argList::noParallel();
    Foam::argList::noFunctionObjects();
    new Foam::argList(argc, argv);

    return RUN_ALL_TESTS();
}
