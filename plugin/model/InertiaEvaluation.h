#ifndef FLEXBEAM_MODEL_INERTIA_EVALUATION_H_
#define FLEXBEAM_MODEL_INERTIA_EVALUATION_H_

/** @file
Run-time evaluation of the beam's inertia from the invariants (docs/theory.md §6), at one
(q, qdot). The equations are d'Alembert's principle projected on the virtual displacements
delta p = delta x_O + delta phi x r + Shat delta q of the field r = Phi s(q):
  ∫rho L^T pddot dV = applied,   L = [-r~, I, Shat],
  pddot = a + alpha x r + omega x (omega x r) + 2 omega x rdot + rddot,
which are Lagrange's (Kirchhoff's for the frame) equations of T = 1/2 ∫rho |pdot|^2 dV. The mass
matrix is ∫rho L^T L and the velocity terms are ∫rho L^T b with
b = omega x (omega x r) + 2 omega x rdot + Phi sddot_v. Cost: 13 products of an N_s x N_s
invariant with a vector plus O(N_s n^2) for the products with S = ds/dq, which are formed from
S's structure and never densely (theory §5.2); independent of the mesh. */

#include <Eigen/Dense>

#include "InertiaInvariants.h"

namespace flexbeam {
namespace model {

class InertiaEvaluation {
public:
    InertiaEvaluation(const InertiaInvariants& invariants, const MonomialBasis& basis,
                      const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);

    /** m c: first mass moment about the frame origin, in the frame. */
    Eigen::Vector3d firstMoment() const { return inv_.firstMoment * s_; }
    /** ∫rho L^T L, (6+n) x (6+n), ordered (omega, v, q). */
    Eigen::MatrixXd massMatrix() const;
    /** ∫rho L^T b: the forces that the velocities demand, same ordering. */
    Eigen::VectorXd velocityForces(const Eigen::Vector3d& omega) const;

private:
    /** P_ij s: a block of stackedS_, whose last block is zero (for P_ij = 0). */
    Eigen::VectorBlock<const Eigen::VectorXd> Ps(int i, int j) const {
        return stackedS_.segment(inv_.stackedSecondMoment[i][j] * s_.size(), s_.size());
    }

    const InertiaInvariants& inv_;
    const MonomialBasis& basis_;
    int n_;
    Eigen::VectorXd q_, s_, sdot_, sddotVelocity_;
    Eigen::VectorXd stackedS_;               // stackedSecondMoments s, then N_s zeros
    std::array<Eigen::VectorXd, 3> crossS_;  // (P_lj - P_jl) s, (i, j, l) cyclic
    Eigen::Matrix3d Pi_;                     // ∫rho r r^T, the second moment of mass
};

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_INERTIA_EVALUATION_H_
