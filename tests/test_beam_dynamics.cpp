// The beam's equations of motion M(q) [alpha; a; qddot] = f, checked without Simbody:
//  - at q = 0 the frame block is the rigid body with the beam's mass properties;
//  - gravity enters as the gradient of the gravity potential;
//  - free-floating and undamped, the equations conserve the model's energy, linear momentum and
//    angular momentum about the mass centre, with a drift that vanishes as the RK4 step shrinks
//    (so it is the integrator's, not the equations'). A velocity term inconsistent with M(q)
//    breaks this, which is what makes the test able to fail.

#include <gtest/gtest.h>

#include <cmath>

#include "TestBeams.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

// Soft axial and torsion, heavy sections: the free-floating beam's highest frequency stays below
// 300 rad/s, so that fixed RK4 steps of 0.125 ms resolve every mode.
BeamSection softSection() {
    BeamSection s;
    s.axialStiffness = 3.0e3, s.torsionalStiffness = 2.0;
    s.bendingStiffness2 = 15.0, s.bendingStiffness3 = 40.0;
    s.massPerLength = 2.5, s.rotaryInertia2 = 2.0e-3, s.rotaryInertia3 = 5.0e-3;
    return s;
}

TEST(BeamDynamics, UndeformedFrameBlockIsTheRigidBody) {
    const BeamSection s = softSection();
    const double L = 1.3;
    const ReducedBeam beam(L, s, test::paperOptions(5, 2, BeamVariant::Spatial));
    const Eigen::MatrixXd M = beam.calcMassMatrix(Eigen::VectorXd::Zero(beam.getNumCoordinates()));
    const double m = s.massPerLength * L;
    EXPECT_NEAR(beam.getMass(), m, 1e-12 * m);
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
    J(0, 0) = s.getPolarRotaryInertia() * L;
    J(1, 1) = s.massPerLength * L * L * L / 3 + s.rotaryInertia2 * L;
    J(2, 2) = s.massPerLength * L * L * L / 3 + s.rotaryInertia3 * L;
    EXPECT_LT((M.topLeftCorner<3, 3>() - J).norm(), 1e-12 * J.norm());
    Eigen::Matrix3d mcSkew;  // m c~ with c = (L/2, 0, 0)
    mcSkew << 0, 0, 0, 0, 0, -m * L / 2, 0, m * L / 2, 0;
    EXPECT_LT((M.block<3, 3>(0, 3) - mcSkew).norm(), 1e-12 * m * L);
    EXPECT_LT((M.block<3, 3>(3, 3) - m * Eigen::Matrix3d::Identity()).norm(), 1e-12 * m);
    EXPECT_LT((M - M.transpose()).norm(), 1e-14 * M.norm());
}

TEST(BeamDynamics, GravityIsTheGradientOfItsPotential) {
    const ReducedBeam beam(1.3, softSection(), test::paperOptions(5, 2, BeamVariant::Spatial));
    const int n = beam.getNumCoordinates();
    const Eigen::VectorXd q = test::randomVector(n, 0.05, 3), qdot = test::randomVector(n, 0.3, 4);
    FrameMotion frame;
    frame.angularVelocity = Eigen::Vector3d(0.3, -0.2, 0.5);
    frame.linearVelocity = Eigen::Vector3d(1, 2, 3);
    const BeamDynamics without = beam.calcDynamics(q, qdot, frame);
    frame.gravity = Eigen::Vector3d(1.0, -9.0, 2.5);
    const BeamDynamics with = beam.calcDynamics(q, qdot, frame);
    const Eigen::VectorXd gravityForce = with.force - without.force;
    // Elastic part: -dV_g/dq by central differences (V_g is quadratic: exact).
    for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i) * 1e-3;
        const double dV = (beam.calcDynamics(q + e, qdot, frame).gravityEnergy -
                           beam.calcDynamics(q - e, qdot, frame).gravityEnergy) / 2e-3;
        EXPECT_NEAR(gravityForce(6 + i), -dV, 1e-9 * beam.getMass());
    }
    // Frame part: force m g, moment (m c) x g about the frame origin, with m c = -dV_g/dg.
    Eigen::Vector3d firstMoment;
    for (int k = 0; k < 3; ++k) {
        FrameMotion plus = frame, minus = frame;
        plus.gravity(k) += 1e-3, minus.gravity(k) -= 1e-3;
        firstMoment(k) = -(beam.calcDynamics(q, qdot, plus).gravityEnergy -
                           beam.calcDynamics(q, qdot, minus).gravityEnergy) / 2e-3;
    }
    EXPECT_LT((gravityForce.segment<3>(3) - beam.getMass() * frame.gravity).norm(), 1e-10);
    EXPECT_LT((gravityForce.head<3>() - firstMoment.cross(frame.gravity)).norm(), 1e-9);
}

struct FloatingState {
    Eigen::VectorXd q, qdot;
    Eigen::Vector3d omega, v;
};

FloatingState derivative(const ReducedBeam& beam, const FloatingState& s,
                         Eigen::VectorXd* qddotOut = nullptr) {
    FrameMotion frame;
    frame.angularVelocity = s.omega, frame.linearVelocity = s.v;
    const BeamDynamics d = beam.calcDynamics(s.q, s.qdot, frame);
    const Eigen::VectorXd acc = d.massMatrix.ldlt().solve(d.force);  // (alpha, a, qddot)
    FloatingState rate;
    rate.q = s.qdot;
    rate.qdot = acc.tail(beam.getNumCoordinates());
    rate.omega = acc.head<3>();
    rate.v = acc.segment<3>(3) - s.omega.cross(s.v);  // a is absolute: d/dt v_B = a - w x v
    if (qddotOut) *qddotOut = rate.qdot;
    return rate;
}

FloatingState axpy(const FloatingState& s, double h, const FloatingState& r) {
    return {s.q + h * r.q, s.qdot + h * r.qdot, s.omega + h * r.omega, s.v + h * r.v};
}

struct Invariants {
    double energy, linearMomentum, angularMomentum;
};

Invariants invariantsOf(const ReducedBeam& beam, const FloatingState& s) {
    FrameMotion frame;
    frame.angularVelocity = s.omega, frame.linearVelocity = s.v;
    const BeamDynamics d = beam.calcDynamics(s.q, s.qdot, frame);
    Eigen::VectorXd w(6 + s.q.size());
    w << s.omega, s.v, s.qdot;
    const Eigen::VectorXd h = d.massMatrix * w;
    // Mass centre from the frame origin: m c is the lower-left skew block of M.
    const Eigen::Matrix3d mcSkew = d.massMatrix.block<3, 3>(0, 3);
    const Eigen::Vector3d c = Eigen::Vector3d(mcSkew(2, 1), mcSkew(0, 2), mcSkew(1, 0)) / beam.getMass();
    const Eigen::Vector3d p = h.segment<3>(3), H = h.head<3>() - c.cross(p);
    return {d.kineticEnergy + d.strainEnergy, p.norm(), H.norm()};
}

Invariants maxRelativeDrift(const ReducedBeam& beam, FloatingState s, double duration, double h) {
    const Invariants start = invariantsOf(beam, s);
    Invariants drift{0, 0, 0};
    for (int step = 0; step < int(std::lround(duration / h)); ++step) {
        const FloatingState k1 = derivative(beam, s);
        const FloatingState k2 = derivative(beam, axpy(s, h / 2, k1));
        const FloatingState k3 = derivative(beam, axpy(s, h / 2, k2));
        const FloatingState k4 = derivative(beam, axpy(s, h, k3));
        s = {s.q + h / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q),
             s.qdot + h / 6 * (k1.qdot + 2 * k2.qdot + 2 * k3.qdot + k4.qdot),
             s.omega + h / 6 * (k1.omega + 2 * k2.omega + 2 * k3.omega + k4.omega),
             s.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
        const Invariants now = invariantsOf(beam, s);
        drift.energy = std::max(drift.energy, std::abs(now.energy / start.energy - 1));
        drift.linearMomentum =
            std::max(drift.linearMomentum, std::abs(now.linearMomentum / start.linearMomentum - 1));
        drift.angularMomentum = std::max(
            drift.angularMomentum, std::abs(now.angularMomentum / start.angularMomentum - 1));
    }
    return drift;
}

void expectConservative(bool secondOrder, BeamVariant variant) {
    ReductionOptions o = test::paperOptions(6, 2, variant, secondOrder ? 2 : 1);
    const ReducedBeam beam(1.3, softSection(), o);
    const int n = beam.getNumCoordinates();
    FloatingState s{test::randomVector(n, 0.03, 11), test::randomVector(n, 0.2, 12),
                    Eigen::Vector3d(0.4, -0.7, 1.5), Eigen::Vector3d(0.3, -0.2, 0.1)};
    const Invariants coarse = maxRelativeDrift(beam, s, 0.5, 2.5e-4);
    const Invariants fine = maxRelativeDrift(beam, s, 0.5, 1.25e-4);
    EXPECT_LT(fine.energy, 1e-7);
    EXPECT_LT(fine.linearMomentum, 1e-7);
    EXPECT_LT(fine.angularMomentum, 1e-7);
    // RK4: halving the step divides the drift by ~16; a modelling error would not shrink.
    EXPECT_GT(coarse.energy / fine.energy, 8);
}

TEST(BeamDynamics, FreeFloatingSecondOrderBeamConservesEnergyAndMomentum) {
    expectConservative(true, BeamVariant::Spatial);
}

TEST(BeamDynamics, FreeFloatingLinearBeamConservesEnergyAndMomentum) {
    expectConservative(false, BeamVariant::Spatial);
}

TEST(BeamDynamics, FreeFloatingPlanarBeamConservesEnergyAndMomentum) {
    expectConservative(true, BeamVariant::Planar);
}

}  // namespace
}  // namespace flexbeam
