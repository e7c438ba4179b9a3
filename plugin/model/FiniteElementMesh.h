#ifndef FLEXBEAM_MODEL_FINITE_ELEMENT_MESH_H_
#define FLEXBEAM_MODEL_FINITE_ELEMENT_MESH_H_

/** @file
Finite elements for the generalized deformations (u, v, w, phi) of paper eq. 27, 31-32
(docs/theory.md §3). Axial u and twist phi are interpolated linearly, the bending deflections v
and w by Hermite cubics: the strain energy eq. 26 needs u', phi' (C0 suffices) and v'', w''
(C1 needed), and with these choices a tip force, moment, torque or axial load on a uniform
segment is represented exactly, so the Craig-Bampton constraint modes are exact.

Nodal coordinates, root (node 0) clamped and removed:
  Spatial: (u, v, w, phi, theta2, theta3) with theta2 = -w', theta3 = v' (small rotations
           about b2 and b3, so the tip block reads as translation + rotation vector);
  Planar:  (u, v, theta3). */

#include <Eigen/Dense>
#include <vector>

#include "flexbeam/BeamSection.h"
#include "flexbeam/ReductionOptions.h"

namespace flexbeam {
namespace model {

/** The generalized deformations and their x-derivatives at one x, each as a row that multiplies
a coordinate vector (FE nodal coordinates or reduced coordinates). */
struct DeformationRows {
    Eigen::RowVectorXd u, du, v, dv, ddv, dddv, w, dw, ddw, dddw, phi, dphi;

    explicit DeformationRows(int size = 0);
    /** Rows for coordinates q with q_old = T q. */
    DeformationRows transformed(const Eigen::MatrixXd& T) const;
};

class FiniteElementMesh {
public:
    FiniteElementMesh(const BeamDefinition& beam, int elements, BeamVariant variant);

    BeamVariant getVariant() const { return variant_; }
    int getNumElements() const { return int(elementStart_.size()); }
    int getNumDofsPerNode() const { return dofsPerNode_; }
    /** Coordinates of all nodes but the clamped root. */
    int getNumFreeDofs() const { return dofsPerNode_ * getNumElements(); }
    double getLength() const { return length_; }

    double getElementStart(int e) const { return elementStart_[e]; }
    double getElementLength(int e) const { return elementLength_[e]; }
    /** Element containing x in [0, L] (the last one for x = L). */
    int findElement(double x) const;
    /** The section at x in [0, L] (of the segment holding element findElement(x)), and the
    rate at which its properties vary there (zero on a uniform segment). */
    BeamSection sectionAt(double x) const;
    BeamSection sectionRateAt(double x) const;

    /** Free-dof index of local dof i (0 .. 2*dofsPerNode-1) of element e; -1 if clamped. */
    int getGlobalDof(int e, int localDof) const;
    /** Free-dof indices of the tip node, in nodal order. */
    std::vector<int> getTipDofs() const;

    /** Rows over the element's 2*dofsPerNode local coordinates, at x inside element e. */
    DeformationRows evaluateLocal(int e, double x) const;

    /** Consistent mass ∫rho S^T S dV of the linear field (theory §3) and stiffness of eq. 26,
    over the free dofs. */
    const Eigen::MatrixXd& getMassMatrix() const { return mass_; }
    const Eigen::MatrixXd& getStiffnessMatrix() const { return stiffness_; }

private:
    void assemble();
    /** Throws when the beam's frequency scales leave double precision (unit mistakes). */
    void checkFrequencyScales(const BeamDefinition& beam) const;

    BeamVariant variant_;
    int dofsPerNode_;
    double length_ = 0;
    std::vector<double> elementStart_, elementLength_;
    /** The segment each element belongs to, and where that segment starts. */
    std::vector<BeamSegment> elementSegment_;
    std::vector<double> elementSegmentStart_;
    Eigen::MatrixXd mass_, stiffness_;
};

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_FINITE_ELEMENT_MESH_H_
