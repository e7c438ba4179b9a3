#ifndef FLEXBEAM_MODEL_REFERENCE_SECTION_H_
#define FLEXBEAM_MODEL_REFERENCE_SECTION_H_

/** @file
A BeamSection's properties in the reference axes b2, b3 (y, z) of the beam frame, where the
field, the finite elements and the invariants work (docs/theory.md §10.1). The principal axes
p2, p3 are b2, b3 turned by the twist beta about b1, so a principal coordinate pair (eta, zeta)
about the mass centroid is
    y = e_y + c eta - s zeta,   z = e_z + s eta + c zeta,    c = cos beta, s = sin beta,
with the centroid e = (e_y, e_z) = R(beta) (centroidOffset2, centroidOffset3). */

#include <Eigen/Dense>

#include "flexbeam/BeamSection.h"

namespace flexbeam {
namespace model {

struct ReferenceSection {
    double axialStiffness = 0, torsionalStiffness = 0;
    /** D (2 x 2): the bending moments (M2, M3) = D (kappa2, kappa3), kappa2 = -w'',
    kappa3 = v'' (about b2, b3): R(beta) diag(EI2, EI3) R(beta)^T. */
    Eigen::Matrix2d bendingStiffness = Eigen::Matrix2d::Zero();
    double massPerLength = 0;
    double firstMomentY = 0, firstMomentZ = 0;  ///< ∫rho y dA, ∫rho z dA
    /** ∫rho y^2, ∫rho z^2, ∫rho y z dA about the axis (parallel-axis terms included). */
    double secondMomentYY = 0, secondMomentZZ = 0, secondMomentYZ = 0;
};

ReferenceSection toReferenceAxes(const BeamSection& section);

/** dD/dx along a segment whose properties vary at `rate` (BeamSegment::sectionRate). */
Eigen::Matrix2d bendingStiffnessRate(const BeamSection& section, const BeamSection& rate);

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_REFERENCE_SECTION_H_
