#ifndef FLEXBEAM_BENCHMARKS_TIME_HISTORY_H_
#define FLEXBEAM_BENCHMARKS_TIME_HISTORY_H_

/** @file
Scoring a time history against a converged reference (the spatial blade's tip twist,
SpatialBladeSpinUp.h): the reference extrapolated from two rigid chains by Richardson, pointwise
in time; the history observed at the integrator's steps resampled at report times; its slow part
by a centred moving average; and the error as an RMS over the run relative to the largest
|reference|. */

#include <vector>

namespace flexbeam {
namespace benchmarks {

/** The value at infinite resolution extrapolated from values at resolutions n1 != n2 of a
discretization whose error is c / n^2 (the rigid chains, error O(1/N^2)):
(n2^2 fine - n1^2 coarse) / (n2^2 - n1^2). */
double richardsonSecondOrder(double coarse, double fine, double n1, double n2);

/** The same pointwise in time: two histories sampled at the same times. Throws
std::invalid_argument when their sizes differ. */
std::vector<double> richardsonSecondOrder(const std::vector<double>& coarse,
                                          const std::vector<double>& fine, double n1, double n2);

/** Pointwise in time, from histories at resolutions N, 2N and 4N of a discretization whose
error has a first- and a second-order part, c1 / N + c2 / N^2 (the rigid chain's tip twist,
whose Gimbal angles' springs carry an O(1/N) error, SpatialBladeSpinUp.h):
(8 fine - 6 middle + coarse) / 3, exact for that error. Throws std::invalid_argument when the
sizes differ. */
std::vector<double> richardsonFirstAndSecondOrder(const std::vector<double>& coarse,
                                                  const std::vector<double>& middle,
                                                  const std::vector<double>& fine);

/** (a - b) / (b - c) for values at resolutions N, 2N, 4N: 4 when the error is O(1/N^2), 2
when it is O(1/N). */
double convergenceRatio(double a, double b, double c);

/** The samples of `y`, taken at the increasing times `t`, interpolated at each of `times` by the
cubic through the four samples nearest it (two either side where there are; fewer samples than
four: the polynomial through all). A time outside [t.front(), t.back()] is extrapolated from the
end samples. Throws std::invalid_argument when t and y differ in size, are empty, or t does not
increase strictly. */
std::vector<double> resampleCubic(const std::vector<double>& t, const std::vector<double>& y,
                                  const std::vector<double>& times);

/** The odd number of samples at `interval` that spans `seconds` centred on a sample:
2 round(seconds / (2 interval)) + 1 (0.11 s at 5 ms: 23 samples, from -55 to +55 ms). Throws
std::invalid_argument unless both are positive and finite. */
int centredWindowSamples(double seconds, double interval);

/** The centred moving average over `window` samples (odd, >= 1), only where the window fits:
element i is the mean of y[i .. i + window - 1], the average centred on sample i + window / 2;
y.size() - window + 1 elements (none when y is shorter than the window). Throws
std::invalid_argument for an even or non-positive window. */
std::vector<double> centredMovingAverage(const std::vector<double>& y, int window);

/** sqrt(mean((y - reference)^2)) / max |reference|: infinity when the reference is all zero and
y is not, NaN when either holds a NaN. Throws std::invalid_argument when the sizes differ or
are 0. */
double relativeRms(const std::vector<double>& y, const std::vector<double>& reference);

/** A history's errors against its reference (relativeRms): `full` sample by sample, `slow`
after both are smoothed by the same centredMovingAverage (so over the samples where the window
fits, relative to the largest |smoothed reference|). */
struct HistoryScore {
    double slow = 0, full = 0;
};

/** Throws std::invalid_argument when the sizes differ or are 0, or when the history is shorter
than the window. */
HistoryScore scoreHistory(const std::vector<double>& y, const std::vector<double>& reference,
                          int window);

}  // namespace benchmarks
}  // namespace flexbeam

#endif  // FLEXBEAM_BENCHMARKS_TIME_HISTORY_H_
