#include "TimeHistory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace flexbeam {
namespace benchmarks {

double richardsonSecondOrder(double coarse, double fine, double n1, double n2) {
    return (n2 * n2 * fine - n1 * n1 * coarse) / (n2 * n2 - n1 * n1);
}

std::vector<double> richardsonSecondOrder(const std::vector<double>& coarse,
                                          const std::vector<double>& fine, double n1, double n2) {
    if (coarse.size() != fine.size())
        throw std::invalid_argument("richardsonSecondOrder: histories of " +
                                    std::to_string(coarse.size()) + " and " +
                                    std::to_string(fine.size()) + " samples");
    std::vector<double> extrapolated(coarse.size());
    for (std::size_t i = 0; i < coarse.size(); ++i)
        extrapolated[i] = richardsonSecondOrder(coarse[i], fine[i], n1, n2);
    return extrapolated;
}

std::vector<double> richardsonFirstAndSecondOrder(const std::vector<double>& coarse,
                                                  const std::vector<double>& middle,
                                                  const std::vector<double>& fine) {
    if (coarse.size() != middle.size() || middle.size() != fine.size())
        throw std::invalid_argument("richardsonFirstAndSecondOrder: histories of " +
                                    std::to_string(coarse.size()) + ", " +
                                    std::to_string(middle.size()) + " and " +
                                    std::to_string(fine.size()) + " samples");
    std::vector<double> extrapolated(coarse.size());
    for (std::size_t i = 0; i < coarse.size(); ++i)
        extrapolated[i] = (8 * fine[i] - 6 * middle[i] + coarse[i]) / 3;
    return extrapolated;
}

double convergenceRatio(double a, double b, double c) { return (a - b) / (b - c); }

std::vector<double> resampleCubic(const std::vector<double>& t, const std::vector<double>& y,
                                  const std::vector<double>& times) {
    if (t.size() != y.size() || t.empty())
        throw std::invalid_argument("resampleCubic: " + std::to_string(t.size()) + " times and " +
                                    std::to_string(y.size()) + " samples");
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1]))
            throw std::invalid_argument("resampleCubic: the times must increase strictly");
    const std::size_t n = t.size(), points = std::min<std::size_t>(4, n);
    std::vector<double> out;
    out.reserve(times.size());
    for (double tau : times) {
        // j: the last sample at or before tau (0 before the first); the stencil two either side.
        const std::size_t after = std::size_t(std::upper_bound(t.begin(), t.end(), tau) - t.begin());
        const std::size_t j = after == 0 ? 0 : after - 1;
        const std::size_t first = std::min(j > 0 ? j - 1 : 0, n - points);
        double value = 0;
        for (std::size_t a = first; a < first + points; ++a) {
            double weight = 1;
            for (std::size_t b = first; b < first + points; ++b)
                if (b != a) weight *= (tau - t[b]) / (t[a] - t[b]);
            value += weight * y[a];
        }
        out.push_back(value);
    }
    return out;
}

int centredWindowSamples(double seconds, double interval) {
    if (!(seconds > 0) || !(interval > 0) || !std::isfinite(seconds) || !std::isfinite(interval))
        throw std::invalid_argument("centredWindowSamples: the window and the interval must be "
                                    "positive and finite");
    return 2 * int(std::lround(seconds / (2 * interval))) + 1;
}

std::vector<double> centredMovingAverage(const std::vector<double>& y, int window) {
    if (window < 1 || window % 2 == 0)
        throw std::invalid_argument("centredMovingAverage: the window must be odd and >= 1; got " +
                                    std::to_string(window));
    const std::size_t w = std::size_t(window);
    std::vector<double> average;
    if (y.size() < w) return average;
    // Each window summed afresh: no running sum to accumulate rounding over a long history.
    for (std::size_t i = 0; i + w <= y.size(); ++i) {
        double sum = 0;
        for (std::size_t k = i; k < i + w; ++k) sum += y[k];
        average.push_back(sum / double(w));
    }
    return average;
}

double relativeRms(const std::vector<double>& y, const std::vector<double>& reference) {
    if (y.size() != reference.size() || y.empty())
        throw std::invalid_argument("relativeRms: histories of " + std::to_string(y.size()) +
                                    " and " + std::to_string(reference.size()) + " samples");
    double sum = 0, largest = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (std::isnan(y[i]) || std::isnan(reference[i])) return std::nan("");
        sum += (y[i] - reference[i]) * (y[i] - reference[i]);
        largest = std::max(largest, std::abs(reference[i]));
    }
    const double rms = std::sqrt(sum / double(y.size()));
    if (largest == 0) return rms == 0 ? 0 : std::numeric_limits<double>::infinity();
    return rms / largest;
}

HistoryScore scoreHistory(const std::vector<double>& y, const std::vector<double>& reference,
                          int window) {
    if (y.size() != reference.size() || y.empty())
        throw std::invalid_argument("scoreHistory: histories of " + std::to_string(y.size()) +
                                    " and " + std::to_string(reference.size()) + " samples");
    if (y.size() < std::size_t(std::max(window, 1)))
        throw std::invalid_argument("scoreHistory: " + std::to_string(y.size()) +
                                    " samples, fewer than the window of " +
                                    std::to_string(window));
    HistoryScore score;
    score.full = relativeRms(y, reference);
    score.slow = relativeRms(centredMovingAverage(y, window), centredMovingAverage(reference, window));
    return score;
}

}  // namespace benchmarks
}  // namespace flexbeam
