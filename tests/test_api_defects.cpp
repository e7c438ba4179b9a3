// Regression tests of the public-API defects of issue #29 (items 7, 8, 9, 10, 11): each fails on
// the code before its fix.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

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

/** The vibration modes of that blade split into `beams` in series (4 + 4 bending, 2 torsion
modes each), clamped on a hub spinning steadily at 6 rad/s, and each mode's label. */
LabelledModes labelBladeModes(int beams) {
    using namespace SimTK;
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    FlexibleBeamSubsystem subsystem(system);
    ReductionOptions reduction;
    reduction.elements = 8;
    reduction.variant = BeamVariant::Spatial;
    reduction.axial = AxialModel::Inextensible;
    reduction.modeSelection = ModeSelection::PerFamily;
    reduction.modesPerFamily = {0, 4, 4, 2};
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

}  // namespace
}  // namespace flexbeam
