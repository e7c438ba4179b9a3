#ifndef FLEXBEAM_EXAMPLES_COMMON_REPORTLOOP_H_
#define FLEXBEAM_EXAMPLES_COMMON_REPORTLOOP_H_

/** @file
The examples' integrate-and-report loops: at report times, or at the integrator's own steps. */

#include <Simbody.h>

#include <functional>

namespace flexbeam {
namespace examples {

/** The most reports one run makes (1e7 rows of output); a longer schedule is refused before any
step is taken, instead of overflowing a counter. */
constexpr double kMaxReports = 1e7;

/** Throws std::invalid_argument naming the parameter when `duration` or `interval` is not a
positive finite time or when duration/interval exceeds kMaxReports. */
void checkReportSchedule(double duration, double interval);

/** Advances `integrator` (initialized, on `system`) to t = 0, interval, 2 interval, ... up to `duration`,
realizes each reached state through Report and passes it to `onReport`, which returns false to
stop early. Returns the number of reports made. The schedule is checked first
(checkReportSchedule). */
long long integrateWithReports(const SimTK::System& system, SimTK::Integrator& integrator,
                               double duration, double interval,
                               const std::function<bool(const SimTK::State&)>& onReport);

/** Watches a run at the integrator's own steps, the cheapest way: `integrator` (on `system`,
not yet initialized) is initialized from `initial` and returns after every internal step up to
`duration` exactly. Each step-end state, the initial one first, is realized through Velocity and
passed to `onStep`, which returns false to stop early. No interpolated State is made (each
interpolated report copies the State, which costs several derivative evaluations). Returns the
number of states passed. Throws std::invalid_argument naming `duration` when it is not a
positive finite time. */
long long integrateObservingSteps(const SimTK::System& system, SimTK::Integrator& integrator,
                                  const SimTK::State& initial, double duration,
                                  const std::function<bool(const SimTK::State&)>& onStep);

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_COMMON_REPORTLOOP_H_
