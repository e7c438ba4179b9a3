// Linear statics of the reduced model, K qbar = Q with a load at the tip, against the textbook
// cantilever formulas (uniform beam) and the unit-load integral (stepped beam).
// Boundary coordinates (u, v, w, phi, theta2, theta3) are conjugate to the tip force
// (F1, F2, F3) and moment (M1, M2, M3) in the beam frame.

#include <gtest/gtest.h>

#include <cmath>

#include "TestBeams.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

enum { U, V, W, PHI, THETA2, THETA3 };

Eigen::VectorXd solveTipLoad(const ReducedBeam& beam, int component, double load) {
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(beam.getNumCoordinates());
    Q(component) = load;
    return beam.getStiffnessMatrix().ldlt().solve(Q);
}

void expectRelative(double actual, double expected, const char* what) {
    EXPECT_NEAR(actual / expected, 1, 1e-10) << what << ": " << actual << " vs " << expected;
}

TEST(LinearStatics, UniformCantilever) {
    const BeamSection s = test::distinctSection();
    const double L = 1.3, P = 7.0, M = 3.0;
    const ReducedBeam beam(L, s, test::paperOptions(6, 2, BeamVariant::Spatial));
    const double EI2 = s.bendingStiffness2, EI3 = s.bendingStiffness3;

    Eigen::VectorXd q = solveTipLoad(beam, V, P);  // force along b2: bending about b3
    expectRelative(q(V), P * L * L * L / (3 * EI3), "v under F2 (PL^3/3EI)");
    expectRelative(q(THETA3), P * L * L / (2 * EI3), "slope under F2 (PL^2/2EI)");
    q = solveTipLoad(beam, W, P);  // force along b3: bending about b2, theta2 = -w'
    expectRelative(q(W), P * L * L * L / (3 * EI2), "w under F3");
    expectRelative(q(THETA2), -P * L * L / (2 * EI2), "theta2 under F3");
    q = solveTipLoad(beam, THETA3, M);
    expectRelative(q(THETA3), M * L / EI3, "theta3 under M3 (ML/EI)");
    expectRelative(q(V), M * L * L / (2 * EI3), "v under M3 (ML^2/2EI)");
    q = solveTipLoad(beam, THETA2, M);
    expectRelative(q(THETA2), M * L / EI2, "theta2 under M2");
    expectRelative(q(W), -M * L * L / (2 * EI2), "w under M2");
    q = solveTipLoad(beam, PHI, M);
    expectRelative(q(PHI), M * L / s.torsionalStiffness, "twist under torque (TL/GJ)");
    q = solveTipLoad(beam, U, P);
    expectRelative(q(U), P * L / s.axialStiffness, "u under axial force (PL/EA)");
    // No cross-talk in the linear model.
    EXPECT_LT(std::abs(q(V)), 1e-12 * q(U));
}

TEST(LinearStatics, PlanarVariant) {
    const BeamSection s = test::distinctSection();
    const double L = 2.0, P = 5.0;
    ReductionOptions o = ReductionOptions::paper();
    o.variant = BeamVariant::Planar;
    const ReducedBeam beam(L, s, o);
    ASSERT_EQ(beam.getNumBoundaryCoordinates(), 3);
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(beam.getNumCoordinates());
    Q(1) = P;
    const Eigen::VectorXd q = beam.getStiffnessMatrix().ldlt().solve(Q);
    expectRelative(q(1), P * L * L * L / (3 * s.bendingStiffness3), "planar v");
    expectRelative(q(2), P * L * L / (2 * s.bendingStiffness3), "planar slope");
}

TEST(LinearStatics, SteppedCantileverByUnitLoad) {
    // v(L) = ∫ P (L - x)^2 / EI(x) dx, theta(L) = ∫ P (L - x) / EI(x) dx.
    BeamSection root = test::distinctSection(), tip = test::distinctSection();
    tip.bendingStiffness3 *= 0.3;
    tip.axialStiffness *= 0.5;
    const double a = 0.8, b = 0.5, L = a + b, P = 2.0;
    BeamDefinition def;
    def.segments = {{a, root}, {b, tip}};
    const ReducedBeam beam(def, test::paperOptions(5, 1, BeamVariant::Spatial));
    const double EIr = root.bendingStiffness3, EIt = tip.bendingStiffness3;
    const auto cube = [](double t) { return t * t * t; };
    const double v = P / 3 * ((cube(L) - cube(L - a)) / EIr + cube(L - a) / EIt);
    const double theta = P / 2 * ((L * L - (L - a) * (L - a)) / EIr + (L - a) * (L - a) / EIt);
    Eigen::VectorXd q = solveTipLoad(beam, V, P);
    expectRelative(q(V), v, "stepped v");
    expectRelative(q(THETA3), theta, "stepped slope");
    q = solveTipLoad(beam, U, P);
    expectRelative(q(U), P * (a / root.axialStiffness + b / tip.axialStiffness), "stepped u");
}

}  // namespace
}  // namespace flexbeam
