#include "FieldOrderStudy.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "RigidChainSpinUp.h"

namespace flexbeam {
namespace benchmarks {
namespace {

double runChainPeak(int segments, double duration) {
    RigidChainOptions o;
    o.segments = segments;
    o.run.duration = duration;
    o.run.observeSteps = true;
    return runRigidChainSpinUp(o).maxDeflection;
}

double runCantileverPeak(int modes, int fieldOrder, double duration, double accuracy) {
    examples::SpinUpOptions o;
    o.modes = modes;
    o.basis = ReductionBasis::CantileverModes;
    o.fieldOrder = fieldOrder;
    o.run.duration = duration;
    o.run.accuracy = accuracy;
    o.run.observeSteps = true;
    return examples::runSpinUp(o).maxDeflection;
}

FieldOrderRow runElastica(ElasticaField field, int modes, double duration,
                          ModalElasticaOptions o = ModalElasticaOptions()) {
    o.field = field;
    o.modes = modes;
    o.duration = duration;
    FieldOrderRow row;
    row.field = field;
    row.modes = modes;
    row.result = runModalElasticaSpinUp(o);
    row.flexBeamPeak = std::nan("");
    return row;
}

}  // namespace

FieldOrderStudy studyFieldOrders(double duration, int maxModes, int coarseSegments,
                                 double flexBeamAccuracy) {
    if (maxModes < 1 || maxModes > 8)
        throw std::invalid_argument("studyFieldOrders: maxModes must be in [1, 8] (got " +
                                    std::to_string(maxModes) + ")");
    if (coarseSegments < 2)
        throw std::invalid_argument("studyFieldOrders: coarseSegments must be at least 2");
    FieldOrderStudy study;
    study.flexBeamAccuracy = flexBeamAccuracy;
    study.segments = {coarseSegments, 2 * coarseSegments};
    for (int n : study.segments) study.chainPeaks.push_back(runChainPeak(n, duration));
    // The chain errs by O(1/N^2) (RigidChainSpinUp.h): d = d_N + c / N^2, so with N and 2N,
    // d = (4 d_2N - d_N) / 3.
    study.reference = (4 * study.chainPeaks[1] - study.chainPeaks[0]) / 3;

    for (ElasticaField field : {ElasticaField::SecondOrder, ElasticaField::ThirdOrder,
                                ElasticaField::FourthOrder, ElasticaField::Exact})
        for (int m = 1; m <= maxModes; ++m) {
            FieldOrderRow row = runElastica(field, m, duration);
            // FlexBeam's field of the same order (ReductionOptions::fieldOrder); none is exact.
            const int order = field == ElasticaField::SecondOrder  ? 2
                              : field == ElasticaField::ThirdOrder ? 3
                              : field == ElasticaField::FourthOrder ? 4
                                                                    : 0;
            if (order > 0)
                row.flexBeamPeak = runCantileverPeak(m, order, duration, flexBeamAccuracy);
            study.rows.push_back(row);
        }
    ModalElasticaOptions finer;
    finer.timeStep /= 2;
    study.halfStep = runElastica(ElasticaField::Exact, maxModes, duration, finer);
    finer = ModalElasticaOptions();
    finer.segments *= 2;
    study.doubleQuadrature = runElastica(ElasticaField::Exact, maxModes, duration, finer);
    return study;
}

}  // namespace benchmarks
}  // namespace flexbeam
