#ifndef FLEXBEAM_PARALLEL_SWEEP_H_
#define FLEXBEAM_PARALLEL_SWEEP_H_

/** @file
Independent points of a study (the speeds of a Campbell diagram, the cases of a design study)
computed on every core, one point at a time per thread. Each point must build what it changes
for itself, its own MultibodySystem and State included: Simbody systems are not shared between
threads, but separate ones may run concurrently, and then give bitwise the results of the
sequential run (tests/test_linearization.cpp, ParallelSweep.*). A ReducedBeam may be shared: it is immutable.

@code
  std::vector<double> speeds = {0, 2, 4, 6};
  std::vector<double> lowest = flexbeam::sweepInParallel<double>(
      int(speeds.size()), [&](int i) { return lowestFrequencyAt(speeds[i]); });
@endcode */

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace flexbeam {

/** point(i) for i in [0, count), results in that order. `threads` 0 means one per hardware
thread (std::thread::hardware_concurrency), 1 runs sequentially in the caller's thread. The
first exception a point throws (lowest i among those that ran) is rethrown here after every
thread has stopped; the points not yet started then are not run. */
template <class Result>
std::vector<Result> sweepInParallel(int count, const std::function<Result(int)>& point,
                                    int threads = 0) {
    static_assert(!std::is_same<Result, bool>::value,
                  "sweepInParallel<bool>: std::vector<bool> packs bits, so threads writing "
                  "neighbouring results would race; return int or a struct");
    if (count < 0)
        throw std::invalid_argument("sweepInParallel: count must be >= 0; got " +
                                    std::to_string(count));
    if (threads < 0)
        throw std::invalid_argument("sweepInParallel: threads must be >= 0 (0: every core); got " +
                                    std::to_string(threads));
    if (threads == 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min(threads, std::max(count, 1));

    std::vector<Result> results(count);
    std::atomic<int> next{0};
    std::atomic<bool> failed{false};
    std::mutex errorMutex;
    std::exception_ptr error;
    int errorPoint = count;
    const auto work = [&] {
        for (int i = next++; i < count && !failed; i = next++) {
            try {
                results[i] = point(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(errorMutex);
                if (i < errorPoint) errorPoint = i, error = std::current_exception();
                failed = true;
            }
        }
    };
    if (threads == 1) {
        work();
    } else {
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t) pool.emplace_back(work);
        for (std::thread& t : pool) t.join();
    }
    if (error) std::rethrow_exception(error);
    return results;
}

}  // namespace flexbeam

#endif  // FLEXBEAM_PARALLEL_SWEEP_H_
