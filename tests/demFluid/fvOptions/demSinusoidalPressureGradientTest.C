// demSinusoidalPressureGradient: the source it adds to the momentum equation
// is amplitude cos(2 pi f t + phase) along the direction in every cell, at the
// time being solved, in both addSup forms; bad input is refused by keyword.
#include "demTestCase.H"
#include "demSinusoidalPressureGradient.H"
#include "fvMatrices.H"
#include "volFields.H"
#include "IStringStream.H"
#include "mathematicalConstants.H"

#include <gtest/gtest.h>
#include <cmath>
#include <functional>

using namespace Foam;

namespace
{

dictionary optionDict(const std::string& entries)
{
    IStringStream is
    (
        "type demSinusoidalPressureGradient; selectionMode all; fields (U); "
        + entries
    );
    return dictionary(is);
}

volVectorField zeroU(const fvMesh& mesh)
{
    return volVectorField
    (
        IOobject("U", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector("zero", dimVelocity, Zero),
        "zeroGradient"
    );
}

//- The source per unit volume the option put into eqn (fvMatrix keeps -S V)
vector sourceInCell(const fvVectorMatrix& eqn, const label celli)
{
    return -eqn.source()[celli]/eqn.psi().mesh().V()[celli];
}

std::string errorOf(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const Foam::error& err)
    {
        return err.message();
    }
    return "";
}

} // End anonymous namespace


TEST(demSinusoidalPressureGradient, addsTheSinusoidAtTheTimeBeingSolved)
{
    demTest::foamCase c("planeChannel");
    ASSERT_EQ(c.run("blockMesh"), 0);
    const fvMesh& mesh = c.mesh();
    Time& runTime = const_cast<Time&>(mesh.time());

    const scalar G = 0.7, f = 2.5, phase = 0.3;
    fv::demSinusoidalPressureGradient drive
    (
        "drive", "demSinusoidalPressureGradient",
        optionDict("direction (0 2 0); amplitude 0.7; frequency 2.5; phase 0.3;"),
        mesh
    );
    volVectorField U(zeroU(mesh));
    volScalarField alpha
    (
        IOobject("alpha", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("half", dimless, 0.5),
        "zeroGradient"
    );

    for (const scalar t : {0.0, 0.05, 0.13, 0.4})
    {
        runTime.setTime(t, label(t*1000));
        const scalar expected = G*std::cos(constant::mathematical::twoPi*f*t + phase);
        EXPECT_NEAR(drive.gradient(t).y(), expected, 1e-14);
        EXPECT_EQ(drive.gradient(t).x(), 0);

        fvVectorMatrix eqn(U, dimVolume*dimVelocity/dimTime);
        drive.addSup(eqn, 0);
        // the weighted form adds the same, unweighted
        fvVectorMatrix eqnW(U, dimVolume*dimVelocity/dimTime);
        drive.addSup(alpha, eqnW, 0);
        forAll(mesh.V(), celli)
        {
            const vector s = sourceInCell(eqn, celli);
            EXPECT_NEAR(s.y(), expected, 1e-12) << "t = " << t << ", cell " << celli;
            EXPECT_NEAR(s.x(), 0, 1e-14);
            EXPECT_NEAR(s.z(), 0, 1e-14);
            EXPECT_NEAR(sourceInCell(eqnW, celli).y(), expected, 1e-12);
        }
    }
}


TEST(demSinusoidalPressureGradient, refusesBadInputByKeyword)
{
    demTest::foamCase c("planeChannel");
    ASSERT_EQ(c.run("blockMesh"), 0);
    const fvMesh& mesh = c.mesh();
    const auto make = [&](const std::string& entries)
    {
        fv::demSinusoidalPressureGradient("drive", "demSinusoidalPressureGradient",
            optionDict(entries), mesh);
    };
    EXPECT_NE(errorOf([&]{ make("direction (1 0 0); amplitude -1; frequency 1;"); })
        .find("Keyword 'amplitude' of drive = -1 is out of range"), std::string::npos);
    EXPECT_NE(errorOf([&]{ make("direction (1 0 0); amplitude 1; frequency 0;"); })
        .find("Keyword 'frequency' of drive = 0 is out of range"), std::string::npos);
    EXPECT_NE(errorOf([&]{ make("direction (0 0 0); amplitude 1; frequency 1;"); })
        .find("Keyword 'direction' of drive is a zero vector"), std::string::npos);
    EXPECT_EQ(errorOf([&]{ make("direction (1 0 0); amplitude 1; frequency 1;"); }), "");
}
