#ifndef FLEXBEAM_EXAMPLES_COMMON_VISUALIZATION_H_
#define FLEXBEAM_EXAMPLES_COMMON_VISUALIZATION_H_

/** @file
Showing an example's run in simbody-visualizer. */

#include <Simbody.h>

#include <memory>

namespace flexbeam {
namespace examples {

/** Starts simbody-visualizer on `system` and adds a reporter drawing 30 frames per simulated
second. Simbody looks for the executable "simbody-visualizer_d" when it was built without
NDEBUG, as Debian's package is, but the package installs "simbody-visualizer": unless the
environment variable SIMBODY_VISUALIZER_NAME already names one, it is set to the installed name.
A library user does the same (README, "Visualization"). Throws SimTK's exception, with the
directories searched, when no visualizer can be started. */
std::unique_ptr<SimTK::Visualizer> startVisualizer(SimTK::MultibodySystem& system);

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_COMMON_VISUALIZATION_H_
