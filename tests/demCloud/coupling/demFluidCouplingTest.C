// The fluid-particle exchange conserves what it exchanges: the solid volume
// the cells receive is the particles' volume, and the momentum sink the fluid
// receives is the drag impulse the particles received over the fluid step,
// for the three void-fraction kernels; the
// drag laws have the Stokes limit; bad coupling input is refused.
#include "../foam/demFoamTestSupport.H"
#include "demFluidCoupling.H"
#include "demDragModel.H"
#include "mathematicalConstants.H"

#include <gtest/gtest.h>
#include <sstream>

using namespace Foam;

namespace
{

struct coupledBox
{
    std::unique_ptr<demTest::foamCase> c;
    std::unique_ptr<demCloud> cloud;
    std::unique_ptr<demFluidCoupling> coupling;
};

coupledBox makeCoupledBox(const std::string& couplingEntries)
{
    coupledBox b;
    b.c.reset(new demTest::foamCase("demBox"));
    EXPECT_EQ(b.c->run("blockMesh"), 0);
    EXPECT_EQ(b.c->run("demInsertParticles"), 0);
    const std::string add =
        "printf 'fluidDensity 1000;\\ncoupling { " + couplingEntries
      + " }\\n' >> constant/demCloudProperties";
    EXPECT_EQ(b.c->run(add), 0);
    b.cloud.reset(new demCloud(b.c->mesh()));
    b.coupling.reset(new demFluidCoupling(b.c->mesh(), *b.cloud));
    return b;
}

} // End anonymous namespace


TEST(demFluidCoupling, volumeAndMomentumAreConservedByBothKernels)
{
    for (const char* model : {"centre", "divided", "gaussian"})
    {
        coupledBox b = makeCoupledBox
        (
            std::string("mode twoWay; drag DiFelice; voidFraction ") + model
          + "; kernelRadius 0.02; alphacMin 0.05; rhoFluid 1000;"
        );
        const fvMesh& mesh = b.c->mesh();
        volVectorField U
        (
            IOobject("U", mesh.time().timeName(), mesh), mesh,
            dimensionedVector("zero", dimVelocity, Zero), "zeroGradient"
        );
        // a shear flow, so that every particle sees another velocity
        U.primitiveFieldRef() = vector(1, 0, 0)*mesh.C().component(1)/0.05;
        volScalarField p
        (
            IOobject("p", mesh.time().timeName(), mesh), mesh,
            dimensionedScalar("zero", sqr(dimVelocity), 0), "zeroGradient"
        );
        // a pressure gradient, so that the pressure-gradient force and its
        // reaction are exchanged too
        p.primitiveFieldRef() = 20*mesh.C().component(2);
        volScalarField nu
        (
            IOobject("nu", mesh.time().timeName(), mesh), mesh,
            dimensionedScalar("nu", sqr(dimLength)/dimTime, 1e-6), "zeroGradient"
        );
        volScalarField alphac
        (
            IOobject("alphac", mesh.time().timeName(), mesh), mesh,
            dimensionedScalar("one", dimless, 1), "zeroGradient"
        );
        // the forces from the fluid, the DEM over one fluid step, then the
        // exchange at the new positions
        b.coupling->initialise(U, p, nu, alphac);
        b.cloud->evolve();
        b.coupling->exchange(U, alphac);

        const scalar Vp = b.coupling->particleVolume();
        EXPECT_NEAR(b.coupling->cellSolidVolume(), Vp, 1e-12*Vp) << model;
        EXPECT_NEAR(gSum((1 - alphac.primitiveField())*mesh.V()), Vp, 1e-12*Vp) << model;

        const vector F = b.coupling->particleDragTotal();
        const vector S = b.coupling->fluidSinkTotal(U);
        EXPECT_GT(mag(F), 0) << model;
        EXPECT_LT(mag(F - S), 1e-10*mag(F)) << model << ": drag " << mag(F) << " sink " << mag(S);
    }
}


TEST(demFluidCoupling, fluidTorqueSeesHalfTheVorticity)
{
    // a simple shear u = (y/h, 0, 0): curl u = (0, 0, -1/h), so a particle
    // sees omegaFluid = -1/(2h) z and the Stokes rotational drag pi mu d^3
    coupledBox b = makeCoupledBox
    (
        "mode oneWay; drag SchillerNaumann; voidFraction centre; alphacMin 0.05;"
        " fluidTorque yes; rhoFluid 1000;"
    );
    const fvMesh& mesh = b.c->mesh();
    const scalar h = 0.05, nu0 = 1e-6;
    volVectorField U
    (
        IOobject("U", mesh.time().timeName(), mesh), mesh,
        dimensionedVector("zero", dimVelocity, Zero), "zeroGradient"
    );
    U.primitiveFieldRef() = vector(1, 0, 0)*mesh.C().component(1)/h;
    U.correctBoundaryConditions();
    volScalarField p
    (
        IOobject("p", mesh.time().timeName(), mesh), mesh,
        dimensionedScalar("zero", sqr(dimVelocity), 0), "zeroGradient"
    );
    volScalarField nu
    (
        IOobject("nu", mesh.time().timeName(), mesh), mesh,
        dimensionedScalar("nu", sqr(dimLength)/dimTime, nu0), "zeroGradient"
    );
    volScalarField alphac
    (
        IOobject("alphac", mesh.time().timeName(), mesh), mesh,
        dimensionedScalar("one", dimless, 1), "zeroGradient"
    );
    b.coupling->initialise(U, p, nu, alphac);
    const dem::demParticles& P = b.cloud->system().particles();
    ASSERT_GT(P.size(), 0u);
    label interior = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const scalar d = 2*P.radius[i];
        EXPECT_NEAR(P.rotDragCoeff[i], constant::mathematical::pi*1000*nu0*pow3(d), 1e-12*P.rotDragCoeff[i]);
        EXPECT_NEAR(P.omegaFluid[i][0], 0, 1e-9);
        EXPECT_NEAR(P.omegaFluid[i][1], 0, 1e-9);
        // boundary cells see a one-sided gradient; interior cells the exact one
        EXPECT_LE(std::abs(P.omegaFluid[i][2]), 1/(2*h)*(1 + 1e-9));
        if (std::abs(P.omegaFluid[i][2] + 1/(2*h)) < 1e-9/h) ++interior;
    }
    EXPECT_GT(interior, label(P.size())/4);
}


TEST(demFluidCoupling, dragLawsHaveTheStokesLimit)
{
    const scalar d = 1e-4, rho = 1000, nu = 1e-6;
    const scalar stokes = 3*constant::mathematical::pi*rho*nu*d;
    EXPECT_NEAR(demDragModel("SchillerNaumann").beta(d, 1, 1e-9, rho, nu), stokes, 1e-5*stokes);
    EXPECT_NEAR(demDragModel("Gidaspow").beta(d, 1 - 1e-9, 1e-9, rho, nu), stokes, 1e-5*stokes);
    // Di Felice's fit is not exact at Re -> 0: within its fit accuracy
    EXPECT_NEAR(demDragModel("DiFelice").beta(d, 1, 1e-7, rho, nu), stokes, 0.1*stokes);
    // Ergun in a dense bed: (150 (1-alpha)/alpha + 1.75 Re) mu V_p/d^2
    const scalar Vp = constant::mathematical::pi/6*pow3(d);
    const scalar ergun = (150*0.6/0.4 + 1.75*d*0.01/nu)*rho*nu*Vp/(d*d);
    EXPECT_NEAR(demDragModel("Gidaspow").beta(d, 0.4, 0.01, rho, nu), ergun, 1e-12*ergun);
}


TEST(demFluidCoupling, kernelRadiusOfACellKernelIsReportedUnused)
{
    // what the cloud and the coupling write to Info at start-up
    auto startUpLog = [](const std::string& voidFraction)
    {
        std::ostringstream os;
        std::streambuf* old = std::cout.rdbuf(os.rdbuf());
        {
            coupledBox b = makeCoupledBox
            (
                "mode twoWay; drag DiFelice; voidFraction " + voidFraction
              + "; kernelRadius 0.02; alphacMin 0.05; rhoFluid 1000;"
            );
        }
        std::cout.rdbuf(old);
        return os.str();
    };
    for (const char* model : {"centre", "divided"})
    {
        const std::string out = startUpLog(model);
        const std::string line = std::string("coupling: 'kernelRadius' is not used (voidFraction ")
            + model + ": only gaussian spreads a particle over a kernel radius)";
        EXPECT_NE(out.find(line), std::string::npos) << line << " missing in:\n" << out;
        EXPECT_NE(out.find("constant/demCloudProperties"), std::string::npos) << out;
    }
    const std::string out = startUpLog("gaussian");
    EXPECT_EQ(out.find("'kernelRadius' is not used"), std::string::npos) << out;
}


TEST(demFluidCoupling, badCouplingInputIsRefused)
{
    struct badCase { std::string entries, expect; };
    for (const badCase& b :
    {
        badCase{"mode sideWays; drag DiFelice; voidFraction centre; alphacMin 0.3; rhoFluid 1000;",
                "allowed: none oneWay twoWay"},
        badCase{"mode twoWay; drag Stokes; voidFraction centre; alphacMin 0.3; rhoFluid 1000;",
                "SchillerNaumann"},
        badCase{"mode twoWay; drag DiFelice; voidFraction smooth; alphacMin 0.3; rhoFluid 1000;",
                "divided"},
        badCase{"mode twoWay; drag DiFelice; voidFraction gaussian; alphacMin 0.3; rhoFluid 1000;",
                "kernelRadius"},
        badCase{"mode twoWay; drag DiFelice; voidFraction gaussian; kernelRadius -1; alphacMin 0.3; rhoFluid 1000;",
                "kernelRadius"},
        badCase{"mode twoWay; drag DiFelice; voidFraction centre; alphacMin 1.5; rhoFluid 1000;",
                "Keyword 'alphacMin' = 1.5 is out of range: allowed range (0, 1)"},
        badCase{"mode twoWay; drag DiFelice; voidFraction centre; alphacMin 0.3; rhoFluid 998;",
                "differs from coupling/rhoFluid"},
        // a misspelt optional keyword would silently take its default
        badCase{"mode twoWay; drag DiFelice; voidFraction centre; alphacMin 0.3; rhoFluid 1000;"
                " fluidTorqe yes;",
                "coupling: unknown keyword 'fluidTorqe' (did you mean 'fluidTorque'?); valid "
                "keywords: mode drag voidFraction kernelRadius alphacMin pressureGradientForce "
                "fluidTorque rhoFluid"},
    })
    {
        const std::string msg = demTest::fatalMessage([&] { makeCoupledBox(b.entries); });
        EXPECT_NE(msg.find(b.expect), std::string::npos) << b.entries << ": " << msg;
    }
}
