#include "Visualization.h"

#include <cstdlib>

namespace flexbeam {
namespace examples {

std::unique_ptr<SimTK::Visualizer> startVisualizer(SimTK::MultibodySystem& system) {
    ::setenv("SIMBODY_VISUALIZER_NAME", "simbody-visualizer", /*overwrite*/ 0);
    std::unique_ptr<SimTK::Visualizer> visualizer(new SimTK::Visualizer(system));
    system.addEventReporter(new SimTK::Visualizer::Reporter(*visualizer, 1.0 / 30));
    return visualizer;
}

}  // namespace examples
}  // namespace flexbeam
