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

#include "FiniteElementMesh.h"
#include "MonomialBasis.h"
#include "PlanarHigherOrderField.h"
#include "SecondOrderField.h"

namespace flexbeam {
namespace model {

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
/** The same for the higher-order planar field (theory §14), `basis` of its order. */
InertiaInvariants computeInertiaInvariants(const FiniteElementMesh& mesh,
                                           const PlanarHigherOrderField& field,
                                           const MonomialBasis& basis);

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_INERTIA_INVARIANTS_H_
