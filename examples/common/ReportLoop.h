#ifndef FLEXBEAM_EXAMPLES_COMMON_REPORTLOOP_H_
#define FLEXBEAM_EXAMPLES_COMMON_REPORTLOOP_H_

/** @file
The examples' one integrate-and-report loop. */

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

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_COMMON_REPORTLOOP_H_
