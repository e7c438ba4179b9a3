#ifndef FLEXBEAM_MODEL_REDUCED_BEAM_IMPL_H_
#define FLEXBEAM_MODEL_REDUCED_BEAM_IMPL_H_

/** @file
What a ReducedBeam holds: the mesh it was built from, the Craig-Bampton basis, the second-order
field (and, with ReductionOptions::fieldOrder > 2, the planar field of that order), its
invariants and the tip map. Only construction touches the mesh; run-time evaluation uses the
invariants alone. */

#include <memory>
#include <vector>

#include "CraigBampton.h"
#include "FiniteElementMesh.h"
#include "InertiaInvariants.h"
#include "PlanarHigherOrderField.h"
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
    model::SecondOrderField field;  // refers to mesh
    model::MonomialBasis monomials;
    /** With ReductionOptions::fieldOrder > 2 the field of that order (refers to mesh, field
    and monomials): the invariants, the sections and the tip come from it, and field serves
    for its deformation rows only. */
    std::unique_ptr<const model::PlanarHigherOrderField> higherOrderField;
    model::InertiaInvariants invariants;
    model::TipPoseMap tipPose;
    model::TipPoseMap mobilizerTipPose;  // tipPose in the tip mobilizer's coordinates
    /** The axis r_a = Phi_a s(q) at 5 Gauss points per element, and its integral. */
    struct AxisSample {
        double x, weight;
        Eigen::Matrix<double, 3, Eigen::Dynamic> Phi;
    };
    std::vector<AxisSample> axisSamples;
    Eigen::Matrix<double, 3, Eigen::Dynamic> axisIntegral;
    Eigen::MatrixXd modalMass;  // ∫rho S^T S: the elastic block of M at qbar = 0
    Eigen::MatrixXd damping;
    /** The axis r_a = Phi s(q) at x, from whichever field the beam has. */
    Eigen::Matrix<double, 3, Eigen::Dynamic> axisCoefficients(double x) const;
    bool undamped = true;  // damping is exactly zero: its product is skipped
};

}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_REDUCED_BEAM_IMPL_H_
