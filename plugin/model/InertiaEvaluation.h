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
b = omega x (omega x r) + 2 omega x rdot + Phi sddot_v. Cost: O(N_s^2 n), independent of the mesh. */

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
    const InertiaInvariants& inv_;
    int n_;
    Eigen::VectorXd s_, sdot_, sddotVelocity_;
    Eigen::MatrixXd S_;  // ds/dq
    // P_ij s and P_ij sdot.
    std::array<std::array<Eigen::VectorXd, 3>, 3> Ps_, Psdot_;
};

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_INERTIA_EVALUATION_H_
