#ifndef FLEXBEAM_BENCHMARKS_FIELD_ORDER_STUDY_H_
#define FLEXBEAM_BENCHMARKS_FIELD_ORDER_STUDY_H_

/** @file
How much of one beam's spin-up error is the order of its field (docs/theory.md §13): the modal
elastica (ModalElastica.h) with 1-5 clamped-free modes and its axis expanded to second, third
and fourth order and exactly, against the rigid chains' Richardson reference (the headline's);
FlexBeam's one beam in cantilever modes with the field of the same order beside each truncated
row (ReductionOptions::fieldOrder 2-4: the same model, built independently); and the exact
field again at half the time step and twice the quadrature nodes, which shows that the
elastica's own discretization is converged. */

#include <vector>

#include "ModalElastica.h"

namespace flexbeam {
namespace benchmarks {

struct FieldOrderRow {
    ElasticaField field = ElasticaField::Exact;
    int modes = 0;
    ModalElasticaResult result;
    /** For the truncated fields: FlexBeam's 1 beam in `modes` cantilever modes with the field
    of the same order (RK Merson, accuracy flexBeamAccuracy), the same model; NaN for Exact. */
    double flexBeamPeak = 0;
};

struct FieldOrderStudy {
    std::vector<int> segments;       ///< the reference's two chains
    std::vector<double> chainPeaks;  ///< their peaks [m]
    double reference = 0;            ///< Richardson, O(1/N^2) [m]
    double flexBeamAccuracy = 0;
    std::vector<FieldOrderRow> rows;
    /** The exact field with the most modes at half the time step, then at twice the
    quadrature segments. */
    FieldOrderRow halfStep, doubleQuadrature;
};

/** Runs the study over `duration` simulated seconds for 1..maxModes modes (maxModes in [1, 8]),
with the reference from chains of `coarseSegments` and twice as many (RK Merson at 1e-6, as the
headline's) and FlexBeam at accuracy `flexBeamAccuracy`. Throws std::invalid_argument for
maxModes or coarseSegments out of range. */
FieldOrderStudy studyFieldOrders(double duration, int maxModes, int coarseSegments,
                                 double flexBeamAccuracy);

}  // namespace benchmarks
}  // namespace flexbeam

#endif  // FLEXBEAM_BENCHMARKS_FIELD_ORDER_STUDY_H_
