#ifndef FLEXBEAM_BENCHMARKS_TIMING_H_
#define FLEXBEAM_BENCHMARKS_TIMING_H_

/** @file
Wall-clock timing for the benchmarks: the median of repeated runs, with a time budget so that the
long cases (a minute or more each) are not repeated for hours. Only ratios measured in one run of
the benchmark are meaningful (README, "Benchmarks"). */

#include <algorithm>
#include <chrono>
#include <vector>

namespace flexbeam {
namespace benchmarks {

struct Timed {
    double medianSeconds = 0;
    int runs = 0;
};

/** The median of `values` (reordered; at least one). */
inline double median(std::vector<double>& values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/** For per-round times `seconds[i][r]` of systems i timed in interleaved rounds r: for each
system, the median over rounds of its time over system 0's in the same round. A drift of the
machine's speed between rounds then cancels in every ratio. */
inline std::vector<double> medianRatiosToFirst(const std::vector<std::vector<double>>& seconds) {
    std::vector<double> ratios;
    for (const std::vector<double>& times : seconds) {
        std::vector<double> perRound;
        for (std::size_t r = 0; r < times.size(); ++r) perRound.push_back(times[r] / seconds[0][r]);
        ratios.push_back(median(perRound));
    }
    return ratios;
}

/** Runs `work` `maxRuns` times, or fewer once `budgetSeconds` of wall time are spent (always at
least once), and returns the median run time. `work` may keep its result in captured state. */
template <class Work>
Timed timeMedian(Work&& work, int maxRuns, double budgetSeconds) {
    std::vector<double> seconds;
    double spent = 0;
    while (int(seconds.size()) < std::max(1, maxRuns) && (seconds.empty() || spent < budgetSeconds)) {
        const auto start = std::chrono::steady_clock::now();
        work();
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
        seconds.push_back(elapsed.count());
        spent += elapsed.count();
    }
    const int runs = int(seconds.size());
    return Timed{median(seconds), runs};
}

/** The median times of `first` and `second`, run `rounds` times alternately (first, second,
first, ...): a drift of the machine's speed during the measurement then affects both alike, which
separate medians taken minutes apart do not guarantee (on this VM the speed drifts by up to 1.8x
within minutes). The speed ratios of the benchmark are taken this way. */
struct Alternated {
    double firstSeconds = 0, secondSeconds = 0;
};
template <class First, class Second>
Alternated timeAlternately(First&& first, Second&& second, int rounds) {
    std::vector<double> a, b;
    const auto seconds = [](auto&& work) {
        const auto start = std::chrono::steady_clock::now();
        work();
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    for (int r = 0; r < std::max(1, rounds); ++r) {
        a.push_back(seconds(first));
        b.push_back(seconds(second));
    }
    return Alternated{median(a), median(b)};
}

}  // namespace benchmarks
}  // namespace flexbeam

#endif  // FLEXBEAM_BENCHMARKS_TIMING_H_
