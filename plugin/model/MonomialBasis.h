#ifndef FLEXBEAM_MODEL_MONOMIAL_BASIS_H_
#define FLEXBEAM_MODEL_MONOMIAL_BASIS_H_

/** @file
The monomials of the reduced coordinates in which the field is linear (docs/theory.md §5.2,
§14.3): r(x, y, z; q) = Phi(x, y, z) s(q). */

#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "QuadraticPolynomial.h"

namespace flexbeam {
namespace model {

/** The monomial vector s(q) and its time derivatives (theory §5.2): every monomial of the n
coordinates of degree <= `degree`, ordered by degree; within degree 2 as quadraticIndex, within
higher degrees by their sorted index tuples. Degree 1 is the linear FFR field's (1, q), degree 2
the second-order field's, degrees 3 to 5 the higher-order planar field's (theory §14). */
class MonomialBasis {
public:
    /** degree >= 1. */
    MonomialBasis(int n, int degree);
    int size() const { return size_; }
    int numCoordinates() const { return n_; }
    int degree() const { return degree_; }
    /** Index in s of q_k q_l (k, l in any order; degree >= 2). Inline: the products below call
    it in their innermost loops. */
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
    quadratic row, so this costs rows(X) n^2 instead of rows(X) N_s n; a monomial of degree d
    has at most d). */
    Eigen::MatrixXd timesJacobian(const Eigen::MatrixXd& X, const Eigen::VectorXd& q) const;
    /** S^T Y for Y with N_s rows, and X S again, into `out` (n x cols(Y), rows(X) x n; a block
    of a larger matrix, say), from S's structure and with no temporaries: the run-time
    evaluation's form. */
    void jacobianTransposeTimes(const Eigen::VectorXd& q,
                                const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                Eigen::Ref<Eigen::MatrixXd> out) const;
    void timesJacobian(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::VectorXd& q,
                       Eigen::Ref<Eigen::MatrixXd> out) const;
    /** The velocity part of d^2 s/dt^2 = (ds/dq) qddot + this, sum_kl d^2 s/dq_k dq_l qdot_k
    qdot_l: 2 qdot_k qdot_l in the quadratic entries (independent of q), and for a monomial of
    degree 3 or more a sum of lower monomials of q times qdot_k qdot_l. Zero in the constant
    and linear entries. */
    Eigen::VectorXd velocityProduct(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const;
    /** Column of Phi that a polynomial's coefficients map to: Phi s = p(q) (its entries beyond
    degree 2 are zero). */
    Eigen::Matrix<double, 3, Eigen::Dynamic> coefficients(const QuadraticVector3& p) const;
    /** The monomials' exponents (size() entries of n): for building a field's coefficients. */
    const std::vector<std::vector<int>>& exponents() const { return exponents_; }
    /** Index of the monomial with these exponents (n entries, sum <= degree). */
    int indexOf(const std::vector<int>& exponent) const;

private:
    /** d m_a / d q_k = coefficient s_lower, for a monomial a of degree >= 3. */
    struct FirstDerivative {
        int coordinate;
        double coefficient;
        int lower;
    };
    /** One term of the velocity part of d^2 m_a/dt^2: coefficient s_lower qdot_k qdot_l, for
    k <= l, the (l, k) term counted in coefficient when k != l. */
    struct SecondDerivative {
        int k, l;
        double coefficient;
        int lower;
    };
    /** Entries of degree >= 3 in s = value(q), given the lower ones already in s. */
    void fillHigherDegrees(const Eigen::VectorXd& q, Eigen::VectorXd& s) const;
    /** f(a, k, d m_a/d q_k) for every monomial a of degree >= 3 and coordinate k it holds, from
    one s = value(q) (nothing without such monomials): the part of S that the structured
    products add to the quadratic one. Defined in the .cpp, its only user. */
    template <class F>
    void forEachHigherDerivative(const Eigen::VectorXd& q, F&& f) const;

    int n_, size_, degree_;
    int higherStart_;  ///< index of the first monomial of degree >= 3 (size_ if none)
    std::vector<std::vector<int>> exponents_;
    // For the monomials of degree >= 3, in index order: their derivatives, [begin, end).
    std::vector<int> firstBegin_, secondBegin_;
    std::vector<FirstDerivative> first_;
    std::vector<SecondDerivative> second_;
};

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_MONOMIAL_BASIS_H_
