// Centrifugal stiffening of a cantilever spinning at constant Omega about b3 (normal to the
// beam, through the root, zero hub radius). The rotation is in the b1-b2 plane: flap is the
// deflection w along b3 (out of the plane), lag the deflection v in the plane.
// Linearizing the reduced model's elastic equations about q = 0 with the frame motion
// prescribed gives  M qddot - G qdot + K_eff q = 0, K_eff = K - d^2T/dq^2 (Omega), G the
// Coriolis coupling; both are read off calcDynamics() by central differences, exact because
// f_q is affine in q and, at q = 0, quadratic in qdot.
// Known results for the uniform Euler-Bernoulli cantilever: flap 1 follows Southwell's
// omega^2 = omega_0^2 + 1.193 Omega^2 (the exact curve's slope drifts below 1.193 by 0.4 % at
// delta = 2, Wright et al. 1982); lag obeys omega_lag^2 = omega_flap^2 - Omega^2 (same EI).

#include <gtest/gtest.h>

#include <cmath>

#include "ModalAnalysis.h"
#include "ReducedBeamImpl.h"
#include "TestBeams.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

const double kLength = 1.0, kEI = 40.0, kMassPerLength = 2.5;
const double kSouthwellFlap1 = 1.193;
double referenceRate() { return std::sqrt(kEI / (kMassPerLength * std::pow(kLength, 4))); }

BeamSection section(double flapEI, double lagEI) {
    BeamSection s = test::distinctSection(false);  // Euler-Bernoulli: no rotary inertia
    s.massPerLength = kMassPerLength;
    s.bendingStiffness2 = flapEI;  // w, out of the rotation plane
    s.bendingStiffness3 = lagEI;   // v, in the rotation plane
    return s;
}

Eigen::VectorXd elasticForce(const ReducedBeam& beam, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qdot, double spin) {
    FrameMotion frame;
    frame.angularVelocity = Eigen::Vector3d(0, 0, spin);
    return beam.calcDynamics(q, qdot, frame).force.tail(beam.getNumCoordinates());
}

/** K_eff = -df_q/dq and G = df_q/dqdot at q = qdot = 0. */
void linearize(const ReducedBeam& beam, double spin, Eigen::MatrixXd& K, Eigen::MatrixXd& G) {
    const int n = beam.getNumCoordinates();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    K.resize(n, n), G.resize(n, n);
    for (int j = 0; j < n; ++j) {
        const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j) * 1e-4;
        K.col(j) = -(elasticForce(beam, e, zero, spin) - elasticForce(beam, -e, zero, spin)) / 2e-4;
        G.col(j) = (elasticForce(beam, zero, e, spin) - elasticForce(beam, zero, -e, spin)) / 2e-4;
    }
}

/** Lowest flap frequency: the lowest mode of (M, K_eff) whose motion is out of the plane. */
double lowestFlapFrequency(const ReducedBeam& beam, double spin) {
    Eigen::MatrixXd K, G;
    linearize(beam, spin, K, G);
    const model::Modes modes = model::lowestModes(beam.getModalMassMatrix(), K, 6, "test");
    for (int i = 0; i < 6; ++i) {
        const Eigen::VectorXd x = modes.shapes.col(i);
        double outOfPlane = 0, inPlane = 0;
        for (double s : {0.3, 0.6, 1.0}) {
            const model::DeformationRows r = beam.getImpl().field.rowsAt(s * kLength);
            outOfPlane += std::pow(r.w.dot(x), 2);
            inPlane += std::pow(r.v.dot(x), 2) + std::pow(r.u.dot(x), 2);
        }
        if (outOfPlane > 100 * inPlane) return modes.frequencies(i);
    }
    ADD_FAILURE() << "no flap mode among the lowest six";
    return 0;
}

/** Lowest in-plane frequency of the planar beam, Coriolis coupling included (state space). */
double lowestLagFrequency(const ReducedBeam& planar, double spin) {
    Eigen::MatrixXd K, G;
    linearize(planar, spin, K, G);
    const int n = planar.getNumCoordinates();
    const Eigen::MatrixXd Minv = planar.getModalMassMatrix().inverse();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -Minv * K;
    A.bottomRightCorner(n, n) = Minv * G;
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
    double lowest = 1e300;
    for (int i = 0; i < lambda.size(); ++i) {
        EXPECT_LT(std::abs(lambda(i).real()), 1e-6 * std::abs(lambda(i)));  // conservative
        if (lambda(i).imag() > 0) lowest = std::min(lowest, lambda(i).imag());
    }
    return lowest;
}

ReducedBeam spinningBeam(BeamVariant variant, bool secondOrder, double flapEI, double lagEI) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 8, o.normalModes = variant == BeamVariant::Spatial ? 4 : 2;
    o.variant = variant, o.fieldOrder = secondOrder ? 2 : 1;
    return ReducedBeam(kLength, section(flapEI, lagEI), o);
}

TEST(CentrifugalStiffening, FlapFollowsSouthwell) {
    const ReducedBeam beam = spinningBeam(BeamVariant::Spatial, true, kEI, 2.5 * kEI);
    const double omega0 = lowestFlapFrequency(beam, 0);
    EXPECT_NEAR(omega0 / (3.5160 * referenceRate()), 1, 1e-4);  // lambda(0) = 3.5160
    for (double delta : {0.25, 0.5, 1.0, 1.5, 2.0}) {
        const double spin = delta * referenceRate();
        const double omega = lowestFlapFrequency(beam, spin);
        const double coefficient = (omega * omega - omega0 * omega0) / (spin * spin);
        EXPECT_NEAR(coefficient / kSouthwellFlap1, 1, 0.01) << "delta " << delta;
    }
}

TEST(CentrifugalStiffening, LinearFloatingFrameModelLacksIt) {
    const ReducedBeam beam = spinningBeam(BeamVariant::Spatial, false, kEI, 2.5 * kEI);
    const double omega0 = lowestFlapFrequency(beam, 0);
    const double spin = 2 * referenceRate();
    const double omega = lowestFlapFrequency(beam, spin);
    EXPECT_LT(std::abs(omega * omega - omega0 * omega0) / (spin * spin), 0.01);
}

TEST(CentrifugalStiffening, LagIsFlapMinusSpinSquared) {
    const ReducedBeam flap = spinningBeam(BeamVariant::Spatial, true, kEI, 2.5 * kEI);
    const ReducedBeam lag = spinningBeam(BeamVariant::Planar, true, 2.5 * kEI, kEI);
    EXPECT_NEAR(lowestLagFrequency(lag, 0) / lowestFlapFrequency(flap, 0), 1, 1e-9);
    for (double delta : {0.5, 1.0, 2.0}) {
        const double spin = delta * referenceRate();
        const double wf = lowestFlapFrequency(flap, spin), wl = lowestLagFrequency(lag, spin);
        EXPECT_NEAR((wf * wf - spin * spin - wl * wl) / (spin * spin), 0, 1e-3) << delta;
    }
}

}  // namespace
}  // namespace flexbeam
