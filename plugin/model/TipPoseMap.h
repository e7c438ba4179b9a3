#ifndef FLEXBEAM_MODEL_TIP_POSE_MAP_H_
#define FLEXBEAM_MODEL_TIP_POSE_MAP_H_

/** @file
The physical tip pose as a function of the reduced coordinates (docs/theory.md §4.3):
P(qbar) = qbar_b + h(qbar), h quadratic. The linear part is exactly qbar_b because the tip
node's coordinates are the boundary coordinates and every normal mode vanishes at the tip. */

#include <Eigen/Dense>
#include <vector>

#include "SecondOrderField.h"

namespace flexbeam {
namespace model {

class TipPoseMap {
public:
    TipPoseMap(const SecondOrderField& field, double length, BeamVariant variant);

    /** The same pose in the coordinates of the Simbody mobilizer that carries the tip body
    (theory §4.4): Planar (vartheta3, t1, t2) for MobilizedBody::Planar; Spatial body-fixed
    X-Y-Z angles then translation for MobilizedBody::Bushing, whose rotation agrees with
    exp(vartheta~) to second order. */
    TipPoseMap inMobilizerCoordinates(BeamVariant variant) const;

    int getNumBoundary() const { return int(linear_.rows()); }
    Eigen::VectorXd evaluate(const Eigen::VectorXd& q) const;
    Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const;
    /** d^2 P_j/dq^2 = 2 Q_j. */
    Eigen::MatrixXd hessian(int j) const { return 2 * quadratic_[j]; }
    /** (qdot^T H_j qdot)_j: the second derivative of P along a motion with qddot = 0. */
    Eigen::VectorXd curvature(const Eigen::VectorXd& qdot) const;
    /** qbar_b with P(qbar_b, qbar_n) = pose (Newton). */
    Eigen::VectorXd solveBoundary(const Eigen::VectorXd& pose, const Eigen::VectorXd& modes) const;

private:
    TipPoseMap() = default;
    Eigen::MatrixXd linear_;                // nb x n
    std::vector<Eigen::MatrixXd> quadratic_;  // nb of n x n
};

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_TIP_POSE_MAP_H_
