#ifndef FLEXBEAM_SIMBODY_EIGEN_SIMTK_H_
#define FLEXBEAM_SIMBODY_EIGEN_SIMTK_H_

/** @file
Conversions between Simbody's small types and Eigen's: the element computes with Eigen (the
beam model's language) and talks to Simbody in its own types. */

#include <Eigen/Dense>
#include <Simbody.h>

#include "CrossProductMatrix.h"

namespace flexbeam {
namespace internal {

using model::skew;

inline Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
inline SimTK::Vec3 toVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v(0), v(1), v(2)); }

inline Eigen::Matrix3d toEigen(const SimTK::Rotation& R) {
    Eigen::Matrix3d M;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M(i, j) = R.asMat33()(i, j);
    return M;
}

/** The rotation vector (angle times unit axis, angle in [0, pi]) of R: its log map. */
inline SimTK::Vec3 toRotationVector(const SimTK::Rotation& R) {
    const SimTK::Vec4 angleAxis = R.convertRotationToAngleAxis();
    return angleAxis[0] * SimTK::Vec3(angleAxis[1], angleAxis[2], angleAxis[3]);
}

inline Eigen::VectorXd toEigen(const SimTK::Vector& v) {
    Eigen::VectorXd out(v.size());
    for (int i = 0; i < v.size(); ++i) out(i) = v[i];
    return out;
}

}  // namespace internal
}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_EIGEN_SIMTK_H_
