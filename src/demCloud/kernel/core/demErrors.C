/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demErrors.H"

#include <cstdio>

namespace
{
std::string makeParameterMessage
(
    const std::string& keyword,
    const std::string& value,
    const std::string& allowed,
    const std::string& context
)
{
    std::string m = "invalid value for keyword '" + keyword + "'";
    if (!context.empty())
    {
        m += " in " + context;
    }
    m += ": " + value + " (allowed: " + allowed + ")";
    return m;
}
} // namespace

std::string Foam::dem::toString(double x)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.6g", x);
    return buf;
}

Foam::dem::parameterError::parameterError
(
    const std::string& keyword,
    const std::string& value,
    const std::string& allowed,
    const std::string& context
)
:
    std::invalid_argument(makeParameterMessage(keyword, value, allowed, context)),
    keyword_(keyword),
    value_(value),
    allowed_(allowed)
{}

Foam::dem::parameterError::parameterError
(
    const std::string& keyword,
    double value,
    const std::string& allowed,
    const std::string& context
)
:
    parameterError(keyword, toString(value), allowed, context)
{}

Foam::dem::stabilityError::stabilityError
(
    const std::string& msg,
    const std::string& pair,
    double dtMax
)
:
    std::runtime_error(msg),
    pair_(pair),
    dtMax_(dtMax)
{}

Foam::dem::numericalError::numericalError
(
    const std::string& msg,
    std::uint64_t particle,
    long step
)
:
    std::runtime_error(msg),
    particle_(particle),
    step_(step)
{}
