#include "ReferenceSection.h"

#include <cmath>

namespace flexbeam {
namespace model {
namespace {

/** R(beta): columns p2, p3 in (b2, b3). */
Eigen::Matrix2d principalAxes(double twist) {
    const double c = std::cos(twist), s = std::sin(twist);
    Eigen::Matrix2d R;
    R << c, -s, s, c;
    return R;
}

}  // namespace

ReferenceSection toReferenceAxes(const BeamSection& s) {
    ReferenceSection r;
    r.axialStiffness = s.axialStiffness;
    r.torsionalStiffness = s.torsionalStiffness;
    const Eigen::Matrix2d R = principalAxes(s.twist);
    r.bendingStiffness =
        R * Eigen::Vector2d(s.bendingStiffness2, s.bendingStiffness3).asDiagonal() * R.transpose();
    // Centroidal principal inertias: ∫rho eta^2 = rotaryInertia3, ∫rho zeta^2 = rotaryInertia2.
    // In (y, z): J = R diag(∫eta^2, ∫zeta^2) R^T, then the parallel-axis terms m e e^T.
    const Eigen::Matrix2d J =
        R * Eigen::Vector2d(s.rotaryInertia3, s.rotaryInertia2).asDiagonal() * R.transpose();
    const Eigen::Vector2d e = R * Eigen::Vector2d(s.centroidOffset2, s.centroidOffset3);
    const double m = s.massPerLength;
    r.massPerLength = m;
    r.firstMomentY = m * e(0), r.firstMomentZ = m * e(1);
    r.secondMomentYY = J(0, 0) + m * e(0) * e(0);
    r.secondMomentZZ = J(1, 1) + m * e(1) * e(1);
    r.secondMomentYZ = J(0, 1) + m * e(0) * e(1);
    return r;
}

Eigen::Matrix2d bendingStiffnessRate(const BeamSection& s, const BeamSection& rate) {
    // D = R diag(EI) R^T: D' = R diag(EI') R^T + beta' (R' diag R^T + R diag R'^T).
    const double c = std::cos(s.twist), sn = std::sin(s.twist);
    Eigen::Matrix2d R, dR;
    R << c, -sn, sn, c;
    dR << -sn, -c, c, -sn;
    const Eigen::Matrix2d EI = Eigen::Vector2d(s.bendingStiffness2, s.bendingStiffness3).asDiagonal();
    const Eigen::Matrix2d dEI =
        Eigen::Vector2d(rate.bendingStiffness2, rate.bendingStiffness3).asDiagonal();
    return R * dEI * R.transpose() +
           rate.twist * (dR * EI * R.transpose() + R * EI * dR.transpose());
}

}  // namespace model
}  // namespace flexbeam
