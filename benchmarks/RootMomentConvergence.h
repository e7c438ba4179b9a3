#ifndef FLEXBEAM_BENCHMARKS_ROOT_MOMENT_CONVERGENCE_H_
#define FLEXBEAM_BENCHMARKS_ROOT_MOMENT_CONVERGENCE_H_

/** @file
How fast the beam's internal loads converge on the planar spin-up: the root bending moment
history of FlexBeam (modes 1-4 per beam, 1-4 beams in series) against the rigid chain's root
joint moment, extrapolated to zero segment length. The chain's root moment k theta_1, with the
root spring's 2EI/h of the trapezoidal rule (RigidChainSpinUp.h), converges as 1/N^2 like its
deflection, so the reference is the Richardson extrapolation (4 M(2N) - M(N)) / 3 of the two
finest chains, sample by sample; the observed ratio of successive peak differences (4 for
second order; 4.08 for 16, 32, 64 segments over 10 s) is reported so that this is checked. The
beam's root moment is its elastic one, EI v''(0): under the distributed inertial load of the
spin-up it carries the modal truncation, and converges with modes and beams. */

#include <vector>

#include "SpinUp.h"

namespace flexbeam {
namespace benchmarks {

struct RootMomentRow {
    int beams = 0, modes = 0;
    double peak = 0;          ///< signed largest |root moment| [N m]
    double peakError = 0;     ///< relative to the reference's peak
    double historyError = 0;  ///< largest |M(t) - M_ref(t)| over the run / |reference peak|
};

struct RootMomentStudy {
    std::vector<int> segments;              ///< the chains, coarse to fine
    std::vector<double> chainPeaks;         ///< their peak root moments [N m]
    double referencePeak = 0;               ///< extrapolated [N m]
    double observedRatio = 0;               ///< of successive peak differences (0: < 3 chains)
    std::vector<RootMomentRow> beams;
};

/** Runs the study over `duration` simulated seconds with chains of `segments` (at least 2,
coarse to fine, each twice the one before) and FlexBeam at the given (beams, modes). */
RootMomentStudy studyRootMoment(double duration, const std::vector<int>& segments,
                                const std::vector<std::pair<int, int>>& beamsAndModes);

}  // namespace benchmarks
}  // namespace flexbeam

#endif  // FLEXBEAM_BENCHMARKS_ROOT_MOMENT_CONVERGENCE_H_
