#ifndef FLEXBEAM_EXAMPLES_COMMON_VISUALIZATION_H_
#define FLEXBEAM_EXAMPLES_COMMON_VISUALIZATION_H_

/** @file
Showing an example's run in simbody-visualizer. */

#include <Simbody.h>

#include <memory>

namespace flexbeam {
namespace examples {

/** Starts simbody-visualizer on `system` in real-time mode: the caller passes it the states to
draw (Visualizer::report), e.g. every state its report loop reaches. (A Visualizer::Reporter
would not do: event reporters run only under a TimeStepper, not in a loop of Integrator::stepTo
calls.) Simbody looks for the executable "simbody-visualizer_d" when it was built without
NDEBUG, as Debian's package is, but the package installs "simbody-visualizer": unless the
environment variable SIMBODY_VISUALIZER_NAME already names one, it is set to the installed name.
A library user does the same (README, "Visualization"). On Linux the visualizer process
does not inherit the program's standard output (a pipe reader sees the program's end, not the
window's), and it is sent SIGTERM when the thread that called this function ends (Simbody
3.7's Visualizer::shutdown() cannot end it): its window closes with the program, however the
program ends. Call it from the main thread. Throws std::runtime_error when there is
no display to draw on (DISPLAY unset on Linux: Simbody would wait forever for a visualizer that
cannot open its window), SimTK's exception with the directories searched when no visualizer
can be started. */
std::unique_ptr<SimTK::Visualizer> startVisualizer(SimTK::MultibodySystem& system);

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_COMMON_VISUALIZATION_H_
