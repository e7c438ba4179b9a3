#ifndef FLEXBEAM_MODEL_REDUCED_BEAM_IMPL_H_
#define FLEXBEAM_MODEL_REDUCED_BEAM_IMPL_H_

/** @file
What a ReducedBeam holds: the mesh it was built from, the reduction basis, the second-order
field's deformation rows, the field of the beam's order as a FieldKinematics (the second-order
field, or with ReductionOptions::fieldOrder > 2 the planar field of that order), its invariants
and the tip map. Only construction touches the mesh; run-time evaluation uses the
invariants alone. */

#include <memory>
#include <vector>

#include "CraigBampton.h"
#include "FieldKinematics.h"
#include "FiniteElementMesh.h"
#include "InertiaInvariants.h"
#include "MonomialBasis.h"
#include "SecondOrderField.h"
#include "TipPoseMap.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {

class ReducedBeam::Impl {
public:
    Impl(const BeamDefinition& beam, const ReductionOptions& options);
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    ReductionOptions options;
    BeamDefinition definition;
    model::FiniteElementMesh mesh;
    model::BoundaryFirstBasis basis;
    /** The second-order field (refers to mesh): its deformation rows serve every order (the
    strains, the loads), its polynomials the orders 1 and 2. */
    model::SecondOrderField field;
    model::MonomialBasis monomials;
    /** The second-order tip map, which a tip body rides on (fieldOrder <= 2). */
    model::TipPoseMap tipPose;
    model::TipPoseMap mobilizerTipPose;  // tipPose in the tip mobilizer's coordinates
    /** The field of the beam's order (refers to mesh, field, monomials and tipPose): the
    sections, material points, tip, axis and invariants come from it. */
    std::unique_ptr<const model::FieldKinematics> kinematics;
    model::InertiaInvariants invariants;
    /** The axis r_a = Phi_a s(q) at 5 Gauss points per element, and its integral. */
    struct AxisSample {
        double x, weight;
        Eigen::Matrix<double, 3, Eigen::Dynamic> Phi;
    };
    std::vector<AxisSample> axisSamples;
    Eigen::Matrix<double, 3, Eigen::Dynamic> axisIntegral;
    Eigen::MatrixXd modalMass;  // ∫rho S^T S: the elastic block of M at qbar = 0
    Eigen::MatrixXd damping;
    bool undamped = true;  // damping is exactly zero: its product is skipped
};

}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_REDUCED_BEAM_IMPL_H_
