#ifndef FLEXBEAM_MODEL_QUADRATIC_POLYNOMIAL_H_
#define FLEXBEAM_MODEL_QUADRATIC_POLYNOMIAL_H_

/** @file
Vector-valued polynomials of degree <= 2 in the reduced coordinates qbar: the second-order
field and the tip pose are of this form, with coefficients fixed once by quadrature. */

#include <Eigen/Dense>
#include <array>

namespace flexbeam {
namespace model {

/** p(q) = constant + linear q + (q^T quadratic[i] q)_i, quadratic[i] symmetric. */
struct QuadraticVector3 {
    Eigen::Vector3d constant = Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 3, Eigen::Dynamic> linear;
    std::array<Eigen::MatrixXd, 3> quadratic;

    explicit QuadraticVector3(int n = 0) {
        linear.setZero(3, n);
        for (auto& Q : quadratic) Q.setZero(n, n);
    }
    int size() const { return int(linear.cols()); }

    Eigen::Vector3d evaluate(const Eigen::VectorXd& q) const {
        Eigen::Vector3d p = constant + linear * q;
        for (int i = 0; i < 3; ++i) p(i) += q.dot(quadratic[i] * q);
        return p;
    }
    /** dp/dq (3 x n) = linear + 2 (q^T quadratic[i])_i. */
    Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian(const Eigen::VectorXd& q) const {
        Eigen::Matrix<double, 3, Eigen::Dynamic> J = linear;
        for (int i = 0; i < 3; ++i) J.row(i) += 2 * (quadratic[i] * q).transpose();
        return J;
    }
    /** The coefficient vector of q_k q_l (k, l symmetric). */
    Eigen::Vector3d quadraticColumn(int k, int l) const {
        return {quadratic[0](k, l), quadratic[1](k, l), quadratic[2](k, l)};
    }
    QuadraticVector3& operator+=(const QuadraticVector3& o) {
        constant += o.constant, linear += o.linear;
        for (int i = 0; i < 3; ++i) quadratic[i] += o.quadratic[i];
        return *this;
    }
    QuadraticVector3& operator*=(double s) {
        constant *= s, linear *= s;
        for (auto& Q : quadratic) Q *= s;
        return *this;
    }
};

/** Symmetric part of the bilinear form a^T b (rows a, b): q^T result q = (a q)(b q). */
inline Eigen::MatrixXd symmetricProduct(const Eigen::RowVectorXd& a, const Eigen::RowVectorXd& b) {
    return 0.5 * (a.transpose() * b + b.transpose() * a);
}

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_QUADRATIC_POLYNOMIAL_H_
