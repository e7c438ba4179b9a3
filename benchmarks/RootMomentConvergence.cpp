#include "RootMomentConvergence.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "RigidChainSpinUp.h"

namespace flexbeam {
namespace benchmarks {
namespace {

std::vector<double> rootMoments(const examples::SpinUpResult& result) {
    std::vector<double> m;
    for (const examples::SpinUpSample& s : result.samples) m.push_back(s.rootMoment);
    return m;
}

double signedPeak(const std::vector<double>& history) {
    double peak = 0;
    for (double m : history)
        if (std::abs(m) > std::abs(peak)) peak = m;
    return peak;
}

}  // namespace

RootMomentStudy studyRootMoment(double duration, const std::vector<int>& segments,
                                const std::vector<std::pair<int, int>>& beamsAndModes) {
    if (segments.size() < 2)
        throw std::invalid_argument("studyRootMoment: needs at least two chains");
    RootMomentStudy study;
    study.segments = segments;
    std::vector<std::vector<double>> chains;
    for (int n : segments) {
        RigidChainOptions o;
        o.segments = n;
        o.run.duration = duration;
        chains.push_back(rootMoments(runRigidChainSpinUp(o)));
        study.chainPeaks.push_back(signedPeak(chains.back()));
    }
    // Second order in h: M(h) = M + c h^2, so M = (4 M(h/2) - M(h)) / 3, sample by sample.
    const std::vector<double>& fine = chains.back();
    const std::vector<double>& coarse = chains[chains.size() - 2];
    std::vector<double> reference(fine.size());
    for (std::size_t i = 0; i < fine.size(); ++i) reference[i] = (4 * fine[i] - coarse[i]) / 3;
    study.referencePeak = signedPeak(reference);
    const std::size_t c = study.chainPeaks.size();
    if (c >= 3)
        study.observedRatio = (study.chainPeaks[c - 3] - study.chainPeaks[c - 2]) /
                              (study.chainPeaks[c - 2] - study.chainPeaks[c - 1]);

    for (const auto& bm : beamsAndModes) {
        examples::SpinUpOptions o;
        o.beams = bm.first, o.modes = bm.second;
        o.basis = ReductionBasis::FreeTipModes, o.fieldOrder = 2;  // the published rows'
        o.run.duration = duration;
        const std::vector<double> history = rootMoments(examples::runSpinUp(o));
        RootMomentRow row;
        row.beams = bm.first, row.modes = bm.second;
        row.peak = signedPeak(history);
        row.peakError = (row.peak - study.referencePeak) / std::abs(study.referencePeak);
        const std::size_t n = std::min(history.size(), reference.size());
        for (std::size_t i = 0; i < n; ++i)
            row.historyError = std::max(row.historyError, std::abs(history[i] - reference[i]));
        row.historyError /= std::abs(study.referencePeak);
        study.beams.push_back(row);
    }
    return study;
}

}  // namespace benchmarks
}  // namespace flexbeam
