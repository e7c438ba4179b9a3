// Inputs a user can get wrong through the Simbody element, each reproduced: a clear exception
// naming the cause where the mistake is made, or, where Simbody's integrators hide exceptions
// (they report only "Unable to advance time"), a message on stderr naming the beam, the time
// and the cause. Also the validity monitor, which must speak without a Report-stage realize.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <limits>
#include <string>

#include "SimbodyTestSupport.h"
#include "flexbeam/FlexibleBeam.h"
#include "flexbeam/StaticEquilibrium.h"

namespace flexbeam {
namespace {

using namespace SimTK;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

/** The exception `call` throws (std::invalid_argument expected), or "" if none. */
template <class Call>
std::string invalidArgumentMessage(Call call) {
    try {
        call();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/** A planar 1 m cantilever clamped to Ground. */
struct Cantilever : test::BeamTestSystem {
    Cantilever() : model(1.0, test::softSection(1), planar()), beam(beams, matter.updGround(), Transform(), model) {}
    static ReductionOptions planar() {
        ReductionOptions r = ReductionOptions::paper();
        r.normalModes = 2, r.variant = BeamVariant::Planar;
        return r;
    }
    ReducedBeam model;
    FlexibleBeam beam;
};

TEST(InputValidation, ScaleMistakesNameTheProperty) {
    // E = 1e-300 Pa: the stiffnesses underflow; it used to be blamed on normalModes.
    BeamSection tiny = BeamSection::rectangle(7e10, 2.6e10, 2700, 0.04, 0.008);
    tiny.axialStiffness *= 1e-310 / 7e10;
    const std::string axial = invalidArgumentMessage([&] { ReducedBeam(1.0, tiny, {}); });
    EXPECT_TRUE(contains(axial, "axialStiffness")) << axial;
    for (double length : {1e-300, 1e300}) {
        const std::string message = invalidArgumentMessage(
            [&] { ReducedBeam(length, test::softSection(1), {}); });
        EXPECT_TRUE(contains(message, "length")) << message;
    }
    // Each value in range, jointly beyond double precision: the message says so.
    BeamSection section = test::softSection(1);
    section.bendingStiffness2 = section.bendingStiffness3 = 1e90;
    const std::string joint = invalidArgumentMessage([&] { ReducedBeam(1e-40, section, {}); });
    EXPECT_TRUE(contains(joint, "units")) << joint;
    EXPECT_FALSE(contains(joint, "normalModes")) << joint;
}

TEST(InputValidation, UnboundedSizesAreRefusedBeforeAllocating) {
    for (int elements : {100000, std::numeric_limits<int>::max()}) {
        ReductionOptions options = ReductionOptions::paper();
        options.elements = elements;
        const std::string message = invalidArgumentMessage(
            [&] { ReducedBeam(1.0, test::softSection(1), options); });
        EXPECT_TRUE(contains(message, "elements")) << message;
    }
    const BeamDefinition beam = BeamDefinition::uniform(1.0, test::softSection(1));
    const std::string pieces = invalidArgumentMessage([&] { beam.splitIntoEqualPieces(100000000); });
    EXPECT_TRUE(contains(pieces, "count")) << pieces;
}

TEST(InputValidation, MassFractionJustAboveOneIsPrintedAsItIs) {
    test::BeamTestSystem t;
    const ReducedBeam model(1.0, test::softSection(1), Cantilever::planar());
    FlexibleBeamOptions options;
    options.bodyMassFraction = 1.0000001;
    const std::string message = invalidArgumentMessage(
        [&] { FlexibleBeam(t.beams, t.matter.updGround(), Transform(), model, options); });
    EXPECT_TRUE(contains(message, "1.0000001")) << message;
}

TEST(InputValidation, NonFiniteInputsAreRefusedWhereTheyAreGiven) {
    Cantilever c;
    State state = c.system.realizeTopology();
    c.system.realizeModel(state);
    const int n = c.model.getNumCoordinates();
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    q(1) = kNaN;
    EXPECT_TRUE(contains(invalidArgumentMessage([&] {
        c.beam.setElasticState(state, q, Eigen::VectorXd::Zero(n));
    }), "finite"));
    EXPECT_TRUE(contains(invalidArgumentMessage([&] {
        c.beam.setUniformLoad(Vec3(0, kNaN, 0));
    }), "finite"));
    EXPECT_TRUE(contains(invalidArgumentMessage([&] {
        c.beam.setDistributedLoad([](double, double) { return Vec3(0, kNaN, 0); });
    }), "setDistributedLoad"));
    EXPECT_TRUE(contains(invalidArgumentMessage([&] {
        c.model.calcUniformLoadForces(Eigen::VectorXd::Zero(n), Eigen::Vector3d(0, kNaN, 0));
    }), "finite"));
    EXPECT_TRUE(contains(invalidArgumentMessage([&] {
        c.model.calcDistributedLoadForces(Eigen::VectorXd::Zero(n),
                                          [](double x) { return Eigen::Vector3d(0, x > 0.5 ? kNaN : 1, 0); });
    }), "x = "));

    // Statics: a NaN dead force, a NaN moment, meaningless options.
    const std::vector<DeadForce> nanForce = {{c.beam.getTipBody(), Vec3(0), Vec3(0, kNaN, 0)}};
    EXPECT_TRUE(contains(invalidArgumentMessage([&] {
        solveStaticEquilibrium(c.beams, state, nanForce);
    }), "DeadForce"));
    const std::vector<CoordinateMoment> nanMoment = {{c.beam.getTipBody(), 0, kNaN}};
    EXPECT_TRUE(contains(invalidArgumentMessage([&] {
        solveStaticEquilibrium(c.beams, state, {}, nanMoment);
    }), "CoordinateMoment"));
    StaticEquilibriumOptions bad;
    bad.forceTolerance = 0;
    EXPECT_TRUE(contains(invalidArgumentMessage([&] {
        solveStaticEquilibrium(c.beams, state, {}, {}, bad);
    }), "forceTolerance"));
    bad = StaticEquilibriumOptions();
    bad.maxIterations = 0;
    EXPECT_TRUE(contains(invalidArgumentMessage([&] {
        solveStaticEquilibrium(c.beams, state, {}, {}, bad);
    }), "maxIterations"));
}

TEST(InputValidation, ALoadThatTurnsNaNDuringARunIsNamedOnStderr) {
    Cantilever c;
    c.beam.setDistributedLoad([](double, double t) { return Vec3(0, t > 0.02 ? kNaN : 1.0, 0); });
    State state = c.system.realizeTopology();
    RungeKuttaMersonIntegrator integrator(c.system);
    integrator.initialize(state);
    testing::internal::CaptureStderr();
    EXPECT_THROW(test::advanceTo(integrator, 0.05), std::exception);
    const std::string said = testing::internal::GetCapturedStderr();
    EXPECT_TRUE(contains(said, "could not be evaluated")) << said;
    EXPECT_TRUE(contains(said, "FlexibleBeam on frame body")) << said;
    EXPECT_TRUE(contains(said, "non-finite force per length")) << said;
}

TEST(InputValidation, ValidityMonitorWarnsOnceWithoutAReportStage) {
    // A tip load that bends the cantilever far past 0.3 rad; stepTo() alone, no Report stage.
    Cantilever c;
    Force::ConstantForce(c.forces, c.beam.updTipBody(), Vec3(0), Vec3(0, 100, 0));
    State state = c.system.realizeTopology();
    RungeKuttaMersonIntegrator integrator(c.system);
    integrator.setAccuracy(1e-6);
    integrator.initialize(state);
    testing::internal::CaptureStderr();
    double rotation = 0;
    for (int i = 1; i <= 10 && rotation < 0.6; ++i) {
        test::advanceTo(integrator, 0.01 * i);
        rotation = c.beam.calcTipRotation(integrator.getState());
    }
    const std::string said = testing::internal::GetCapturedStderr();
    ASSERT_GT(rotation, 0.6);
    EXPECT_TRUE(contains(said, "FlexBeam warning: FlexibleBeam on frame body")) << said;
    EXPECT_TRUE(contains(said, "rotated")) << said;
    EXPECT_TRUE(contains(said, "from t = ")) << said;
    EXPECT_EQ(said.find("FlexBeam warning"), said.rfind("FlexBeam warning")) << "said twice: " << said;
}

TEST(InputValidation, StaticsSaysConvergedForOrdinaryLoadsInsideTheRange) {
    // The reproduction of the report: a 1 m cantilever, EI = 1575 N m^2, tip loads 200-900 N,
    // default options. The answers were right (residuals 1e-9 to 2e-8) but converged = false.
    // Each is also checked against the linear cantilever PL^3/3EI where the load is small.
    BeamSection section;
    section.axialStiffness = 1.0e8, section.torsionalStiffness = 1.0e3;
    section.bendingStiffness2 = section.bendingStiffness3 = 1575;
    section.massPerLength = 2.7, section.rotaryInertia2 = section.rotaryInertia3 = 1e-4;
    for (double load : {200.0, 400.0, 600.0, 900.0}) {
        test::BeamTestSystem t;
        ReductionOptions defaults;  // the defaults for a beam whose tip carries the load
        defaults.tip = TipAttachment::Body;
        const ReducedBeam model(1.0, section, defaults);
        FlexibleBeam beam(t.beams, t.matter.updGround(), Transform(), model);
        State state = t.system.realizeTopology();
        t.system.realizeModel(state);
        const StaticEquilibriumResult r = solveStaticEquilibrium(
            t.beams, state, {{beam.getTipBody(), Vec3(0), Vec3(0, -load, 0)}});
        ASSERT_TRUE(beam.isWithinValidityRange(state)) << load;
        EXPECT_TRUE(r.converged) << load << " N: residual " << r.residual << " after " << r.iterations;
        t.system.realize(state, Stage::Position);
        const double deflection = -beam.getTipBody().getBodyOriginLocation(state)[1];
        const double linear = load / (3 * 1575.0);
        EXPECT_NEAR(deflection / linear, 1, 0.02 * (load / 200) * (load / 200)) << load;
    }
}

}  // namespace
}  // namespace flexbeam
