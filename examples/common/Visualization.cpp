#include "Visualization.h"

#include <cstdlib>
#include <stdexcept>

#if defined(__linux__)
#include <fcntl.h>
#include <pthread.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#endif

namespace flexbeam {
namespace examples {
namespace {

#if defined(__linux__)
/* Simbody forks simbody-visualizer inside the Visualizer constructor, and the child keeps what
it inherits: our stdout, so a pipe reader (`example --visualize | tail`) waited for the
window's end instead of ours, and a life of its own, since Simbody 3.7 cannot end it
(Visualizer::shutdown() first tells the GUI to stop communicating, then sends Shutdown, which
the GUI no longer reads: Simbody/Visualizer/src/VisualizerProtocol.cpp, shutdownGUI). A fork
handler prepares the child while a Visualizer is being made: its stdout becomes /dev/null and
it is sent SIGTERM when its parent ends, however that happens (return, exception, signal,
SIGKILL). Only async-signal-safe calls are made in the forked child. */
volatile bool preparingVisualizer = false;
pid_t visualizerParent = 0;

extern "C" void prepareVisualizerChild() {
    if (!preparingVisualizer) return;
    const int devNull = ::open("/dev/null", O_WRONLY);
    if (devNull >= 0) {
        ::dup2(devNull, STDOUT_FILENO);
        if (devNull != STDOUT_FILENO) ::close(devNull);
    }
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != visualizerParent) ::_exit(1);  // the parent ended before the prctl
}

/** The fork handler above is active during this object's life. */
class VisualizerChildPrepared {
public:
    VisualizerChildPrepared() {
        static const bool registered =
            ::pthread_atfork(nullptr, nullptr, prepareVisualizerChild) == 0;
        (void)registered;
        visualizerParent = ::getpid();
        preparingVisualizer = true;
    }
    ~VisualizerChildPrepared() { preparingVisualizer = false; }
    VisualizerChildPrepared(const VisualizerChildPrepared&) = delete;
    VisualizerChildPrepared& operator=(const VisualizerChildPrepared&) = delete;
};
#else
struct VisualizerChildPrepared {};
#endif

}  // namespace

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
    std::unique_ptr<SimTK::Visualizer> visualizer;
    {
        const VisualizerChildPrepared prepared;
        visualizer.reset(new SimTK::Visualizer(system));
    }
    visualizer->setMode(SimTK::Visualizer::RealTime);
    return visualizer;
}

}  // namespace examples
}  // namespace flexbeam
