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

/** A part of an element within one beam segment: the section varies linearly over it, so an
integral of section properties over the element takes a Gauss rule on each part. */
struct ElementPiece {
    double start, length;
    int segment;
};

/** A point of a Gauss rule over an element: where, its weight [m], the segment holding it. */
struct SectionPoint {
    double x, weight;
    int segment;
};

/** Nodes sit at the segment boundaries, elements spread over each segment by its length,
except where a boundary would leave a sliver (closer than kSliverFraction of an element's
nominal length L/elements to the previous node or the tip): such a boundary gets no node, and
the element across it integrates each segment over its own part (getPieces). An element on a
sliver is stiffer than the rest by (nominal/sliver)^3, and the eigensolution loses that much
precision: with stations 1e-6 m apart the lowest frequency came out 1e-6 rad/s, and an element
1.6e-3 of the others already put it 1.5e-4 off (test_station_table_defects). Folding the sliver
costs that element only the exactness of its cubics across a step in the properties over under
a tenth of its length (where the properties are continuous, as between stations, nothing). */
class FiniteElementMesh {
public:
    static constexpr double kSliverFraction = 0.1;

    FiniteElementMesh(const BeamDefinition& beam, int elements, BeamVariant variant);

    BeamVariant getVariant() const { return variant_; }
    int getNumElements() const { return int(elementStart_.size()); }
    int getNumDofsPerNode() const { return dofsPerNode_; }
    /** Coordinates of all nodes but the clamped root. */
    int getNumFreeDofs() const { return dofsPerNode_ * getNumElements(); }
    double getLength() const { return length_; }

    double getElementStart(int e) const { return elementStart_[e]; }
    double getElementLength(int e) const { return elementLength_[e]; }
    /** The parts of element e in each segment it spans, in order (one part, the whole element,
    unless a sliver segment was folded into it). */
    const std::vector<ElementPiece>& getPieces(int e) const { return elementPieces_[e]; }
    /** `rule` (GaussPoints on [0, 1]) on each piece of element e: integrals of section
    properties over the element (exact where the rule is, segment by segment). */
    template <class Rule>
    std::vector<SectionPoint> sectionQuadrature(int e, const Rule& rule) const {
        std::vector<SectionPoint> points;
        for (const ElementPiece& p : elementPieces_[e])
            for (const auto& g : rule)
                points.push_back({p.start + g.xi * p.length, g.weight * p.length, p.segment});
        return points;
    }
    /** The section at such a point, from its own segment. */
    BeamSection sectionAt(const SectionPoint& p) const {
        return segments_[p.segment].sectionAt(p.x - segmentStart_[p.segment]);
    }
    /** Element containing x in [0, L] (the last one for x = L). */
    int findElement(double x) const;
    /** The section at x in [0, L] (at a segment boundary, the next segment's), and the rate
    at which its properties vary there (zero on a uniform segment). */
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
    void placeElements(const BeamDefinition& beam, int elements);
    int findSegment(double x) const;
    void assemble();
    /** Throws when the beam's frequency scales leave double precision (unit mistakes). */
    void checkFrequencyScales(const BeamDefinition& beam) const;

    BeamVariant variant_;
    int dofsPerNode_;
    double length_ = 0;
    std::vector<double> elementStart_, elementLength_;
    std::vector<std::vector<ElementPiece>> elementPieces_;
    /** The beam's segments and where each starts. */
    std::vector<BeamSegment> segments_;
    std::vector<double> segmentStart_;
    Eigen::MatrixXd mass_, stiffness_;
};

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_FINITE_ELEMENT_MESH_H_
