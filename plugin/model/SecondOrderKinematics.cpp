#include "SecondOrderKinematics.h"

#include "InertiaInvariants.h"

namespace flexbeam {
namespace model {

SectionPose SecondOrderKinematics::sectionPose(double x, const Eigen::VectorXd& q) const {
    const SectionKinematics k = field_.evaluate(x);
    return {k.axis.evaluate(q), k.rotation.evaluate(q), k.directionCosines(q)};
}

Eigen::Matrix<double, 6, Eigen::Dynamic> SecondOrderKinematics::sectionPoseJacobian(
    double x, const Eigen::VectorXd& q) const {
    const SectionKinematics k = field_.evaluate(x);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, q.size());
    J.topRows<3>() = k.rotation.jacobian(q);
    J.bottomRows<3>() = k.axis.jacobian(q);
    return J;
}

Eigen::Vector3d SecondOrderKinematics::materialPoint(double x, double y, double z,
                                                     const Eigen::VectorXd& q) const {
    return field_.evaluate(x).materialPoint(y, z).evaluate(q);
}

Eigen::Matrix<double, 3, Eigen::Dynamic> SecondOrderKinematics::axisCoefficients(double x) const {
    return monomials_.coefficients(field_.evaluate(x).axis);
}

Eigen::VectorXd SecondOrderKinematics::tipPose(const Eigen::VectorXd& q) const {
    return tipPose_.evaluate(q);
}

Eigen::MatrixXd SecondOrderKinematics::tipPoseJacobian(const Eigen::VectorXd& q) const {
    return tipPose_.jacobian(q);
}

InertiaInvariants SecondOrderKinematics::computeInvariants() const {
    return computeInertiaInvariants(mesh_, field_, monomials_);
}

std::vector<GaussPoint> SecondOrderKinematics::loadRule() const {
    // The axis has degree 4 on an element (theory §5.3): 5 points integrate a load of degree 4
    // against it exactly.
    return std::vector<GaussPoint>(gaussLegendre5().begin(), gaussLegendre5().end());
}

}  // namespace model
}  // namespace flexbeam
