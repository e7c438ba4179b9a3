// The planar inextensible field beyond second order (ReductionOptions::fieldOrder,
// plugin/model/PlanarHigherOrderField.h, docs/theory.md §14): at order 2 it is the paper's
// second-order field on the inextensible subspace (the same invariants); at order p its axis is
// the exact kinematics to O(theta^(p+1)); its pose derivatives are those of its pose; its
// invariants give the Gram matrix of the field (against an independent quadrature); and what
// it does not support is refused with the requirement named.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "CantileverModes.h"
#include "FiniteElementMesh.h"
#include "InertiaInvariants.h"
#include "PlanarHigherOrderField.h"
#include "TestQuadrature.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

BeamSection section(double rotaryInertia = 0) {
    BeamSection s;
    s.axialStiffness = 3.0e3, s.torsionalStiffness = 2.0;
    s.bendingStiffness2 = 15.0, s.bendingStiffness3 = 40.0;
    s.massPerLength = 2.5, s.rotaryInertia2 = 2.0e-3, s.rotaryInertia3 = rotaryInertia;
    return s;
}

ReductionOptions higherOrder(int order, int modes = 3) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 6, o.normalModes = modes, o.variant = BeamVariant::Planar;
    o.axial = AxialModel::Inextensible, o.basis = ReductionBasis::CantileverModes;
    o.fieldOrder = order;
    return o;
}

double factorial(int k) { return k <= 1 ? 1 : k * factorial(k - 1); }

/** The largest relative difference of two matrices' entries, against the larger's scale. */
double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    const double scale = std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
    return scale == 0 ? 0 : (a - b).cwiseAbs().maxCoeff() / scale;
}

TEST(HigherOrderField, OrderTwoIsTheSecondOrderFieldWithoutAxialContent) {
    // Built from the same mesh and cantilever modes, the order-2 field and the second-order
    // field give the same coefficients and invariants (to round-off: different quadratures).
    const BeamDefinition beam = BeamDefinition::uniform(1.3, section(5e-3));
    const ReductionOptions options = higherOrder(2, 4);
    const model::FiniteElementMesh mesh(beam, options.elements, BeamVariant::Planar);
    const model::BoundaryFirstBasis basis = model::reduceCantileverModes(mesh, options);
    const model::SecondOrderField field(mesh, basis.transformation, true);
    const model::MonomialBasis monomials(int(basis.transformation.cols()), 2);
    const model::PlanarHigherOrderField higher(mesh, field, monomials);
    for (double x : {0.0, 0.17, 0.65, 1.3}) {
        const model::SectionKinematics k = field.evaluate(x);
        const model::PlanarHigherOrderField::Section h = higher.evaluate(x);
        EXPECT_LT(relativeDifference(h.axis, monomials.coefficients(k.axis)), 1e-13) << "x " << x;
        EXPECT_LT(relativeDifference(h.normal, monomials.coefficients(k.sectionAxis(1))), 1e-13)
            << "x " << x;
        EXPECT_LT(relativeDifference(h.angle, k.rotation.linear.row(2)), 1e-15) << "x " << x;
    }
    const model::InertiaInvariants a = model::computeInertiaInvariants(mesh, field, monomials);
    const model::InertiaInvariants b = model::computeInertiaInvariants(mesh, higher, monomials);
    EXPECT_NEAR(a.mass, b.mass, 1e-14 * a.mass);
    EXPECT_LT(relativeDifference(a.firstMoment, b.firstMoment), 1e-13);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            EXPECT_LT(relativeDifference(a.secondMoment[i][j], b.secondMoment[i][j]), 1e-12)
                << "P_" << i << j;
}

TEST(HigherOrderField, InvariantsAreTheFieldsMomentsExactly) {
    // f = int mu Phi_a and P_ij = int mu Phi_a,i^T Phi_a,j (no rotary inertia here) against the
    // tests' own rule with 3p + 2 points per element, more than exactness needs (2p + 2).
    BeamSection noRotary = section();
    noRotary.rotaryInertia2 = 0;
    const BeamDefinition beam = BeamDefinition::uniform(1.3, noRotary);
    for (int order = 3; order <= ReductionOptions::kMaxFieldOrder; ++order) {
        const ReductionOptions options = higherOrder(order);
        const model::FiniteElementMesh mesh(beam, options.elements, BeamVariant::Planar);
        const model::BoundaryFirstBasis basis = model::reduceCantileverModes(mesh, options);
        const model::SecondOrderField rows(mesh, basis.transformation, true);
        const model::MonomialBasis monomials(int(basis.transformation.cols()), order);
        const model::PlanarHigherOrderField field(mesh, rows, monomials);
        const model::InertiaInvariants inv =
            model::computeInertiaInvariants(mesh, field, monomials);
        const int Ns = monomials.size();
        Eigen::MatrixXd f = Eigen::MatrixXd::Zero(3, Ns);
        std::array<std::array<Eigen::MatrixXd, 3>, 3> P;
        for (auto& row : P)
            for (Eigen::MatrixXd& m : row) m.setZero(Ns, Ns);
        for (int e = 0; e < mesh.getNumElements(); ++e) {
            const double a = mesh.getElementStart(e), b = a + mesh.getElementLength(e);
            for (const test::QuadraturePoint& g : test::gaussLegendre(3 * order + 2, a, b)) {
                const Eigen::MatrixXd Phi = field.evaluate(g.x).axis;
                const double w = g.weight * noRotary.massPerLength;
                f += w * Phi;
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j)
                        P[i][j] += w * Phi.row(i).transpose() * Phi.row(j);
            }
        }
        EXPECT_LT(relativeDifference(inv.firstMoment, f), 1e-13) << "order " << order;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                EXPECT_LT(relativeDifference(inv.secondMoment[i][j], P[i][j]), 1e-12)
                    << "order " << order << ", P_" << i << j;
    }
}

/** The exact inextensible axis at L from the field's own angle theta(x) (exact: linear in q),
by the tests' own 20-point rule on 24 pieces (TestQuadrature.h): (int cos theta, int sin theta). */
Eigen::Vector2d exactTip(const ReducedBeam& beam, const Eigen::VectorXd& q) {
    Eigen::Vector2d tip(0, 0);
    const int pieces = 24;
    const double h = beam.getLength() / pieces;
    for (int e = 0; e < pieces; ++e)
        for (const test::QuadraturePoint& g : test::gaussLegendre(20, e * h, (e + 1) * h)) {
            const double theta = beam.calcSectionPose(g.x, q).rotationVector(2);
            tip += g.weight * Eigen::Vector2d(std::cos(theta), std::sin(theta));
        }
    return tip;
}

TEST(HigherOrderField, TipIsTheExactKinematicsToTheNextOrder) {
    // At order p the axis drops terms of order theta^(p+1) and beyond: halving q divides the
    // tip's error by 2^(p+1) (to within 5 %; observed 7.98, 15.97, 31.95 and 63.93 for orders
    // 2 to 5). From 0.40 rad at the tip, where order 2 is 13 mm off on a 1.3 m beam and order 5
    // 8 um.
    for (int order = 2; order <= ReductionOptions::kMaxFieldOrder; ++order) {
        const ReducedBeam beam(1.3, section(), higherOrder(order));
        const Eigen::VectorXd q = (Eigen::VectorXd(3) << 0.5, -0.08, 0.02).finished();
        double errors[2];
        for (int k = 0; k < 2; ++k) {
            const Eigen::VectorXd scaled = q / (1 << k);
            const Eigen::Vector3d tip = beam.calcSectionPose(beam.getLength(), scaled).position;
            errors[k] = (tip.head<2>() - exactTip(beam, scaled)).norm();
            EXPECT_EQ(tip(2), 0);
        }
        const double theta = std::abs(beam.calcTipPose(q)(2));
        EXPECT_GT(theta, 0.39) << "order " << order << ": a large rotation";
        const double ratio = errors[0] / errors[1], expected = std::pow(2.0, order + 1);
        EXPECT_GT(ratio, 0.95 * expected)
            << "order " << order << ", errors " << errors[0] << ", " << errors[1];
        EXPECT_LT(ratio, 1.05 * expected) << "order " << order << ", errors " << errors[0];
    }
}

TEST(HigherOrderField, PoseDerivativesAndTipAreThoseOfTheSectionPose) {
    for (int order : {3, 5}) {
        const ReducedBeam beam(1.3, section(5e-3), higherOrder(order));
        const Eigen::VectorXd q = (Eigen::VectorXd(3) << 0.2, -0.05, 0.02).finished();
        for (double x : {0.4, 1.3}) {
            const Eigen::MatrixXd J = beam.calcSectionPoseJacobian(x, q);
            for (int c = 0; c < 3; ++c) {
                const double h = 1e-6;
                const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(3, c);
                const SectionPose plus = beam.calcSectionPose(x, q + e),
                                  minus = beam.calcSectionPose(x, q - e);
                Eigen::VectorXd column(6);
                column << (plus.rotationVector - minus.rotationVector) / (2 * h),
                    (plus.position - minus.position) / (2 * h);
                EXPECT_LT((J.col(c) - column).norm(), 1e-8) << "order " << order << ", x " << x;
            }
            // Its direction cosines are the truncated rotation by theta, and a material point
            // off the axis moves with them.
            // Taylor's remainder bounds the truncation by |theta|^(p+1) / (p+1)!.
            const SectionPose pose = beam.calcSectionPose(x, q);
            const double theta = pose.rotationVector(2);
            const double remainder =
                1.01 * std::pow(std::abs(theta), order + 1) / factorial(order + 1);
            const Eigen::Matrix3d& R = pose.directionCosines;
            EXPECT_NEAR(R(1, 0), std::sin(theta), remainder) << "order " << order;
            EXPECT_NEAR(R(0, 0), std::cos(theta), remainder) << "order " << order;
            EXPECT_GT(std::abs(R(0, 0) - std::cos(theta)) + std::abs(R(1, 0) - std::sin(theta)),
                      0.1 * remainder)
                << "order " << order << ": truncated, not exact";
            const Eigen::Vector3d point = beam.calcMaterialPoint(x, 0.01, 0.02, q);
            const Eigen::Vector3d offset = pose.directionCosines * Eigen::Vector3d(0, 0.01, 0.02);
            EXPECT_LT((point - pose.position - offset).norm(), 1e-15);
        }
        // The tip pose is the tip's displacement from (L, 0) and its angle, as at order 2.
        const SectionPose tip = beam.calcSectionPose(beam.getLength(), q);
        const Eigen::VectorXd pose = beam.calcTipPose(q);
        const Eigen::Vector3d expected(tip.position(0) - beam.getLength(), tip.position(1),
                                       tip.rotationVector(2));
        EXPECT_LT((pose - expected).norm(), 1e-15) << "order " << order;
        EXPECT_EQ(beam.calcTipPose(Eigen::VectorXd::Zero(3)).norm(), 0) << "order " << order;
        const Eigen::MatrixXd J = beam.calcSectionPoseJacobian(beam.getLength(), q);
        const Eigen::MatrixXd Jtip = beam.calcTipPoseJacobian(q);
        EXPECT_LT((Jtip.topRows(2) - J.middleRows(3, 2)).norm(), 1e-15);
        EXPECT_LT((Jtip.row(2) - J.row(2)).norm(), 1e-15);
    }
}

TEST(HigherOrderField, InvariantsGiveTheFieldsGramMatrix) {
    // M(q)'s elastic block is int mu (dr_a/dq)^T (dr_a/dq) dx (no rotary inertia here) and its
    // translation block int mu dr_a/dq, each by the tests' own 12-point rule per element on
    // the field's own Jacobian, and m c(q) is int mu r_a.
    for (int order : {3, 4, 5}) {
        const ReducedBeam beam(1.3, section(), higherOrder(order));
        const Eigen::VectorXd q = (Eigen::VectorXd(3) << 0.3, -0.06, 0.02).finished();
        Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(3, 3);
        Eigen::MatrixXd translation = Eigen::MatrixXd::Zero(3, 3);
        Eigen::Vector3d moment = Eigen::Vector3d::Zero();
        const double mu = section().massPerLength, h = beam.getLength() / 6;
        for (int e = 0; e < 6; ++e)
            for (const test::QuadraturePoint& g : test::gaussLegendre(12, e * h, (e + 1) * h)) {
                const double x = g.x, w = g.weight * mu;
                const Eigen::MatrixXd J = beam.calcSectionPoseJacobian(x, q).bottomRows(3);
                gram += w * J.transpose() * J;
                translation += w * J;
                moment += w * beam.calcSectionPose(x, q).position;
            }
        const Eigen::MatrixXd M = beam.calcMassMatrix(q);
        EXPECT_LT(relativeDifference(M.bottomRightCorner(3, 3), gram), 1e-12) << "order " << order;
        EXPECT_LT(relativeDifference(M.block(3, 6, 3, 3), translation), 1e-12) << "order " << order;
        EXPECT_LT((beam.calcFirstMassMoment(q) - moment).norm(), 1e-12 * moment.norm())
            << "order " << order;
    }
}

TEST(HigherOrderField, RefusesWhatItIsNotDerivedFor) {
    const auto message = [](const ReductionOptions& o) {
        try {
            ReducedBeam beam(1.3, section(5e-3), o);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    const auto expectNames = [&](const ReductionOptions& o, const std::string& requirement) {
        const std::string text = message(o);
        EXPECT_NE(text.find("fieldOrder"), std::string::npos) << text;
        EXPECT_NE(text.find(requirement), std::string::npos) << text;
    };
    ReductionOptions o = higherOrder(ReductionOptions::kMaxFieldOrder + 1);
    expectNames(o, "[1, " + std::to_string(ReductionOptions::kMaxFieldOrder) + "]");
    o = higherOrder(0);  // 1 is the linear model; nothing below it
    expectNames(o, "[1, ");
    o = higherOrder(3), o.variant = BeamVariant::Spatial;
    expectNames(o, "BeamVariant::Planar");
    o = higherOrder(3), o.axial = AxialModel::Dynamic;
    expectNames(o, "AxialModel::Inextensible");
    o = higherOrder(3), o.basis = ReductionBasis::CraigBampton;
    expectNames(o, "ReductionBasis::CantileverModes");
    o = higherOrder(3), o.basis = ReductionBasis::FreeTipModes;
    expectNames(o, "ReductionBasis::CantileverModes");
    const ReducedBeam beam(1.3, section(), higherOrder(4));
    EXPECT_THROW(beam.getTipPoseHessian(0), std::invalid_argument);
    EXPECT_THROW(beam.calcMobilizerTipPose(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace flexbeam
