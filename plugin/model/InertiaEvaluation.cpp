#include "InertiaEvaluation.h"

#include "CrossProductMatrix.h"

namespace flexbeam {
namespace model {

InertiaEvaluation::InertiaEvaluation(const InertiaInvariants& invariants,
                                     const MonomialBasis& basis, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qdot)
    : inv_(invariants), basis_(basis), n_(int(q.size())), q_(q) {
    s_ = basis.value(q);
    sdot_ = basis.jacobianTimes(q, qdot);
    sddotVelocity_ = basis.velocityProduct(q, qdot);
    const Eigen::Index stacked = inv_.stackedSecondMoments.rows();
    stackedS_.resize(stacked + s_.size());
    stackedS_.head(stacked).noalias() = inv_.stackedSecondMoments * s_;
    stackedS_.tail(s_.size()).setZero();
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, l = (i + 2) % 3;
        crossS_[i] = Ps(l, j) - Ps(j, l);
    }
    // Pi_ij = s^T P_ij s: symmetric, as P_ji = P_ij^T. Both the mass matrix and the velocity
    // terms need it.
    for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) Pi_(i, j) = Pi_(j, i) = s_.dot(Ps(i, j));
}

Eigen::MatrixXd InertiaEvaluation::massMatrix() const {
    const int n = n_;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(6 + n, 6 + n);
    const Eigen::Matrix3d& Pi = Pi_;
    M.topLeftCorner<3, 3>() = Pi.trace() * Eigen::Matrix3d::Identity() - Pi;  // J
    const Eigen::Matrix3d mcSkew = skew(firstMoment());
    M.block<3, 3>(0, 3) = mcSkew;
    M.block<3, 3>(3, 0) = mcSkew.transpose();
    M.block<3, 3>(3, 3) = inv_.mass * Eigen::Matrix3d::Identity();
    // ∫rho r x Shat: row i = s^T (P_jl - P_lj) S = ((P_lj - P_jl) s)^T S.
    for (int i = 0; i < 3; ++i) {
        M.block(6, i, n, 1) = basis_.jacobianTransposeTimes(q_, crossS_[i]);
        M.block(i, 6, 1, n) = M.block(6, i, n, 1).transpose();
    }
    basis_.timesJacobian(inv_.firstMoment, q_, M.block(3, 6, 3, n));  // f S
    M.block(6, 3, n, 3) = M.block(3, 6, 3, n).transpose();
    // ∫rho Shat^T Shat = S^T (sum_i P_ii) S, both products from S's structure, symmetrized
    // against round-off.
    Eigen::MatrixXd traceTimesS(inv_.secondMomentTrace.rows(), n);
    basis_.timesJacobian(inv_.secondMomentTrace, q_, traceTimesS);
    auto modal = M.bottomRightCorner(n, n);
    basis_.jacobianTransposeTimes(q_, traceTimesS, modal);
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) modal(i, j) = modal(j, i) = 0.5 * (modal(i, j) + modal(j, i));
    return M;
}

Eigen::VectorXd InertiaEvaluation::velocityForces(const Eigen::Vector3d& omega) const {
    const int n = n_;
    Eigen::VectorXd b(6 + n);
    const Eigen::Matrix3d W = skew(omega), W2 = W * W;
    const Eigen::Matrix3d& Pi = Pi_;
    Eigen::Matrix3d PiRate;  // ∫rho r rdot^T: s^T P_ij sdot = (P_ji s) . sdot
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) PiRate(i, j) = Ps(j, i).dot(sdot_);
    const Eigen::Matrix3d J = Pi.trace() * Eigen::Matrix3d::Identity() - Pi;
    // sddot_v is zero but in its entries of degree 2 and more (MonomialBasis::velocityProduct):
    // products with it take those columns only.
    const Eigen::Index nonlinear = s_.size() - 1 - n;  // the entries of degree >= 2
    const auto sddotNonlinear = sddotVelocity_.tail(nonlinear);
    // ∫rho r x rddot_v, with rddot_v = Phi sddot_v: component i = ((P_lj - P_jl) s) . sddot_v.
    Eigen::Vector3d rCrossAccel;
    for (int i = 0; i < 3; ++i) rCrossAccel(i) = crossS_[i].tail(nonlinear).dot(sddotNonlinear);
    // Rotation: omega x J omega + 2 ∫rho r x (omega x rdot) + ∫rho r x rddot_v, where
    // ∫rho r x (omega x rdot) = omega tr(PiRate) - PiRate^T omega.
    b.head<3>() = omega.cross(J * omega) +
                  2 * (omega * PiRate.trace() - PiRate.transpose() * omega) + rCrossAccel;
    // Translation: omega x (omega x m c) + 2 omega x ∫rho rdot + ∫rho rddot_v.
    b.segment<3>(3) = W2 * firstMoment() + 2 * W * (inv_.firstMoment * sdot_) +
                      inv_.firstMoment.rightCols(nonlinear) * sddotNonlinear;
    // Elastic: S^T sum_i [P_ii sddot_v + sum_j (W2_ij P_ij s + 2 W_ij P_ij sdot)], where
    // sum_ij W_ij P_ij = sum_i omega_i (P_lj - P_jl) for W = omega~.
    const int Ns = int(s_.size());
    const Eigen::VectorXd crossSdot = inv_.stackedCrossMoments * sdot_;  // nonzero (P_lj - P_jl) sdot
    Eigen::VectorXd projected = inv_.secondMomentTrace.rightCols(nonlinear) * sddotNonlinear;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
            if (!inv_.secondMomentIsZero[i][j]) projected += W2(i, j) * Ps(i, j);
        if (!inv_.secondMomentCrossIsZero[i])
            projected += (2 * omega(i)) * crossSdot.segment(inv_.stackedCross[i] * Ns, Ns);
    }
    b.tail(n) = basis_.jacobianTransposeTimes(q_, projected);
    return b;
}

}  // namespace model
}  // namespace flexbeam
