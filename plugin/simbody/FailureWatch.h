#ifndef FLEXBEAM_SIMBODY_FAILURE_WATCH_H_
#define FLEXBEAM_SIMBODY_FAILURE_WATCH_H_

/** @file
Whether an element's evaluation failures belong to an integrator's rejected trial steps (to be
left unsaid: the integrator shrinks its step and goes on) or stop the integration (to be said
once on stderr, since Simbody's integrators discard the exception's text and report only
"Unable to advance time").

An integrator that meets a failure retries from its last accepted state with a step at least
ten times shorter, so its later evaluations come at earlier times until it has recovered; then
it evaluates past the failing time. A successful evaluation past every pending failure's time
discards them; kConfirmingFailures failures with none such confirm them. */

#include <algorithm>
#include <atomic>
#include <mutex>

namespace flexbeam {
namespace internal {

class FailureWatch {
public:
    /** More than a recovering integrator's retries (each shortens the step tenfold), fewer than
    one that gives up makes before its step underflows (about a dozen). */
    static constexpr int kConfirmingFailures = 4;

    /** A failed evaluation at time t; true exactly once, when the failures are confirmed: the
    caller says it then. */
    bool failed(double t) {
        std::lock_guard<std::mutex> lock(mutex_);
        latestFailure_ = pending_.load() == 0 ? t : std::max(latestFailure_, t);
        const int pending = pending_.load() + 1;
        pending_.store(pending);
        if (pending < kConfirmingFailures || reported_) return false;
        reported_ = true;
        return true;
    }
    /** A successful evaluation at time t. Called on every evaluation: nothing pending costs one
    atomic load. */
    void succeeded(double t) {
        if (pending_.load(std::memory_order_relaxed) == 0) return;
        std::lock_guard<std::mutex> lock(mutex_);
        if (t > latestFailure_) pending_.store(0);
    }

private:
    std::mutex mutex_;  // States may be realized in several threads
    std::atomic<int> pending_{0};
    double latestFailure_ = 0;
    bool reported_ = false;
};

}  // namespace internal
}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_FAILURE_WATCH_H_
