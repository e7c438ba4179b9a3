#include "Visualization.h"

#include <cstdlib>
#include <stdexcept>

namespace flexbeam {
namespace examples {

std::unique_ptr<SimTK::Visualizer> startVisualizer(SimTK::MultibodySystem& system) {
#if defined(__linux__)
    // Without a display simbody-visualizer exits at once and Simbody waits for it forever.
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!x11 || !*x11) && (!wayland || !*wayland))
        throw std::runtime_error(
            "--visualize needs a display: DISPLAY is not set (run it in a desktop session, or "
            "under a virtual X server: xvfb-run)");
#endif
    ::setenv("SIMBODY_VISUALIZER_NAME", "simbody-visualizer", /*overwrite*/ 0);
    std::unique_ptr<SimTK::Visualizer> visualizer(new SimTK::Visualizer(system));
    visualizer->setMode(SimTK::Visualizer::RealTime);
    return visualizer;
}

}  // namespace examples
}  // namespace flexbeam
