#include "InertiaEvaluation.h"

#include "CrossProductMatrix.h"

namespace flexbeam {
namespace model {
namespace {

// (i, j, l) with epsilon_ijl = +1: row i of a x b is a_j b_l - a_l b_j.
const int kCyclic[3][2] = {{1, 2}, {2, 0}, {0, 1}};

}  // namespace

InertiaEvaluation::InertiaEvaluation(const InertiaInvariants& invariants,
                                     const MonomialBasis& basis, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qdot)
    : inv_(invariants), n_(int(q.size())) {
    s_ = basis.value(q);
    S_ = basis.jacobian(q);
    sdot_ = S_ * qdot;
    sddotVelocity_ = basis.velocityProduct(qdot);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            if (inv_.secondMomentIsZero[i][j]) {
                Ps_[i][j].setZero(s_.size()), Psdot_[i][j].setZero(s_.size());
                continue;
            }
            Ps_[i][j].noalias() = inv_.secondMoment[i][j] * s_;
            Psdot_[i][j].noalias() = inv_.secondMoment[i][j] * sdot_;
        }
}

Eigen::MatrixXd InertiaEvaluation::massMatrix() const {
    const int n = n_;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(6 + n, 6 + n);
    // J = tr(Pi) I - Pi, Pi_ij = ∫rho r_i r_j = s^T P_ij s.
    Eigen::Matrix3d Pi;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) Pi(i, j) = s_.dot(Ps_[i][j]);
    M.topLeftCorner<3, 3>() = Pi.trace() * Eigen::Matrix3d::Identity() - Pi;
    const Eigen::Matrix3d mcSkew = skew(firstMoment());
    M.block<3, 3>(0, 3) = mcSkew;
    M.block<3, 3>(3, 0) = mcSkew.transpose();
    M.block<3, 3>(3, 3) = inv_.mass * Eigen::Matrix3d::Identity();
    // ∫rho r x Shat: row i = s^T P_jl S - s^T P_lj S, with s^T P_jl = (P_lj s)^T.
    Eigen::MatrixXd rotationCoupling(3, n);
    for (int i = 0; i < 3; ++i) {
        const int j = kCyclic[i][0], l = kCyclic[i][1];
        rotationCoupling.row(i) = (Ps_[l][j] - Ps_[j][l]).transpose() * S_;
    }
    const Eigen::MatrixXd translationCoupling = inv_.firstMoment * S_;  // ∫rho Shat
    M.block(0, 6, 3, n) = rotationCoupling;
    M.block(6, 0, n, 3) = rotationCoupling.transpose();
    M.block(3, 6, 3, n) = translationCoupling;
    M.block(6, 3, n, 3) = translationCoupling.transpose();
    Eigen::MatrixXd modal = Eigen::MatrixXd::Zero(n, n);  // ∫rho Shat^T Shat
    for (int i = 0; i < 3; ++i)
        if (!inv_.secondMomentIsZero[i][i])
            modal.noalias() += S_.transpose() * (inv_.secondMoment[i][i] * S_);
    M.bottomRightCorner(n, n) = 0.5 * (modal + modal.transpose());
    return M;
}

Eigen::VectorXd InertiaEvaluation::velocityForces(const Eigen::Vector3d& omega) const {
    const int n = n_;
    Eigen::VectorXd b(6 + n);
    const Eigen::Matrix3d W = skew(omega), W2 = W * W;
    Eigen::Matrix3d Pi, PiRate;  // ∫rho r r^T and ∫rho r rdot^T
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            Pi(i, j) = s_.dot(Ps_[i][j]);
            PiRate(i, j) = s_.dot(Psdot_[i][j]);
        }
    const Eigen::Matrix3d J = Pi.trace() * Eigen::Matrix3d::Identity() - Pi;
    // ∫rho r x rddot_v, with rddot_v = Phi sddot_v.
    Eigen::Vector3d rCrossAccel;
    for (int i = 0; i < 3; ++i) {
        const int j = kCyclic[i][0], l = kCyclic[i][1];
        rCrossAccel(i) = (Ps_[l][j] - Ps_[j][l]).dot(sddotVelocity_);
    }
    // Rotation: omega x J omega + 2 ∫rho r x (omega x rdot) + ∫rho r x rddot_v, where
    // ∫rho r x (omega x rdot) = omega tr(PiRate) - PiRate^T omega.
    b.head<3>() = omega.cross(J * omega) +
                  2 * (omega * PiRate.trace() - PiRate.transpose() * omega) + rCrossAccel;
    // Translation: omega x (omega x m c) + 2 omega x ∫rho rdot + ∫rho rddot_v.
    b.segment<3>(3) = W2 * firstMoment() + 2 * W * (inv_.firstMoment * sdot_) +
                      inv_.firstMoment * sddotVelocity_;
    // Elastic: Shat^T ∫rho Phi_i^T b_i, b_i = sum_j (W2_ij Phi_j s + 2 W_ij Phi_j sdot) + Phi_i sddot_v.
    Eigen::VectorXd projected = Eigen::VectorXd::Zero(s_.size());
    for (int i = 0; i < 3; ++i) {
        if (!inv_.secondMomentIsZero[i][i])
            projected.noalias() += inv_.secondMoment[i][i] * sddotVelocity_;
        for (int j = 0; j < 3; ++j) projected += W2(i, j) * Ps_[i][j] + 2 * W(i, j) * Psdot_[i][j];
    }
    b.tail(n) = S_.transpose() * projected;
    return b;
}

}  // namespace model
}  // namespace flexbeam
