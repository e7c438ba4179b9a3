#ifndef FLEXBEAM_EXAMPLES_COMMON_ATOMICOUTPUTFILE_H_
#define FLEXBEAM_EXAMPLES_COMMON_ATOMICOUTPUTFILE_H_

/** @file
The examples' one output writer: a file that appears complete or not at all. */

#include <fstream>
#include <string>

namespace flexbeam {
namespace examples {

/** Text written to "<path>.partial" and renamed to `path` by commit(). The .partial file is
created by the constructor, so an unwritable path (missing directory, a directory, no
permission) fails before any work, with a UsageError naming `flag`. It is removed when the object
is destroyed uncommitted (an exception ended the run) and when the program is stopped by a signal
whose default action ends it (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM,
SIGPIPE, SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF, SIGABRT: the handler removes it, then lets the
signal end the program as it would have). A signal ignored or handled when the first file is
opened is left so. SIGKILL and a crash (SIGSEGV and the like) can leave it behind. Two live objects may not write one file: the
second throws a UsageError naming both flags when its path resolves (symbolic links and "."
followed, where the file or its directory exists) to the first's. */
class AtomicOutputFile {
public:
    AtomicOutputFile(const std::string& path, const std::string& flag);
    ~AtomicOutputFile();
    AtomicOutputFile(const AtomicOutputFile&) = delete;
    AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

    std::ostream& stream() { return out_; }
    const std::string& getPath() const { return path_; }
    /** Closes and renames into place; throws std::runtime_error if any write failed (the
    .partial file is then removed). */
    void commit();

private:
    void discard();
    void forget();  // removes this output from the table of open ones

    std::string path_, partial_, canonical_;
    std::ofstream out_;
    int signalSlot_ = -1;  // entry in the signal handler's table of files to remove
    bool committed_ = false;
};

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_COMMON_ATOMICOUTPUTFILE_H_
