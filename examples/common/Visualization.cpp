#include "Visualization.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace flexbeam {
namespace examples {
namespace {

/** While alive, this process's standard output is /dev/null (when it can be opened), so that
a child forked meanwhile inherits /dev/null instead of it. Simbody forks simbody-visualizer
inside the Visualizer constructor and the child keeps every inherited descriptor: had it our
stdout, a pipe reader (`example --visualize | tail`) would wait for the child's end, not ours. */
class StdoutHiddenFromChildren {
public:
    StdoutHiddenFromChildren() {
        std::cout.flush();
        std::fflush(stdout);  // nothing buffered is written to /dev/null or twice
        const int devNull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
        if (devNull < 0) return;
        saved_ = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 0);  // not inherited by the child
        if (saved_ >= 0 && ::dup2(devNull, STDOUT_FILENO) < 0) {
            ::close(saved_);
            saved_ = -1;
        }
        ::close(devNull);
    }
    ~StdoutHiddenFromChildren() {
        if (saved_ < 0) return;
        ::dup2(saved_, STDOUT_FILENO);
        ::close(saved_);
    }
    StdoutHiddenFromChildren(const StdoutHiddenFromChildren&) = delete;
    StdoutHiddenFromChildren& operator=(const StdoutHiddenFromChildren&) = delete;

private:
    int saved_ = -1;
};

/** The processes whose parent is this one, from /proc (empty where there is no /proc). */
std::vector<pid_t> childProcesses() {
    std::vector<pid_t> children;
    DIR* proc = ::opendir("/proc");
    if (!proc) return children;
    while (const dirent* entry = ::readdir(proc)) {
        const pid_t pid = pid_t(std::atol(entry->d_name));
        if (pid <= 0) continue;
        std::ifstream stat("/proc/" + std::string(entry->d_name) + "/stat");
        std::string line;
        if (!std::getline(stat, line)) continue;
        // "pid (command) state ppid ...": the command may hold blanks and parentheses.
        const std::size_t close = line.rfind(')');
        if (close == std::string::npos) continue;
        char state = 0;
        long parent = 0;
        if (std::sscanf(line.c_str() + close + 1, " %c %ld", &state, &parent) == 2 &&
            parent == long(::getpid()))
            children.push_back(pid);
    }
    ::closedir(proc);
    return children;
}

// The simbody-visualizer processes started here; ended when the program exits.
std::vector<pid_t> visualizerProcesses;

/** Simbody 3.7 cannot end simbody-visualizer itself: Visualizer::shutdown() first tells the GUI to
stop communicating, then sends Shutdown, which the GUI no longer reads, and the window waits for
a key press (Simbody/Visualizer/src/VisualizerProtocol.cpp, shutdownGUI). So its process is
ended here, at exit, once every Visualizer is gone (killing it while one is alive would make
Simbody's next write to its pipe raise SIGPIPE). */
extern "C" void endVisualizerProcesses() {
    for (const pid_t pid : visualizerProcesses) {
        ::kill(pid, SIGTERM);
        // Reap it; a process that ignores SIGTERM for a second is killed.
        for (int tries = 0; ::waitpid(pid, nullptr, WNOHANG) == 0; ++tries) {
            if (tries == 100) {
                ::kill(pid, SIGKILL);
                ::waitpid(pid, nullptr, 0);
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
    visualizerProcesses.clear();
}

/** Records the children started since `before` as visualizer processes to end at exit. */
void endAtExitTheChildrenNotIn(const std::vector<pid_t>& before) {
    static const bool registered = std::atexit(endVisualizerProcesses) == 0;
    if (!registered) return;
    for (const pid_t pid : childProcesses())
        if (std::find(before.begin(), before.end(), pid) == before.end())
            visualizerProcesses.push_back(pid);
}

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
    const std::vector<pid_t> before = childProcesses();
    {
        const StdoutHiddenFromChildren hidden;
        visualizer.reset(new SimTK::Visualizer(system));
    }
    // Simbody leaves the window open after the program ends (and with it our stderr): the
    // program's exit ends it.
    endAtExitTheChildrenNotIn(before);
    visualizer->setMode(SimTK::Visualizer::RealTime);
    return visualizer;
}

}  // namespace examples
}  // namespace flexbeam
