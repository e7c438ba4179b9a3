// Bad input throws std::invalid_argument whose message names the parameter.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "TestBeams.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

void expectInvalid(const std::function<void()>& f, const std::string& mustMention) {
    try {
        f();
        ADD_FAILURE() << "no exception; expected one mentioning " << mustMention;
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(mustMention), std::string::npos)
            << "message \"" << e.what() << "\" does not mention " << mustMention;
    }
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

TEST(BeamSection, ValidSectionPasses) {
    EXPECT_NO_THROW(test::distinctSection().validate());
    EXPECT_NO_THROW(test::distinctSection(false).validate());  // zero rotary inertia allowed
}

TEST(BeamSection, EachStiffnessAndMassMustBePositiveAndFinite) {
    struct Member { double BeamSection::*field; const char* name; };
    const Member members[] = {{&BeamSection::axialStiffness, "axialStiffness"},
                              {&BeamSection::torsionalStiffness, "torsionalStiffness"},
                              {&BeamSection::bendingStiffness2, "bendingStiffness2"},
                              {&BeamSection::bendingStiffness3, "bendingStiffness3"},
                              {&BeamSection::massPerLength, "massPerLength"}};
    for (const Member& m : members)
        for (double bad : {0.0, -1.0, kNaN, kInf}) {
            BeamSection s = test::distinctSection();
            s.*m.field = bad;
            expectInvalid([&] { s.validate(); }, m.name);
            expectInvalid([&] { ReducedBeam(1.0, s, ReductionOptions::paper()); }, m.name);
        }
}

TEST(BeamSection, RotaryInertiasMustBeNonNegativeAndFinite) {
    for (double bad : {-1e-6, kNaN, kInf}) {
        BeamSection s = test::distinctSection();
        s.rotaryInertia2 = bad;
        expectInvalid([&] { s.validate(); }, "rotaryInertia2");
        s = test::distinctSection();
        s.rotaryInertia3 = bad;
        expectInvalid([&] { s.validate(); }, "rotaryInertia3");
    }
}

TEST(BeamSection, RectangleRejectsBadDimensions) {
    expectInvalid([] { BeamSection::rectangle(0, 1, 1, 1, 1); }, "youngsModulus");
    expectInvalid([] { BeamSection::rectangle(1, -1, 1, 1, 1); }, "shearModulus");
    expectInvalid([] { BeamSection::rectangle(1, 1, kNaN, 1, 1); }, "density");
    expectInvalid([] { BeamSection::rectangle(1, 1, 1, 0, 1); }, "width");
    expectInvalid([] { BeamSection::rectangle(1, 1, 1, 1, kInf); }, "height");
}

TEST(BeamSection, RectangleProperties) {
    const double E = 7e10, G = 2.6e10, rho = 2700, b = 0.03, h = 0.01;
    const BeamSection s = BeamSection::rectangle(E, G, rho, b, h);
    EXPECT_DOUBLE_EQ(s.axialStiffness, E * b * h);
    EXPECT_DOUBLE_EQ(s.bendingStiffness2, E * b * h * h * h / 12);
    EXPECT_DOUBLE_EQ(s.bendingStiffness3, E * h * b * b * b / 12);
    EXPECT_DOUBLE_EQ(s.massPerLength, rho * b * h);
    // Saint-Venant torsion constant of a 3:1 rectangle: 0.263 b h^3 (Timoshenko & Goodier).
    EXPECT_NEAR(s.torsionalStiffness / (G * b * h * h * h), 0.2633, 5e-4);
}

TEST(BeamDefinition, LengthAndSegmentsValidated) {
    for (double bad : {0.0, -2.0, kNaN, kInf})
        expectInvalid([&] { ReducedBeam(bad, test::distinctSection(), ReductionOptions::paper()); },
                      "length");
    BeamDefinition empty;
    expectInvalid([&] { ReducedBeam(empty, ReductionOptions::paper()); }, "segments");
}

TEST(BeamDefinition, DampingMustBeNonNegative) {
    BeamDamping d;
    d.stiffnessProportional = -1;
    expectInvalid([&] { ReducedBeam(1.0, test::distinctSection(), ReductionOptions::paper(), d); },
                  "stiffnessProportional");
    d = BeamDamping();
    d.modalDampingRatio = kNaN;
    expectInvalid([&] { ReducedBeam(1.0, test::distinctSection(), ReductionOptions::paper(), d); },
                  "modalDampingRatio");
}

TEST(ReductionOptions, ImpossibleRequestsThrow) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 0;
    expectInvalid([&] { ReducedBeam(1.0, test::distinctSection(), o); }, "elements");
    o = ReductionOptions::paper();
    o.normalModes = -2;  // -1 is ReductionOptions::kAutomatic
    expectInvalid([&] { ReducedBeam(1.0, test::distinctSection(), o); }, "normalModes");
    // 2 elements: one interior node, 6 interior coordinates.
    o.elements = 2;
    o.normalModes = 7;
    expectInvalid([&] { ReducedBeam(1.0, test::distinctSection(), o); }, "normalModes");
    o.normalModes = 6;
    EXPECT_NO_THROW(ReducedBeam(1.0, test::distinctSection(), o));
    // Without rotary inertia the interior twist carries no mass: 5 of the 6 interior
    // coordinates are massive (the slopes carry mass through the Hermite cubics).
    o.normalModes = 5;
    EXPECT_NO_THROW(ReducedBeam(1.0, test::distinctSection(false), o));
    o.normalModes = 6;
    expectInvalid([&] { ReducedBeam(1.0, test::distinctSection(false), o); }, "normalModes");
    // Planar: 3 interior coordinates per node.
    o.variant = BeamVariant::Planar;
    o.normalModes = 4;
    expectInvalid([&] { ReducedBeam(1.0, test::distinctSection(), o); }, "normalModes");
    // More segments than elements.
    BeamDefinition two;
    two.segments = {{0.5, test::distinctSection()}, {0.5, test::distinctSection()}};
    o = ReductionOptions::paper();
    o.elements = 1;
    o.normalModes = 0;
    expectInvalid([&] { ReducedBeam(two, o); }, "elements");
}

TEST(ReducedBeam, RuntimeArgumentsChecked) {
    const ReducedBeam beam(1.0, test::distinctSection(), ReductionOptions::paper());
    const int n = beam.getNumCoordinates();
    expectInvalid([&] { beam.calcTipPose(Eigen::VectorXd::Zero(n + 1)); }, "q");
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    q(0) = kNaN;
    expectInvalid([&] { beam.calcMassMatrix(q); }, "finite");
    expectInvalid([&] { beam.calcSectionPose(1.5, Eigen::VectorXd::Zero(n)); }, "x");
    // A negative or too large count of clamped frequencies is an error, not an assertion.
    expectInvalid([&] { beam.calcClampedFrequencies(-1); }, "count");
    expectInvalid([&] { beam.calcClampedFrequencies(n + 1); }, "count");
    EXPECT_EQ(beam.calcClampedFrequencies(0).size(), 0);
}

}  // namespace
}  // namespace flexbeam
