// Regression tests of the public-API defects of issue #29 (items 7, 8, 9, 10, 11): each fails on
// the code before its fix.

#include <gtest/gtest.h>

#include <array>

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "SimbodyTestSupport.h"
#include "flexbeam/FlexibleBeamSeries.h"
#include "flexbeam/Linearization.h"
#include "flexbeam/SpinUpMotion.h"

namespace flexbeam {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

/** Expects `call` to throw std::invalid_argument whose message contains `needle`. */
template <class Call>
void expectInvalidArgumentNaming(const Call& call, const std::string& needle) {
    try {
        call();
        ADD_FAILURE() << "no exception; expected one naming " << needle;
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

// Item 7: evaluate(NaN) gave angle NaN but rate Omega (the t >= T branch), and an invalid law
// evaluated to NaN or inf without a word.
TEST(SpinUpLawDefects, EvaluateRefusesANaNTime) {
    const SpinUpLaw law{10.0, 2.0};
    double angle, rate, acceleration;
    for (double t : {kNaN, kInf})
        expectInvalidArgumentNaming([&] { law.evaluate(t, angle, rate, acceleration); }, "time t");
}

TEST(SpinUpLawDefects, EvaluateRefusesAnInvalidLawNamingTheField) {
    double angle, rate, acceleration;
    expectInvalidArgumentNaming(
        [&] { SpinUpLaw{kNaN, 1.0}.evaluate(0.5, angle, rate, acceleration); }, "finalRate");
    expectInvalidArgumentNaming(
        [&] { SpinUpLaw{kInf, 1.0}.evaluate(2.0, angle, rate, acceleration); }, "finalRate");
    expectInvalidArgumentNaming(
        [&] { SpinUpLaw{1.0, 0.0}.evaluate(0.5, angle, rate, acceleration); }, "spinUpTime");
    expectInvalidArgumentNaming(
        [&] { SpinUpLaw{1.0, kNaN}.evaluate(0.5, angle, rate, acceleration); }, "spinUpTime");
    expectInvalidArgumentNaming(
        [&] { SpinUpLaw{1.0, -1.0}.evaluate(0.5, angle, rate, acceleration); }, "spinUpTime");
}

TEST(SpinUpLawDefects, ValidLawStillEvaluatesAtRestAndAfterTheSpinUp) {
    const SpinUpLaw law{10.0, 2.0};
    double angle, rate, acceleration;
    law.evaluate(-kInf, angle, rate, acceleration);  // before t = 0 the hub is at rest
    EXPECT_EQ(angle, 0.0);
    EXPECT_EQ(rate, 0.0);
    law.evaluate(3.0, angle, rate, acceleration);
    EXPECT_DOUBLE_EQ(angle, 10.0 * (3.0 - 1.0));
    EXPECT_EQ(rate, 10.0);
}

// Item 10: an empty handle reached Simbody's assertion (an abort) in isInstanceOf.
TEST(SpinUpMotionDefects, PrescribeSpinUpRefusesAnEmptyHandle) {
    SimTK::MobilizedBody::Pin empty;
    expectInvalidArgumentNaming([&] { prescribeSpinUp(empty, SpinUpLaw{10.0, 2.0}); },
                                "mobilizer");
    SimTK::MobilizedBody::Slider emptySlider;
    expectInvalidArgumentNaming([&] { prescribeSpinUp(emptySlider, SpinUpLaw{10.0, 2.0}); },
                                "mobilizer");
}

// A pretwisted, tapered blade (tests/test_blade_sections.cpp's): twist 0 -> 70 deg, EI2 1 -> 0.4,
// EI3 6 -> 2.5, rho A 1 -> 0.6 over L = 1 (unit-free numbers): the twist couples flap and lag.
BeamSection pretwistedTaperedAt(double t) {  // t = x / L
    BeamSection s;
    s.axialStiffness = 1e5, s.torsionalStiffness = 1.0;
    s.bendingStiffness2 = 1 - 0.6 * t, s.bendingStiffness3 = 6 - 3.5 * t;
    s.massPerLength = 1 - 0.4 * t;
    s.rotaryInertia2 = s.rotaryInertia3 = 1e-4;
    s.twist = 70 * SimTK::Pi / 180 * t;
    return s;
}

struct LabelledModes {
    std::vector<double> frequencies;
    std::vector<ModeFamily> families;
};

/** The blade's reduction: Craig-Bampton, 8 elements, inextensible, `perFamily` modes of each
family (axial, b2, b3, torsion). */
ReductionOptions bladeReduction(const std::array<int, 4>& perFamily) {
    ReductionOptions reduction = ReductionOptions::paper(BeamVariant::Spatial);
    reduction.elements = 8;
    reduction.axial = AxialModel::Inextensible;
    reduction.modeSelection = ModeSelection::PerFamily;
    reduction.normalModes = ReductionOptions::kAutomatic;  // PerFamily reads its counts
    reduction.modesPerFamily = perFamily;
    return reduction;
}

/** The vibration modes of that blade split into `beams` in series (4 + 4 bending, 2 torsion
modes each), clamped on a hub spinning steadily at 6 rad/s, and each mode's label. */
LabelledModes labelBladeModes(int beams) {
    using namespace SimTK;
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    FlexibleBeamSubsystem subsystem(system);
    const ReductionOptions reduction = bladeReduction({0, 4, 4, 2});
    MobilizedBody::Pin hub(matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(20, Vec3(0), Inertia(2))), Transform());
    Motion::Steady(hub, 6.0);
    const BeamDefinition blade = BeamDefinition::fromStations(
        {{0.0, pretwistedTaperedAt(0)}, {1.0, pretwistedTaperedAt(1)}});
    const FlexibleBeamSeries series(subsystem, hub, Transform(Vec3(0.4, 0, 0)), blade, beams,
                                    reduction);
    State state = system.realizeTopology();
    EXPECT_TRUE(solveSteadyState(subsystem, state).converged);
    const SystemLinearization linear(subsystem, state);
    LabelledModes labelled;
    const std::vector<SystemMode> modes = linear.getVibrationModes();
    for (const SystemMode& mode : modes) labelled.frequencies.push_back(mode.frequency);
    labelled.families = series.classifyModes(linear, modes);
    return labelled;
}

// Item 8: each beam counted only its deflection from its own root frame, leaving out the motion
// the inner beams carry the outer ones through: the blade's second lag mode (47.6 rad/s) was lag
// with 1 and 2 beams and flap with 4. A mode converges with beams in series, and so must its
// label. Compared: the modes below 300 rad/s at least 10 % from their neighbours (a close pair
// mixes, and nearest-frequency matching could swap it), matched within 1 %.
TEST(SeriesModeFamilyDefects, ALabelDoesNotDependOnTheNumberOfBeams) {
    const LabelledModes one = labelBladeModes(1);
    const std::vector<double>& f = one.frequencies;
    for (int beams : {2, 4}) {
        const LabelledModes many = labelBladeModes(beams);
        int compared = 0;
        for (std::size_t m = 0; m < f.size() && f[m] < 300; ++m) {
            if ((m > 0 && f[m] < 1.1 * f[m - 1]) || (m + 1 < f.size() && f[m + 1] < 1.1 * f[m]))
                continue;
            std::size_t nearest = 0;
            for (std::size_t n = 1; n < many.frequencies.size(); ++n)
                if (std::abs(many.frequencies[n] - f[m]) <
                    std::abs(many.frequencies[nearest] - f[m]))
                    nearest = n;
            ASSERT_NEAR(many.frequencies[nearest] / f[m], 1, 0.01) << f[m] << " rad/s";
            ++compared;
            EXPECT_EQ(int(many.families[nearest]), int(one.families[m]))
                << "the " << f[m] << " rad/s mode with " << beams << " beams ("
                << many.frequencies[nearest] << " rad/s); ModeFamily: 1 lag, 2 flap, 3 torsion";
        }
        EXPECT_GE(compared, 5) << beams << " beams";
    }
}

/** A spatial cantilever (2 modes) with a tip body on a hub, whose state can be put far out of
range: the tip mobilizer (a Bushing: X-Y-Z angles, translation) at a pose, 1.3 rad and 1 m off
on a 1 m beam, that cannot be mapped back to boundary coordinates, as the trial state of issue
#29's 4-beam blade could not (2.3 rad, hundreds of beam lengths). */
struct OutOfRangeBeam : test::BeamTestSystem {
    OutOfRangeBeam() : model(1.0, test::softSection(1.0), spatial()) {
        EXPECT_EQ(model.getNumNormalModes(), 2);
        SimTK::MobilizedBody::Pin hub(matter.Ground(), SimTK::Transform(),
                                      SimTK::Body::Rigid(SimTK::MassProperties(
                                          1, SimTK::Vec3(0), SimTK::Inertia(1))),
                                      SimTK::Transform());
        beam.reset(new FlexibleBeam(beams, hub, SimTK::Transform(), model));
        state = system.realizeTopology();
        system.realizeModel(state);
    }
    static ReductionOptions spatial() {
        ReductionOptions o = ReductionOptions::paper();
        o.variant = BeamVariant::Spatial;
        return o;
    }
    /** Realizes Dynamics at time t, in range (at rest) or far out; whether it could. */
    bool evaluate(double t, bool outOfRange) {
        const int k = model.getNumNormalModes();
        Eigen::VectorXd q = Eigen::VectorXd::Zero(6 + k);
        SimTK::Vector p(6, 0.0);
        if (outOfRange) {  // a pose and modes the tip map cannot be solved for (found by search)
            q(6) = -1.52252, q(7) = 1.16536;
            const double pose[] = {1.02738, 0.256041, 0.807984, 0.331547, -0.993248, 0.189949};
            for (int i = 0; i < 6; ++i) p[i] = pose[i];
        }
        state.setTime(t);
        beam->setElasticState(state, q, Eigen::VectorXd::Zero(6 + k));
        beam->updTipBody().setQFromVector(state, p);
        try {
            system.realize(state, SimTK::Stage::Dynamics);
            return true;
        } catch (const std::exception&) {
            return false;
        }
    }
    ReducedBeam model;
    std::unique_ptr<FlexibleBeam> beam;
    SimTK::State state;
};

int countOf(const std::string& text, const std::string& needle) {
    int n = 0;
    for (std::size_t at = text.find(needle); at != std::string::npos;
         at = text.find(needle, at + 1))
        ++n;
    return n;
}

// Item 9: the first failed evaluation was said on stderr, though it was only an integrator's
// trial state: the integrator shrank its step and went on with every accepted state in range.
TEST(EvaluationFailureDefects, ATrialStateTheIntegratorRecoversFromIsNotReported) {
    OutOfRangeBeam b;
    testing::internal::CaptureStderr();
    EXPECT_TRUE(b.evaluate(0.010, false));  // the accepted state
    EXPECT_FALSE(b.evaluate(0.020, true));  // a trial step too long
    EXPECT_TRUE(b.evaluate(0.011, false));  // the retry, ten times shorter
    EXPECT_FALSE(b.evaluate(0.015, true));  // again too long
    EXPECT_TRUE(b.evaluate(0.0105, false));
    EXPECT_TRUE(b.evaluate(0.025, false));  // past the failing times: it has recovered
    EXPECT_FALSE(b.evaluate(0.040, true));  // a later trial step, recovered from too
    EXPECT_TRUE(b.evaluate(0.041, false));
    EXPECT_TRUE(b.evaluate(0.050, false));
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

// ... and when the integration cannot go on, the message names the beam, the value and the
// limit, once.
TEST(EvaluationFailureDefects, AFailureThatStopsTheIntegrationIsReportedOnceWithValueAndLimit) {
    OutOfRangeBeam b;
    testing::internal::CaptureStderr();
    EXPECT_TRUE(b.evaluate(0.010, false));
    // The integrator's retries, each at a shorter step from t = 0.01, all failing.
    for (double t : {0.02, 0.011, 0.0101, 0.01001, 0.010001, 0.0100001}) {
        EXPECT_FALSE(b.evaluate(t, true)) << t;
        EXPECT_TRUE(b.evaluate(0.010, false));  // the step's first stage
    }
    const std::string said = testing::internal::GetCapturedStderr();
    EXPECT_EQ(countOf(said, "could not be evaluated"), 1) << said;
    EXPECT_NE(said.find("element 0 (FlexibleBeam on frame body"), std::string::npos) << said;
    EXPECT_NE(said.find("the tip is rotated "), std::string::npos) << said;
    EXPECT_NE(said.find("(the model's validity range: 0.3 rad)"), std::string::npos) << said;
    EXPECT_NE(said.find("more beams in series"), std::string::npos) << said;
    // The exception itself still carries the whole text.
    try {
        b.evaluate(0.0100001, true);
        b.state.setTime(0.0100001);
        b.system.realize(b.state, SimTK::Stage::Dynamics);
        ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("validity range"), std::string::npos) << e.what();
    }
}

/** The blade above, one beam, steady at 6 rad/s, linearized. */
struct LinearizedBlade : test::BeamTestSystem {
    LinearizedBlade() {
        const ReductionOptions reduction = bladeReduction({0, 2, 2, 1});
        SimTK::MobilizedBody::Pin hub(matter.Ground(), SimTK::Transform(),
                                      SimTK::Body::Rigid(SimTK::MassProperties(
                                          20, SimTK::Vec3(0), SimTK::Inertia(2))),
                                      SimTK::Transform());
        SimTK::Motion::Steady(hub, 6.0);
        series.reset(new FlexibleBeamSeries(
            beams, hub, SimTK::Transform(SimTK::Vec3(0.4, 0, 0)),
            BeamDefinition::fromStations(
                {{0.0, pretwistedTaperedAt(0)}, {1.0, pretwistedTaperedAt(1)}}),
            1, reduction));
        state = system.realizeTopology();
        EXPECT_TRUE(solveSteadyState(beams, state).converged);
        linear.reset(new SystemLinearization(beams, state));
    }
    std::unique_ptr<FlexibleBeamSeries> series;
    SimTK::State state;
    std::unique_ptr<SystemLinearization> linear;
};

// Item 11: calcModeState took any finite amplitude; released from 1e9 (the tip turned by
// 4e5 rad) the blade ran for more than a minute in one stepTo(0.5), the integrator creeping on
// in steps of nanoseconds. Amplitudes that turn a tip section by more than ten validity
// ranges are refused, naming the amplitude and the bound.
TEST(ModeStateDefects, CalcModeStateRefusesAnAmplitudeFarBeyondTheValidityRange) {
    LinearizedBlade b;
    const SystemMode mode = b.linear->getVibrationModes()[0];
    for (double amplitude : {1e9, -1e9, 1e300, 1e4}) {
        try {
            b.linear->calcModeState(mode, amplitude);
            ADD_FAILURE() << "amplitude " << amplitude << " accepted";
        } catch (const std::invalid_argument& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("amplitude"), std::string::npos) << what;
            EXPECT_NE(what.find("the largest amplitude this mode takes is "), std::string::npos)
                << what;
        }
    }
}

// The bound is what the mode can take: inside it the state is built, and the tip turns by
// what the bound says (ten validity ranges at the bound).
TEST(ModeStateDefects, AnAmplitudeWithinTheBoundIsAccepted) {
    LinearizedBlade b;
    const SystemMode mode = b.linear->getVibrationModes()[0];
    double bound = 0;
    try {
        b.linear->calcModeState(mode, 1e9);
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        const std::string key = "the largest amplitude this mode takes is ";
        ASSERT_NE(what.find(key), std::string::npos) << what;
        bound = std::stod(what.substr(what.find(key) + key.size()));
    }
    ASSERT_GT(bound, 0);
    // The mode's motion passes through every phase, and the bound holds over all of them: the
    // largest tip rotation over a cycle reaches 0.3 of ten validity ranges (3 rad). (This mode
    // turns the tip mostly through Im(shape): at phase 0 it hardly turns.)
    double largest = 0;
    for (double phase : {0.0, 1.5707963267948966}) {
        SimTK::State s = b.linear->calcModeState(mode, 0.3 * bound, phase);
        b.system.realize(s, SimTK::Stage::Position);
        largest = std::max(largest, b.series->getBeam(0).calcTipRotation(s));
    }
    EXPECT_NEAR(largest, 0.3 * 10 * FlexibleBeam::kMaxTipRotation, 0.1);
    const SimTK::State small = b.linear->calcModeState(mode, 1e-3);  // the ordinary use
    EXPECT_EQ(small.getNY(), b.state.getNY());
}

// Item 15: a mode of another linearization (another state size) was refused by
// SystemLinearization::calcModeState, which the caller of classifyMode never called; the
// refusal names the call made and the fix.
TEST(ModeStateDefects, AForeignModeIsRefusedByTheCallMade) {
    LinearizedBlade b;
    SystemMode foreign = b.linear->getVibrationModes()[0];
    foreign.shape.conservativeResize(foreign.shape.size() + 2);
    try {
        b.series->classifyModes(*b.linear, {foreign});
        ADD_FAILURE() << "a foreign mode was classified";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("FlexibleBeam: the mode is not one of this linearization's"),
                  std::string::npos) << what;
        EXPECT_EQ(what.find("calcModeState"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace flexbeam
