#include "AtomicOutputFile.h"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include "CommandLine.h"

namespace flexbeam {
namespace examples {
namespace {

// The signal handler may only touch memory that is valid at any instant and call
// async-signal-safe functions (unlink, signal, raise): the paths live in a fixed table.
constexpr int kSlots = 8;
constexpr std::size_t kPathBytes = 4096;
char partialPaths[kSlots][kPathBytes];
volatile std::sig_atomic_t slotInUse[kSlots];
// Every signal whose default action ends the program, except those that cannot be caught
// (SIGKILL, SIGSTOP) and the crashes (SIGSEGV, SIGBUS, SIGFPE, SIGILL); SIGABRT is a failed
// assertion. SIGUSR1 was once missing, and `kill -USR1` left the .partial file behind.
const int kCleanupSignals[] = {SIGINT,  SIGTERM, SIGHUP,  SIGQUIT,   SIGUSR1, SIGUSR2, SIGALRM,
                               SIGPIPE, SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF, SIGABRT};

extern "C" void removePartialFilesAndReraise(int signal) {
    for (int i = 0; i < kSlots; ++i)
        if (slotInUse[i]) ::unlink(partialPaths[i]);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

int claimSlot(const std::string& partial) {
    static bool handlersInstalled = false;
    if (!handlersInstalled) {
        // Only where the signal still has its default action: an ignored one stays ignored
        // (SIGHUP under nohup), a handler already installed (a profiler's SIGPROF) stays.
        for (int s : kCleanupSignals) {
            struct sigaction current;
            if (::sigaction(s, nullptr, &current) != 0 || current.sa_handler != SIG_DFL)
                continue;
            struct sigaction cleanup = {};
            cleanup.sa_handler = removePartialFilesAndReraise;
            sigemptyset(&cleanup.sa_mask);
            ::sigaction(s, &cleanup, nullptr);
        }
        handlersInstalled = true;
    }
    if (partial.size() >= kPathBytes) return -1;  // too long to register: still written safely
    for (int i = 0; i < kSlots; ++i)
        if (!slotInUse[i]) {
            std::memcpy(partialPaths[i], partial.c_str(), partial.size() + 1);
            slotInUse[i] = 1;
            return i;
        }
    return -1;
}

bool isDirectory(const std::string& path) {
    struct stat info;
    return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

/** `path` resolved: the existing file with every symbolic link followed, else the existing
directory it names with the last component appended; unchanged if its directory is missing
(opening it fails then). */
std::string canonicalPath(const std::string& path) {
    char resolved[PATH_MAX];
    if (::realpath(path.c_str(), resolved)) return resolved;
    const std::size_t slash = path.rfind('/');
    const std::string directory = slash == std::string::npos ? "." : path.substr(0, slash + 1);
    if (!::realpath(directory.c_str(), resolved)) return path;
    return std::string(resolved) + "/" + path.substr(slash == std::string::npos ? 0 : slash + 1);
}

// The outputs open in this process: (canonical path, flag).
std::vector<std::pair<std::string, std::string>> openOutputs;

}  // namespace

AtomicOutputFile::AtomicOutputFile(const std::string& path, const std::string& flag)
    : path_(path), partial_(path + ".partial") {
    if (path.empty()) throw UsageError(flag + " needs a file path; got ''");
    if (isDirectory(path))
        throw UsageError(flag + " names a directory ('" + path + "'); give a file path");
    // Two outputs on one file would write one .partial file through two streams (garbled),
    // then rename it twice. Checked before anything is opened, so that nothing of the other
    // output is touched.
    canonical_ = canonicalPath(path);
    for (const auto& other : openOutputs)
        if (other.first == canonical_)
            throw UsageError(flag + " and " + other.second + " name the same file ('" +
                             canonical_ + "'); give each output its own file");
    openOutputs.emplace_back(canonical_, flag);
    signalSlot_ = claimSlot(partial_);
    out_.open(partial_);
    if (!out_) {
        discard();
        forget();  // the destructor does not run when the constructor throws
        throw UsageError("cannot write the output file '" + path + "' (give " + flag +
                         " a path in a writable directory)");
    }
}

AtomicOutputFile::~AtomicOutputFile() {
    if (!committed_) discard();
    forget();
}

void AtomicOutputFile::forget() {
    for (auto it = openOutputs.begin(); it != openOutputs.end(); ++it)
        if (it->first == canonical_) {
            openOutputs.erase(it);
            return;
        }
}

void AtomicOutputFile::discard() {
    if (out_.is_open()) out_.close();
    std::remove(partial_.c_str());
    if (signalSlot_ >= 0) slotInUse[signalSlot_] = 0;
    signalSlot_ = -1;
}

void AtomicOutputFile::commit() {
    out_.close();
    if (!out_ || std::rename(partial_.c_str(), path_.c_str()) != 0) {
        discard();
        throw std::runtime_error("could not finish writing '" + path_ + "'");
    }
    if (signalSlot_ >= 0) slotInUse[signalSlot_] = 0;
    signalSlot_ = -1;
    committed_ = true;
}

}  // namespace examples
}  // namespace flexbeam
