#ifndef FLEXBEAM_MODEL_TIP_POSE_MAP_H_
#define FLEXBEAM_MODEL_TIP_POSE_MAP_H_

/** @file
The physical tip pose as a function of the reduced coordinates (docs/theory.md §4.3):
P(qbar) = qbar_b + h(qbar), h quadratic. The linear part is exactly qbar_b because the tip
node's coordinates are the boundary coordinates and every normal mode vanishes at the tip; in
the cantilever-mode basis (no boundary coordinates) it is the modes' tip displacement, and the
map is evaluated but never inverted. getNumBoundary() is the number of pose components (6 or
3), whatever the number of boundary coordinates. */

#include <Eigen/Dense>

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
    Eigen::MatrixXd hessian(int j) const;
    /** (qdot^T H_j qdot)_j: the second derivative of P along a motion with qddot = 0. */
    Eigen::VectorXd curvature(const Eigen::VectorXd& qdot) const;
    /** qbar_b with P(qbar_b, qbar_n) = pose (Newton on qbar_b alone). */
    Eigen::VectorXd solveBoundary(const Eigen::VectorXd& pose, const Eigen::VectorXd& modes) const;

private:
    TipPoseMap() = default;
    /** solveBoundary for NB boundary coordinates; false if it did not converge. */
    template <int NB>
    bool solveBoundaryFixed(const Eigen::VectorXd& pose, const Eigen::VectorXd& modes,
                            Eigen::VectorXd& boundary) const;
    /** Q_j, block j of the stacked quadratic forms. */
    Eigen::Block<const Eigen::MatrixXd> quadratic(int j) const {
        return quadratic_.middleRows(j * size(), size());
    }
    Eigen::Block<Eigen::MatrixXd> updQuadratic(int j) {
        return quadratic_.middleRows(j * size(), size());
    }
    int size() const { return int(linear_.cols()); }

    Eigen::MatrixXd linear_;     // nb x n
    Eigen::MatrixXd quadratic_;  // (nb n) x n: Q_1 .. Q_nb (symmetric) stacked, so that one
                                 // product with q gives every Q_j q
};

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_TIP_POSE_MAP_H_
