#include "ReportLoop.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace flexbeam {
namespace examples {

namespace {

/** Throws std::invalid_argument naming `duration` unless it is a positive finite time. */
void checkDuration(double duration) {
    if (std::isfinite(duration) && duration > 0) return;
    char text[120];
    std::snprintf(text, sizeof text, "duration must be a positive finite time [s]; got %.17g",
                  duration);
    throw std::invalid_argument(text);
}

}  // namespace

void checkReportSchedule(double duration, double interval) {
    checkDuration(duration);
    char text[200];
    if (!(std::isfinite(interval) && interval > 0)) {
        std::snprintf(text, sizeof text,
                      "report interval must be a positive finite time [s]; got %.17g", interval);
        throw std::invalid_argument(text);
    }
    const double count = std::round(duration / interval);
    if (!(count <= kMaxReports)) {
        std::snprintf(text, sizeof text,
                      "duration %.17g s at a report every %g s asks for %.3g reports, more than "
                      "%g: shorten the duration",
                      duration, interval, count, kMaxReports);
        throw std::invalid_argument(text);
    }
}

long long integrateWithReports(const SimTK::System& system, SimTK::Integrator& integrator,
                               double duration, double interval,
                               const std::function<bool(const SimTK::State&)>& onReport) {
    checkReportSchedule(duration, interval);
    const long long reports = std::llround(duration / interval);
    for (long long i = 0; i <= reports; ++i) {
        const double t = double(i) * interval;
        while (integrator.getTime() < t) integrator.stepTo(t);
        const SimTK::State& s = integrator.getState();
        system.realize(s, SimTK::Stage::Report);
        if (!onReport(s)) return i + 1;
    }
    return reports + 1;
}

long long integrateObservingSteps(const SimTK::System& system, SimTK::Integrator& integrator,
                                  const SimTK::State& initial, double duration,
                                  const std::function<bool(const SimTK::State&)>& onStep) {
    checkDuration(duration);
    integrator.setReturnEveryInternalStep(true);
    integrator.setFinalTime(duration);
    integrator.initialize(initial);
    long long observed = 0;
    for (;;) {
        const SimTK::State& s = integrator.getState();
        system.realize(s, SimTK::Stage::Velocity);
        ++observed;
        if (!onStep(s) || integrator.isSimulationOver() || !(integrator.getTime() < duration))
            return observed;
        integrator.stepTo(duration);
    }
}

}  // namespace examples
}  // namespace flexbeam
