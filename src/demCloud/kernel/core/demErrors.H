/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Exceptions thrown by the DEM kernel. The OpenFOAM layer catches them and
    turns them into FatalIOError (naming the dictionary) or FatalError.

    parameterError  impossible input: keyword, value and allowed range
    stabilityError  time step too large for the contact resolution
    numericalError  NaN/Inf or run-away motion detected during a step
\*---------------------------------------------------------------------------*/
#ifndef demErrors_H
#define demErrors_H

#include <stdexcept>
#include <string>
#include <cstdint>

namespace Foam
{
namespace dem
{

class parameterError : public std::invalid_argument
{
    std::string keyword_;
    std::string value_;
    std::string allowed_;

public:
    //- context: where the keyword lives (e.g. "species glass"), may be empty
    parameterError
    (
        const std::string& keyword,
        const std::string& value,
        const std::string& allowed,
        const std::string& context = ""
    );

    //- Convenience for numeric values
    parameterError
    (
        const std::string& keyword,
        double value,
        const std::string& allowed,
        const std::string& context = ""
    );

    const std::string& keyword() const { return keyword_; }
    const std::string& value() const { return value_; }
    const std::string& allowed() const { return allowed_; }
};

class stabilityError : public std::runtime_error
{
    std::string pair_;
    double dtMax_;

public:
    stabilityError(const std::string& msg, const std::string& pair, double dtMax);
    const std::string& pair() const { return pair_; }
    double dtMax() const { return dtMax_; }
};

class numericalError : public std::runtime_error
{
    std::uint64_t particle_;
    long step_;

public:
    numericalError(const std::string& msg, std::uint64_t particle, long step);
    std::uint64_t particle() const { return particle_; }
    long step() const { return step_; }
};

//- Shortest round-trip representation of a double for messages
std::string toString(double x);

} // namespace dem
} // namespace Foam

#endif
