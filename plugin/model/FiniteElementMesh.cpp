#include "FiniteElementMesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "GaussQuadrature.h"
#include "NumberText.h"
#include "ReferenceSection.h"

namespace flexbeam {
namespace model {
namespace {

/** Elements per interval between nodes at segment boundaries: proportional to the interval's
length, at least one each, summing to total (largest-remainder rounding). */
std::vector<int> distributeElements(const std::vector<double>& intervals, double length,
                                    int total) {
    const int count = int(intervals.size());
    if (total < count)
        throw std::invalid_argument(
            "ReductionOptions.elements must be >= the number of beam segments (" +
            std::to_string(count) + ", not counting those shorter than " +
            toText(FiniteElementMesh::kSliverFraction) +
            " of an element, which share their neighbour's); got " + std::to_string(total));
    std::vector<int> elements(count);
    std::vector<double> remainder(count);
    for (int s = 0; s < count; ++s) {
        const double ideal = total * intervals[s] / length;
        elements[s] = std::max(1, int(std::floor(ideal)));
        remainder[s] = ideal - elements[s];
    }
    int assigned = std::accumulate(elements.begin(), elements.end(), 0);
    while (assigned < total) {
        const int s = int(std::max_element(remainder.begin(), remainder.end()) - remainder.begin());
        ++elements[s], remainder[s] -= 1, ++assigned;
    }
    while (assigned > total) {  // only when the at-least-one rule overshot
        int s = -1;
        for (int i = 0; i < count; ++i)
            if (elements[i] > 1 && (s < 0 || remainder[i] < remainder[s])) s = i;
        --elements[s], remainder[s] += 1, --assigned;
    }
    return elements;
}

// Hermite cubics on xi in [0,1] and their xi-derivatives: H1, H2 (slope at a), H3, H4 (slope at b).
struct Hermite {
    double h[4], d1[4], d2[4], d3[4];
    explicit Hermite(double xi) {
        const double x2 = xi * xi, x3 = x2 * xi;
        h[0] = 1 - 3 * x2 + 2 * x3;  h[1] = xi - 2 * x2 + x3;
        h[2] = 3 * x2 - 2 * x3;      h[3] = -x2 + x3;
        d1[0] = -6 * xi + 6 * x2;    d1[1] = 1 - 4 * xi + 3 * x2;
        d1[2] = 6 * xi - 6 * x2;     d1[3] = -2 * xi + 3 * x2;
        d2[0] = -6 + 12 * xi;        d2[1] = -4 + 6 * xi;
        d2[2] = 6 - 12 * xi;         d2[3] = -2 + 6 * xi;
        d3[0] = 12, d3[1] = 6, d3[2] = -12, d3[3] = 6;
    }
};

// Local nodal dof of each field (node a; node b adds dofsPerNode).
struct NodalLayout {
    int u, v, w, phi, theta2, theta3;  // -1: field absent in this variant
};

NodalLayout layoutOf(BeamVariant variant) {
    if (variant == BeamVariant::Spatial) return {0, 1, 2, 3, 4, 5};
    return {0, 1, -1, -1, -1, 2};
}

}  // namespace

DeformationRows::DeformationRows(int size) {
    for (Eigen::RowVectorXd* r : {&u, &du, &v, &dv, &ddv, &dddv, &w, &dw, &ddw, &dddw, &phi, &dphi})
        r->setZero(size);
}

DeformationRows DeformationRows::transformed(const Eigen::MatrixXd& T) const {
    DeformationRows out(0);
    out.u = u * T, out.du = du * T, out.v = v * T, out.dv = dv * T, out.ddv = ddv * T;
    out.dddv = dddv * T, out.w = w * T, out.dw = dw * T, out.ddw = ddw * T, out.dddw = dddw * T;
    out.phi = phi * T, out.dphi = dphi * T;
    return out;
}

FiniteElementMesh::FiniteElementMesh(const BeamDefinition& beam, int elements,
                                     BeamVariant variant)
    : variant_(variant), dofsPerNode_(variant == BeamVariant::Spatial ? 6 : 3) {
    beam.validate();
    if (elements < 1 || elements > ReductionOptions::kMaxElements)
        throw std::invalid_argument("ReductionOptions.elements must be in [1, " +
                                    std::to_string(ReductionOptions::kMaxElements) + "]; got " +
                                    std::to_string(elements));
    if (variant == BeamVariant::Planar)
        for (std::size_t i = 0; i < beam.segments.size(); ++i)
            for (const BeamSection* section :
                 {&beam.segments[i].section,
                  beam.segments[i].endSection ? &*beam.segments[i].endSection : nullptr})
                if (section && section->twist != 0)
                    throw std::invalid_argument(
                        "BeamDefinition segment " + std::to_string(i) + ": twist " +
                        toText(section->twist) + " rad on a planar beam; a twisted section "
                        "bends out of the beam's plane: use BeamVariant::Spatial");
    placeElements(beam, elements);
    checkFrequencyScales(beam);
    assemble();
}

void FiniteElementMesh::placeElements(const BeamDefinition& beam, int elements) {
    segments_ = beam.segments;
    double x = 0;
    for (const BeamSegment& segment : segments_) segmentStart_.push_back(x), x += segment.length;
    length_ = x;
    // Nodes at the segment boundaries that leave no sliver: each interval between them is a
    // run of segments [first[i], first[i + 1]), its length their lengths' sum (for one
    // segment, its length exactly, as the elements' lengths below assume).
    const double sliver = kSliverFraction * length_ / elements;
    std::vector<int> first{0};
    for (int s = 1; s < int(segments_.size()); ++s)
        if (segmentStart_[s] - segmentStart_[first.back()] >= sliver &&
            length_ - segmentStart_[s] >= sliver)
            first.push_back(s);
    first.push_back(int(segments_.size()));
    std::vector<double> intervals;
    for (std::size_t i = 0; i + 1 < first.size(); ++i) {
        double sum = 0;
        for (int s = first[i]; s < first[i + 1]; ++s) sum += segments_[s].length;
        intervals.push_back(sum);
    }
    const std::vector<int> perInterval = distributeElements(intervals, length_, elements);
    for (std::size_t i = 0; i < intervals.size(); ++i) {
        const double start = segmentStart_[first[i]], h = intervals[i] / perInterval[i];
        for (int k = 0; k < perInterval[i]; ++k) {
            const double a = start + k * h;
            elementStart_.push_back(a);
            elementLength_.push_back(h);
            // The parts of [a, a + h] in each segment of the interval (a sliver's part may
            // vanish to round-off: left out).
            std::vector<ElementPiece> pieces;
            if (first[i + 1] - first[i] == 1) pieces.push_back({a, h, first[i]});
            else
                for (int s = first[i]; s < first[i + 1]; ++s) {
                    const double end = s + 1 == first[i + 1] ? a + h
                                       : std::min(a + h, segmentStart_[s + 1]);
                    const double begin = s == first[i] ? a : std::max(a, segmentStart_[s]);
                    if (end > begin) pieces.push_back({begin, end - begin, s});
                }
            elementPieces_.push_back(pieces);
        }
    }
}

int FiniteElementMesh::findSegment(double x) const {
    const auto it = std::upper_bound(segmentStart_.begin(), segmentStart_.end(), x);
    return std::max(0, int(it - segmentStart_.begin()) - 1);
}

void FiniteElementMesh::checkFrequencyScales(const BeamDefinition& beam) const {
    // The eigensolution works with 1/omega^2 from the slowest bending of the whole beam to the
    // fastest element mode; both ends must stay far inside double precision, or the modes come
    // out as "massless" and the error would blame normalModes.
    constexpr double kLowest = 1e-120, kHighest = 1e120;
    const double L = length_;
    const auto check = [&](int e, const BeamSection& s) {
        const double h = elementLength_[e], m = s.massPerLength;
        const double h2 = h * h, L4 = L * L * L * L;
        const double stiffest = std::max({s.axialStiffness / h2, s.bendingStiffness2 / (h2 * h2),
                                          s.bendingStiffness3 / (h2 * h2),
                                          s.torsionalStiffness / h2}) / m;
        const double softest = std::min(s.bendingStiffness2, s.bendingStiffness3) / m / L4;
        if (!(stiffest <= kHighest && softest >= kLowest))
            throw std::invalid_argument(
                "BeamDefinition (length " + toText(L) + " m, " +
                std::to_string(beam.segments.size()) +
                " segment(s)): the element frequencies it implies (omega^2 from " +
                toText(softest) + " to " + toText(stiffest) + " 1/s^2 at element " +
                std::to_string(e) + ") are outside what double precision can reduce ([" +
                toText(kLowest) + ", " + toText(kHighest) +
                "]); check the units of the lengths, stiffnesses and masses");
    };
    // Properties vary linearly along a segment: their extremes are at the pieces' ends.
    for (int e = 0; e < getNumElements(); ++e)
        for (const ElementPiece& piece : elementPieces_[e]) {
            const BeamSegment& segment = segments_[piece.segment];
            const double start = piece.start - segmentStart_[piece.segment];
            check(e, segment.sectionAt(start));
            check(e, segment.sectionAt(start + piece.length));
        }
}

int FiniteElementMesh::findElement(double x) const {
    const auto it = std::upper_bound(elementStart_.begin(), elementStart_.end(), x);
    return std::max(0, int(it - elementStart_.begin()) - 1);
}

BeamSection FiniteElementMesh::sectionAt(double x) const {
    const int s = findSegment(x);
    return segments_[s].sectionAt(x - segmentStart_[s]);
}

BeamSection FiniteElementMesh::sectionRateAt(double x) const {
    return segments_[findSegment(x)].sectionRate();
}

int FiniteElementMesh::getGlobalDof(int e, int localDof) const {
    const int node = e + localDof / dofsPerNode_;  // node e (a) or e+1 (b)
    if (node == 0) return -1;                       // clamped root
    return (node - 1) * dofsPerNode_ + localDof % dofsPerNode_;
}

std::vector<int> FiniteElementMesh::getTipDofs() const {
    std::vector<int> tip(dofsPerNode_);
    for (int i = 0; i < dofsPerNode_; ++i) tip[i] = (getNumElements() - 1) * dofsPerNode_ + i;
    return tip;
}

DeformationRows FiniteElementMesh::evaluateLocal(int e, double x) const {
    const int n = 2 * dofsPerNode_, b = dofsPerNode_;
    const double h = elementLength_[e];
    const double xi = (x - elementStart_[e]) / h;
    const NodalLayout L = layoutOf(variant_);
    DeformationRows r(n);

    r.u(L.u) = 1 - xi, r.u(b + L.u) = xi;
    r.du(L.u) = -1 / h, r.du(b + L.u) = 1 / h;

    const Hermite H(xi);
    // v = H1 v_a + h H2 v'_a + H3 v_b + h H4 v'_b, with v' = theta3.
    const double slopeScale[4] = {1, h, 1, h};
    const int vDof[4] = {L.v, L.theta3, b + L.v, b + L.theta3};
    for (int i = 0; i < 4; ++i) {
        r.v(vDof[i]) = slopeScale[i] * H.h[i];
        r.dv(vDof[i]) = slopeScale[i] * H.d1[i] / h;
        r.ddv(vDof[i]) = slopeScale[i] * H.d2[i] / (h * h);
        r.dddv(vDof[i]) = slopeScale[i] * H.d3[i] / (h * h * h);
    }
    if (variant_ == BeamVariant::Spatial) {
        // w likewise, with w' = -theta2.
        const double sign[4] = {1, -1, 1, -1};
        const int wDof[4] = {L.w, L.theta2, b + L.w, b + L.theta2};
        for (int i = 0; i < 4; ++i) {
            r.w(wDof[i]) = sign[i] * slopeScale[i] * H.h[i];
            r.dw(wDof[i]) = sign[i] * slopeScale[i] * H.d1[i] / h;
            r.ddw(wDof[i]) = sign[i] * slopeScale[i] * H.d2[i] / (h * h);
            r.dddw(wDof[i]) = sign[i] * slopeScale[i] * H.d3[i] / (h * h * h);
        }
        r.phi(L.phi) = 1 - xi, r.phi(b + L.phi) = xi;
        r.dphi(L.phi) = -1 / h, r.dphi(b + L.phi) = 1 / h;
    }
    return r;
}

void FiniteElementMesh::assemble() {
    const int N = getNumFreeDofs(), n = 2 * dofsPerNode_;
    mass_.setZero(N, N);
    stiffness_.setZero(N, N);
    for (int e = 0; e < getNumElements(); ++e) {
        Eigen::MatrixXd Me = Eigen::MatrixXd::Zero(n, n), Ke = Eigen::MatrixXd::Zero(n, n);
        const auto symmetric = [](const Eigen::RowVectorXd& a, const Eigen::RowVectorXd& b) {
            return Eigen::MatrixXd(a.transpose() * b + b.transpose() * a);
        };
        // Gauss points on each part of the element in one segment (the whole element, unless
        // it took a sliver), where the section varies smoothly.
        for (const SectionPoint& p : sectionQuadrature(e, gaussLegendre5())) {
            const double x = p.x;
            const DeformationRows r = evaluateLocal(e, x);
            const ReferenceSection s = toReferenceAxes(sectionAt(p));
            const Eigen::Matrix2d& D = s.bendingStiffness;
            const double w = p.weight;
            // Strain energy (theory §10.2): EA u'^2 + GJ phi'^2 + kappa^T D kappa with
            // kappa = (-w'', v''), in the reference axes.
            Ke += w * (s.axialStiffness * r.du.transpose() * r.du +
                       s.torsionalStiffness * r.dphi.transpose() * r.dphi +
                       D(0, 0) * r.ddw.transpose() * r.ddw + D(1, 1) * r.ddv.transpose() * r.ddv -
                       D(0, 1) * symmetric(r.ddw, r.ddv));
            // ∫rho |S q|^2 dA of the linear field S1 = u - y v' - z w', S2 = v - z phi,
            // S3 = w + y phi (theory §3, §10.2), with the section's moments about the axis.
            Me += w * (s.massPerLength * (r.u.transpose() * r.u + r.v.transpose() * r.v +
                                          r.w.transpose() * r.w) +
                       s.secondMomentYY * (r.dv.transpose() * r.dv + r.phi.transpose() * r.phi) +
                       s.secondMomentZZ * (r.dw.transpose() * r.dw + r.phi.transpose() * r.phi) +
                       s.secondMomentYZ * symmetric(r.dv, r.dw) -
                       s.firstMomentY * (symmetric(r.u, r.dv) - symmetric(r.w, r.phi)) -
                       s.firstMomentZ * (symmetric(r.u, r.dw) + symmetric(r.v, r.phi)));
        }
        for (int i = 0; i < n; ++i) {
            const int gi = getGlobalDof(e, i);
            if (gi < 0) continue;
            for (int j = 0; j < n; ++j) {
                const int gj = getGlobalDof(e, j);
                if (gj < 0) continue;
                mass_(gi, gj) += Me(i, j);
                stiffness_(gi, gj) += Ke(i, j);
            }
        }
    }
}

}  // namespace model
}  // namespace flexbeam
