// The option's dictionary of our pressure-gradient drives is checked as
// strictly as its coefficients: a keyword that OpenFOAM v1912's fv::option
// and cellSetOption do not read on that level (a misspelt 'active', a
// misspelt <type>Coeffs, a keyword on the wrong level) is refused with the
// file, the valid keywords and the closest one, at the start and on read().
#include "../../demCloud/foam/demFoamTestSupport.H"
#include "demSinusoidalPressureGradient.H"
#include "demOscillatingPressureGradient.H"
#include "IFstream.H"
#include "OFstream.H"

using namespace Foam;

namespace
{

const std::string sinusoidal = "demSinusoidalPressureGradient";
const std::string sinCoeffs = "selectionMode all; fields (U); direction (1 0 0); amplitude 0.7;"
    " frequency 2.5;";

//- The 'drive' entry of system/fvOptions written with body (as
//  fv::options reads it: the dictionary named after the file)
dictionary driveDict(const demTest::foamCase& c, const std::string& body)
{
    const fileName file(c.dir() + "/system/fvOptions");
    {
        OFstream os(file);
        os  << "FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }\n"
            << "drive\n{\n" << body.c_str() << "\n}\n";
    }
    IFstream is(file);
    const dictionary top(is);
    return top.subDict("drive");
}

std::string sinusoidalError(const demTest::foamCase& c, const fvMesh& mesh, const std::string& body)
{
    const dictionary d = driveDict(c, body);
    return demTest::fatalMessage
    (
        [&] { fv::demSinusoidalPressureGradient("drive", sinusoidal, d, mesh); }
    );
}

} // End anonymous namespace


TEST(demUniformPressureGradient, optionDictionaryKeywordsAreChecked)
{
    demTest::foamCase c("planeChannel");
    ASSERT_EQ(c.run("blockMesh"), 0);
    const fvMesh& mesh = c.mesh();
    const std::string type = "type " + sinusoidal + "; ";
    const std::string coeffs = sinusoidal + "Coeffs { " + sinCoeffs + " }";
    struct badCase { std::string body, expect; };
    for (const badCase& b :
    {
        // beside the coefficients on one level
        badCase{type + "activ no; " + sinCoeffs,
                "fvOption drive: unknown keyword 'activ' (did you mean 'active'?); valid keywords: "
                "type libs active log demSinusoidalPressureGradientCoeffs selectionMode"},
        badCase{type + sinCoeffs + " demSinusoidalPressureGradientCoef { phase 1; }",
                "unknown keyword 'demSinusoidalPressureGradientCoef' (did you mean "
                "'demSinusoidalPressureGradientCoeffs'?)"},
        // v1912 reads no 'name': the option's name is its keyword
        badCase{type + "name drive; " + sinCoeffs, "fvOption drive: unknown keyword 'name'"},
        // with <type>Coeffs: the option's level takes fv::option's keywords only
        badCase{type + "activ no; " + coeffs,
                "fvOption drive: unknown keyword 'activ' (did you mean 'active'?); valid keywords: "
                "type libs active log demSinusoidalPressureGradientCoeffs"},
        badCase{type + "logg no; " + coeffs, "unknown keyword 'logg' (did you mean 'log'?)"},
        badCase{type + "timeStart 1; duration 2; " + coeffs,
                "fvOption drive: keyword 'timeStart' is not read here: with "
                "'demSinusoidalPressureGradientCoeffs' given, it is read from there"},
        badCase{type + sinusoidal + "Coeffs { active no; " + sinCoeffs + " }",
                "keyword 'active' is not read in 'demSinusoidalPressureGradientCoeffs': it belongs "
                "to the option's dictionary"},
        badCase{type + sinusoidal + "Coeffs { " + sinCoeffs + " phse 1; }",
                "fvOption drive demSinusoidalPressureGradientCoeffs: unknown keyword 'phse' (did "
                "you mean 'phase'?)"},
        badCase{type + sinCoeffs + " " + sinusoidal + "Coeffs 1;",
                "keyword 'demSinusoidalPressureGradientCoeffs' must be a sub-dictionary"},
    })
    {
        const std::string msg = sinusoidalError(c, mesh, b.body);
        EXPECT_NE(msg.find(b.expect), std::string::npos) << b.body << ": " << msg;
        EXPECT_NE(msg.find("system/fvOptions"), std::string::npos) << b.body << ": " << msg;
    }

    // both forms are taken, with all the keywords v1912 reads on each level
    for (const std::string& body :
    {
        type + "active yes; log yes; timeStart 0; duration 10; " + sinCoeffs + " phase 0.3;",
        type + "active yes; log yes; libs (\"libdemFluid.so\"); " + sinusoidal
            + "Coeffs { " + sinCoeffs + " phase 0.3; timeStart 0; duration 10; }",
    })
    {
        EXPECT_EQ(sinusoidalError(c, mesh, body), "") << body;
        const dictionary d = driveDict(c, body);
        fv::demSinusoidalPressureGradient drive("drive", sinusoidal, d, mesh);
        EXPECT_NEAR(drive.gradient(0).x(), 0.7*std::cos(0.3), 1e-14) << body;
    }
}


TEST(demUniformPressureGradient, readChecksTheChangedDictionary)
{
    demTest::foamCase c("planeChannel");
    ASSERT_EQ(c.run("blockMesh"), 0);
    const fvMesh& mesh = c.mesh();
    const std::string type = "type " + sinusoidal + "; ";
    fv::demSinusoidalPressureGradient drive
    (
        "drive", sinusoidal, driveDict(c, type + sinCoeffs), mesh
    );
    // fvOptions edited while the run goes (MUST_READ_IF_MODIFIED)
    const dictionary changed =
        driveDict(c, type + "activ no; " + sinusoidal + "Coeffs { " + sinCoeffs + " }");
    const std::string msg = demTest::fatalMessage([&] { drive.read(changed); });
    EXPECT_NE(msg.find("unknown keyword 'activ' (did you mean 'active'?)"), std::string::npos)
        << msg;
    // a good change is taken
    EXPECT_TRUE(drive.read(driveDict(c, type + "active yes; selectionMode all; fields (U);"
        " direction (1 0 0); amplitude 0.5; frequency 2.5;")));
    EXPECT_NEAR(drive.gradient(0).x(), 0.5, 1e-14);
}


TEST(demUniformPressureGradient, oscillatingOptionDictionaryIsChecked)
{
    demTest::foamCase c("planeChannel");
    ASSERT_EQ(c.run("blockMesh"), 0);
    const fvMesh& mesh = c.mesh();
    const std::string oscillating = "demOscillatingPressureGradient";
    const std::string coeffs = "selectionMode all; fields (U); direction (1 0 0); gradient 1;"
        " probeLocation (0.5 0.525 0.05); switchVelocity 0.8;";
    auto error = [&](const std::string& body)
    {
        const dictionary d = driveDict(c, body);
        return demTest::fatalMessage
        (
            [&] { fv::demOscillatingPressureGradient("drive", oscillating, d, mesh); }
        );
    };
    std::string msg = error
    (
        "type " + oscillating + "; activ no; " + oscillating + "Coeffs { " + coeffs + " }"
    );
    EXPECT_NE(msg.find("fvOption drive: unknown keyword 'activ' (did you mean 'active'?)"),
        std::string::npos) << msg;
    msg = error
    (
        "type " + oscillating + "; " + coeffs + " " + oscillating + "Coef { initialSign -1; }"
    );
    EXPECT_NE(msg.find("unknown keyword 'demOscillatingPressureGradientCoef' (did you mean "
        "'demOscillatingPressureGradientCoeffs'?)"), std::string::npos) << msg;
    EXPECT_EQ(error("type " + oscillating + "; " + oscillating + "Coeffs { " + coeffs + " }"), "");
}
