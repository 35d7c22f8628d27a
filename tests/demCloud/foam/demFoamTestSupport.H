// Shared helpers of the demCloud/foam tests: the demBox fixture with its mesh,
// and a check that a Foam::error names the expected keyword.
#ifndef demFoamTestSupport_H
#define demFoamTestSupport_H

#include "demTestCase.H"
#include "IOdictionary.H"
#include "IStringStream.H"

#include <gtest/gtest.h>
#include <functional>
#include <string>

namespace Foam
{
namespace demTest
{

//- The demBox fixture, meshed
inline std::unique_ptr<foamCase> meshedDemBox()
{
    std::unique_ptr<foamCase> c(new foamCase("demBox"));
    if (c->run("blockMesh") != 0)
    {
        ADD_FAILURE() << "blockMesh failed in " << c->dir();
    }
    return c;
}

//- The message of the Foam::error that f throws ("" if none is thrown)
inline std::string fatalMessage(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const Foam::error& err)
    {
        return err.message() + " [" + std::string(err.sourceFileName()) + "]"
            + (dynamic_cast<const Foam::IOerror*>(&err)
               ? " in " + dynamic_cast<const Foam::IOerror&>(err).ioFileName()
               : "");
    }
    return "";
}

inline dictionary dictFromString(const std::string& text)
{
    IStringStream is(text);
    return dictionary(is);
}

} // End namespace demTest
} // End namespace Foam

#endif
