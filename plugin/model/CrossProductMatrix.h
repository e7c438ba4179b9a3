#ifndef FLEXBEAM_MODEL_CROSS_PRODUCT_MATRIX_H_
#define FLEXBEAM_MODEL_CROSS_PRODUCT_MATRIX_H_

#include <Eigen/Dense>

namespace flexbeam {
namespace model {

/** The cross-product matrix: skew(a) b = a x b (the tilde of docs/theory.md). */
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
    Eigen::Matrix3d S;
    S << 0, -a(2), a(1), a(2), 0, -a(0), -a(1), a(0), 0;
    return S;
}

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_CROSS_PRODUCT_MATRIX_H_
