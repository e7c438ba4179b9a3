#include "MonomialBasis.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace flexbeam {
namespace model {

MonomialBasis::MonomialBasis(int n, int degree) : n_(n), degree_(degree) {
    if (n < 0 || degree < 1)
        throw std::invalid_argument("MonomialBasis: needs n >= 0 and degree >= 1 (got n = " +
                                    std::to_string(n) + ", degree " + std::to_string(degree) +
                                    ")");
    // Degree by degree, each as its nondecreasing index tuples in lexicographic order: for
    // degree 2 that is quadraticIndex's order.
    std::map<std::vector<int>, int> index;
    const auto add = [&](const std::vector<int>& exponent) {
        index[exponent] = int(exponents_.size());
        exponents_.push_back(exponent);
    };
    add(std::vector<int>(n, 0));
    for (int d = 1; n > 0 && d <= degree; ++d) {  // no coordinates: the constant alone
        std::vector<int> tuple(d, 0);
        while (true) {
            std::vector<int> exponent(n, 0);
            for (int k : tuple) ++exponent[k];
            add(exponent);
            // The next nondecreasing tuple: raise the last entry that can rise, reset the rest.
            int i = d - 1;
            while (i >= 0 && tuple[i] == n - 1) --i;
            if (i < 0) break;
            ++tuple[i];
            for (int j = i + 1; j < d; ++j) tuple[j] = tuple[i];
        }
    }
    size_ = int(exponents_.size());
    higherStart_ = degree >= 3 ? 1 + n + n * (n + 1) / 2 : size_;
    for (int a = higherStart_; a < size_; ++a) {
        firstBegin_.push_back(int(first_.size()));
        secondBegin_.push_back(int(second_.size()));
        const std::vector<int>& alpha = exponents_[a];
        for (int k = 0; k < n; ++k) {
            if (alpha[k] == 0) continue;
            std::vector<int> lower = alpha;
            --lower[k];
            first_.push_back({k, double(alpha[k]), index.at(lower)});
            for (int l = k; l < n; ++l) {
                if (lower[l] == 0) continue;
                std::vector<int> lower2 = lower;
                --lower2[l];
                // d2/dq_k dq_l q^alpha = alpha_k (alpha_l - delta_kl) q^(alpha - e_k - e_l),
                // counted twice for k != l (the (l, k) term).
                const double c = double(alpha[k]) * lower[l] * (k == l ? 1 : 2);
                second_.push_back({k, l, c, index.at(lower2)});
            }
        }
    }
    firstBegin_.push_back(int(first_.size()));
    secondBegin_.push_back(int(second_.size()));
}

int MonomialBasis::indexOf(const std::vector<int>& exponent) const {
    const auto found = std::find(exponents_.begin(), exponents_.end(), exponent);
    if (found == exponents_.end())
        throw std::invalid_argument("MonomialBasis::indexOf: no such monomial");
    return int(found - exponents_.begin());
}

void MonomialBasis::fillHigherDegrees(const Eigen::VectorXd& q, Eigen::VectorXd& s) const {
    // m = q_k (m / q_k) for the first coordinate it contains: its lower monomial comes first.
    for (int a = higherStart_; a < size_; ++a) {
        const FirstDerivative& d = first_[firstBegin_[a - higherStart_]];
        s(a) = q(d.coordinate) * s(d.lower);
    }
}

template <class F>
void MonomialBasis::forEachHigherDerivative(const Eigen::VectorXd& q, F&& f) const {
    if (higherStart_ == size_) return;
    const Eigen::VectorXd s = value(q);
    for (int a = higherStart_; a < size_; ++a)
        for (int i = firstBegin_[a - higherStart_]; i < firstBegin_[a - higherStart_ + 1]; ++i)
            f(a, first_[i].coordinate, first_[i].coefficient * s(first_[i].lower));
}

Eigen::VectorXd MonomialBasis::value(const Eigen::VectorXd& q) const {
    Eigen::VectorXd s(size_);
    s(0) = 1;
    s.segment(1, n_) = q;
    if (degree_ >= 2)
        for (int k = 0; k < n_; ++k)
            for (int l = k; l < n_; ++l) s(quadraticIndex(k, l)) = q(k) * q(l);
    fillHigherDegrees(q, s);
    return s;
}

Eigen::MatrixXd MonomialBasis::jacobian(const Eigen::VectorXd& q) const {
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(size_, n_);
    S.middleRows(1, n_).setIdentity();
    if (degree_ >= 2)
        for (int k = 0; k < n_; ++k)
            for (int l = k; l < n_; ++l) {  // d(q_k q_l) = q_l dq_k + q_k dq_l
                S(quadraticIndex(k, l), k) += q(l);
                S(quadraticIndex(k, l), l) += q(k);
            }
    forEachHigherDerivative(q, [&](int a, int k, double d) { S(a, k) = d; });
    return S;
}

// Column c of S: a unit entry at q_c, q_k at q_k q_c (k != c) and 2 q_c at q_c q_c.
Eigen::VectorXd MonomialBasis::jacobianTimes(const Eigen::VectorXd& q,
                                             const Eigen::VectorXd& qdot) const {
    Eigen::VectorXd sdot = Eigen::VectorXd::Zero(size_);
    sdot.segment(1, n_) = qdot;
    if (degree_ >= 2)
        for (int k = 0; k < n_; ++k)
            for (int l = k; l < n_; ++l)
                sdot(quadraticIndex(k, l)) = q(l) * qdot(k) + q(k) * qdot(l);
    forEachHigherDerivative(q, [&](int a, int k, double d) { sdot(a) += d * qdot(k); });
    return sdot;
}

void MonomialBasis::jacobianTransposeTimes(const Eigen::VectorXd& q,
                                           const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                           Eigen::Ref<Eigen::MatrixXd> out) const {
    out = Y.middleRows(1, n_);
    if (degree_ >= 2)
        for (int k = 0; k < n_; ++k)
            for (int l = k; l < n_; ++l) {
                const auto row = Y.row(quadraticIndex(k, l));
                out.row(k) += q(l) * row;
                out.row(l) += q(k) * row;
            }
    forEachHigherDerivative(q, [&](int a, int k, double d) { out.row(k) += d * Y.row(a); });
}

Eigen::VectorXd MonomialBasis::jacobianTransposeTimes(const Eigen::VectorXd& q,
                                                      const Eigen::VectorXd& y) const {
    Eigen::VectorXd out = y.segment(1, n_);
    if (degree_ >= 2)
        for (int k = 0; k < n_; ++k)
            for (int l = k; l < n_; ++l) {
                const double yk = y(quadraticIndex(k, l));
                out(k) += q(l) * yk;
                out(l) += q(k) * yk;
            }
    forEachHigherDerivative(q, [&](int a, int k, double d) { out(k) += d * y(a); });
    return out;
}

void MonomialBasis::timesJacobian(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                  const Eigen::VectorXd& q, Eigen::Ref<Eigen::MatrixXd> out) const {
    out = X.middleCols(1, n_);
    if (degree_ < 2) return;
    // Plain column loops: the columns are short and there are n(n+1) of them, so per-call
    // overhead, not arithmetic, would dominate an expression per column.
    const Eigen::Index rows = X.rows();
    for (int k = 0; k < n_; ++k)
        for (int l = k; l < n_; ++l) {
            const double* column = X.col(quadraticIndex(k, l)).data();
            double* outK = out.col(k).data();
            double* outL = out.col(l).data();
            const double qk = q(k), ql = q(l);
            for (Eigen::Index r = 0; r < rows; ++r) outK[r] += ql * column[r];
            for (Eigen::Index r = 0; r < rows; ++r) outL[r] += qk * column[r];
        }
    forEachHigherDerivative(q, [&](int a, int k, double d) {
        const double* column = X.col(a).data();
        double* outK = out.col(k).data();
        for (Eigen::Index r = 0; r < rows; ++r) outK[r] += d * column[r];
    });
}

Eigen::MatrixXd MonomialBasis::timesJacobian(const Eigen::MatrixXd& X,
                                             const Eigen::VectorXd& q) const {
    Eigen::MatrixXd out(X.rows(), n_);
    timesJacobian(X, q, out);
    return out;
}

Eigen::VectorXd MonomialBasis::velocityProduct(const Eigen::VectorXd& q,
                                               const Eigen::VectorXd& qdot) const {
    Eigen::VectorXd a = Eigen::VectorXd::Zero(size_);
    if (degree_ >= 2)
        for (int k = 0; k < n_; ++k)
            for (int l = k; l < n_; ++l) a(quadraticIndex(k, l)) = 2 * qdot(k) * qdot(l);
    if (higherStart_ < size_) {
        const Eigen::VectorXd s = value(q);
        for (int m = higherStart_; m < size_; ++m)
            for (int i = secondBegin_[m - higherStart_]; i < secondBegin_[m - higherStart_ + 1];
                 ++i) {
                const SecondDerivative& d = second_[i];
                a(m) += d.coefficient * s(d.lower) * qdot(d.k) * qdot(d.l);
            }
    }
    return a;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> MonomialBasis::coefficients(
    const QuadraticVector3& p) const {
    Eigen::Matrix<double, 3, Eigen::Dynamic> Phi = Eigen::MatrixXd::Zero(3, size_);
    Phi.col(0) = p.constant;
    Phi.middleCols(1, n_) = p.linear;
    if (degree_ >= 2)
        for (int k = 0; k < n_; ++k)
            for (int l = k; l < n_; ++l)  // q^T Q q = sum_k Q_kk q_k^2 + 2 sum_{k<l} Q_kl q_k q_l
                Phi.col(quadraticIndex(k, l)) = (k == l ? 1.0 : 2.0) * p.quadraticColumn(k, l);
    return Phi;
}

}  // namespace model
}  // namespace flexbeam
