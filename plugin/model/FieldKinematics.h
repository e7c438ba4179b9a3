#ifndef FLEXBEAM_MODEL_FIELD_KINEMATICS_H_
#define FLEXBEAM_MODEL_FIELD_KINEMATICS_H_

/** @file
The beam's deformation field as ReducedBeam observes it, one interface for every field order
(ReductionOptions::fieldOrder): the paper's second-order field and the linear model
(SecondOrderKinematics, docs/theory.md §2), and the planar inextensible field beyond second
order (PlanarHigherOrderField, §14). Each gives the deformed sections, material points and tip,
the axis as coefficients over the monomials of its MonomialBasis, and its inertia invariants;
everything else ReducedBeam computes (mass matrix, forces, loads) is written once over those. */

#include <Eigen/Dense>
#include <vector>

#include "GaussQuadrature.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace model {

struct InertiaInvariants;

class FieldKinematics {
public:
    virtual ~FieldKinematics() = default;

    /** The deformed section at x in [0, L]. */
    virtual SectionPose sectionPose(double x, const Eigen::VectorXd& q) const = 0;
    /** d(rotation vector, position)/dq of sectionPose (6 x n). */
    virtual Eigen::Matrix<double, 6, Eigen::Dynamic> sectionPoseJacobian(
        double x, const Eigen::VectorXd& q) const = 0;
    /** Place of material point (x, y, z) in the beam frame. */
    virtual Eigen::Vector3d materialPoint(double x, double y, double z,
                                          const Eigen::VectorXd& q) const = 0;
    /** The axis point r_a = Phi s(q) at x: Phi over the monomials s. */
    virtual Eigen::Matrix<double, 3, Eigen::Dynamic> axisCoefficients(double x) const = 0;
    /** The physical tip pose P(q) (ReducedBeam::calcTipPose) and its Jacobian. */
    virtual Eigen::VectorXd tipPose(const Eigen::VectorXd& q) const = 0;
    virtual Eigen::MatrixXd tipPoseJacobian(const Eigen::VectorXd& q) const = 0;
    /** Every inertia invariant of the field (theory §5), by a quadrature exact for it. */
    virtual InertiaInvariants computeInvariants() const = 0;
    /** Gauss points per element for a distributed load (exact for loads polynomial of degree 4
    at second order; of degree 2 at least beyond, theory §14). */
    virtual std::vector<GaussPoint> loadRule() const = 0;
};

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_FIELD_KINEMATICS_H_
