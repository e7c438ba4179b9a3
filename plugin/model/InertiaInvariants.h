#ifndef FLEXBEAM_MODEL_INERTIA_INVARIANTS_H_
#define FLEXBEAM_MODEL_INERTIA_INVARIANTS_H_

/** @file
The inertia invariants (docs/theory.md §5): volume integrals of the second-order field computed
once, from which the exact kinetic energy of that field and its equations of motion follow at
run time with no loop over the mesh.

The field is quadratic in qbar, so it is linear in the monomial vector
  s(q) = (1, q_1 .. q_n, q_k q_l for k <= l)          (N_s = 1 + n + n(n+1)/2 entries)
as r(x, y, z; q) = Phi(x, y, z) s(q), Phi being 3 x N_s. Then every volume integral the
dynamics needs is a bilinear form in monomial vectors with the constant matrices
  f    = ∫rho Phi dV                      (3 x N_s)       first moment:  m c = f s
  P_ij = ∫rho Phi_i^T Phi_j dV            (N_s x N_s, i, j = 1..3; P_ji = P_ij^T)
e.g. ∫rho r_i r_j dV = s^T P_ij s. Because the kinetic energy is kept exact for the field (the
only truncation of the model is the field's, eq. 14), the mass matrix ∫rho L^T L dV is a Gram
matrix: positive semi-definite for every q. The linear floating-frame option uses
s = (1, q) only.

The section integrals are exact with the section moments since r is affine in (y, z):
r = a(x) + y b(x) + z c(x), so ∫rho r_i r_j dA needs only the section's mass, first moments
∫rho y, ∫rho z and second moments ∫rho y^2, ∫rho z^2, ∫rho y z about the axis (theory §10.3;
all but the mass and the squares vanish for an untwisted section centred on the axis). */

#include <Eigen/Dense>
#include <array>
#include <utility>

#include "FiniteElementMesh.h"
#include "SecondOrderField.h"

namespace flexbeam {
namespace model {

/** The monomial vector s(q) and its time derivatives (theory §5.2). */
class MonomialBasis {
public:
    MonomialBasis(int n, bool quadratic);
    int size() const { return size_; }
    int numCoordinates() const { return n_; }
    bool isQuadratic() const { return quadratic_; }
    /** Index in s of q_k q_l (k, l in any order). Inline: the products below call it in
    their innermost loops. */
    int quadraticIndex(int k, int l) const {
        if (k > l) std::swap(k, l);
        return 1 + n_ + k * n_ - k * (k - 1) / 2 + (l - k);
    }

    Eigen::VectorXd value(const Eigen::VectorXd& q) const;
    /** S = ds/dq (N_s x n): ds/dt = S qdot. Dense; the products below use its structure. */
    Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const;
    /** S qdot, i.e. ds/dt. */
    Eigen::VectorXd jacobianTimes(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const;
    /** S^T y for y of N_s entries. */
    Eigen::VectorXd jacobianTransposeTimes(const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& y) const;
    /** X S for X with N_s columns (theory §5.2: S = (0 | I | dqq/dq) has two entries per
    quadratic row, so this costs rows(X) n^2 instead of rows(X) N_s n). */
    Eigen::MatrixXd timesJacobian(const Eigen::MatrixXd& X, const Eigen::VectorXd& q) const;
    /** S^T Y for Y with N_s rows, and X S again, into `out` (n x cols(Y), rows(X) x n; a block
    of a larger matrix, say), from S's structure and with no temporaries: the run-time
    evaluation's form. */
    void jacobianTransposeTimes(const Eigen::VectorXd& q, const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                Eigen::Ref<Eigen::MatrixXd> out) const;
    void timesJacobian(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::VectorXd& q,
                       Eigen::Ref<Eigen::MatrixXd> out) const;
    /** The velocity part of d^2 s/dt^2 = (ds/dq) qddot + this: entries 2 qdot_k qdot_l. */
    Eigen::VectorXd velocityProduct(const Eigen::VectorXd& qdot) const;
    /** Column of Phi that a polynomial's coefficients map to: Phi s = p(q). */
    Eigen::Matrix<double, 3, Eigen::Dynamic> coefficients(const QuadraticVector3& p) const;

private:
    int n_, size_;
    bool quadratic_;
};

struct InertiaInvariants {
    double mass = 0;
    Eigen::Matrix<double, 3, Eigen::Dynamic> firstMoment;  ///< f (3 x N_s)
    std::array<std::array<Eigen::MatrixXd, 3>, 3> secondMoment;  ///< P_ij (N_s x N_s)
    /** P_ij identically zero (e.g. the out-of-plane ones of a planar beam's axis terms): the
    run-time evaluation skips its products. */
    std::array<std::array<bool, 3>, 3> secondMomentIsZero{};
    /** Combinations the evaluation contracts (theory §5.2), formed once from P_ij:
    P_11 + P_22 + P_33, so that ∫rho Shat^T Shat = S^T (sum_i P_ii) S, and for (i, j, l) cyclic
    the antisymmetric C_i = P_lj - P_jl, which carries every cross product with r. */
    Eigen::MatrixXd secondMomentTrace;
    std::array<bool, 3> secondMomentCrossIsZero{};  ///< C_i = 0
    /** The nonzero P_ij stacked by rows, so that one product with s gives every P_ij s, and
    likewise the nonzero C_i for their products with sdot. Block b occupies rows
    [b N_s, (b+1) N_s); a zero matrix has the index of the block just past the end. */
    Eigen::MatrixXd stackedSecondMoments, stackedCrossMoments;
    std::array<std::array<int, 3>, 3> stackedSecondMoment{};
    std::array<int, 3> stackedCross{};
};

InertiaInvariants computeInertiaInvariants(const FiniteElementMesh& mesh,
                                           const SecondOrderField& field,
                                           const MonomialBasis& basis);

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_INERTIA_INVARIANTS_H_
