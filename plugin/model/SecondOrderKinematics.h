#ifndef FLEXBEAM_MODEL_SECOND_ORDER_KINEMATICS_H_
#define FLEXBEAM_MODEL_SECOND_ORDER_KINEMATICS_H_

/** @file
FieldKinematics of the paper's second-order field and of the linear model (fieldOrder 2 and 1):
SecondOrderField's polynomials, its tip map and its invariants. */

#include "FieldKinematics.h"
#include "FiniteElementMesh.h"
#include "MonomialBasis.h"
#include "SecondOrderField.h"
#include "TipPoseMap.h"

namespace flexbeam {
namespace model {

class SecondOrderKinematics final : public FieldKinematics {
public:
    /** Refers to its arguments, which must outlive it. */
    SecondOrderKinematics(const FiniteElementMesh& mesh, const SecondOrderField& field,
                          const MonomialBasis& monomials, const TipPoseMap& tipPose)
        : mesh_(mesh), field_(field), monomials_(monomials), tipPose_(tipPose) {}

    SectionPose sectionPose(double x, const Eigen::VectorXd& q) const override;
    Eigen::Matrix<double, 6, Eigen::Dynamic> sectionPoseJacobian(
        double x, const Eigen::VectorXd& q) const override;
    Eigen::Vector3d materialPoint(double x, double y, double z,
                                  const Eigen::VectorXd& q) const override;
    Eigen::Matrix<double, 3, Eigen::Dynamic> axisCoefficients(double x) const override;
    Eigen::VectorXd tipPose(const Eigen::VectorXd& q) const override;
    Eigen::MatrixXd tipPoseJacobian(const Eigen::VectorXd& q) const override;
    InertiaInvariants computeInvariants() const override;
    std::vector<GaussPoint> loadRule() const override;

private:
    const FiniteElementMesh& mesh_;
    const SecondOrderField& field_;
    const MonomialBasis& monomials_;
    const TipPoseMap& tipPose_;
};

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_SECOND_ORDER_KINEMATICS_H_
