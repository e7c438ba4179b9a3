#ifndef FLEXBEAM_EXAMPLES_COMMON_COMMANDLINE_H_
#define FLEXBEAM_EXAMPLES_COMMON_COMMANDLINE_H_

/** @file
The examples' one command-line parser: typed flags with bounds, a generated help text, one error
wording ("<program>: <flag> needs ...; got '<text>'") and one set of exit codes. A value is read
whole and checked before it is converted, so no number is truncated or wrapped on its way in
(e.g. `--modes 4294967298` is out of range, not 2). */

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace flexbeam {
namespace examples {

/** Exit status of every example and of the benchmark. */
enum ExitCode : int {
    kExitSuccess = 0,  ///< the run finished and its result is valid
    kExitRunFailed = 1,  ///< the run failed, diverged or did not converge: do not use its output
    kExitUsage = 2       ///< bad command line (flag, value or output path); nothing was run
};

/** A command-line value that is not acceptable; the message names the flag. */
class UsageError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/** Closed or half-open interval of accepted numbers. */
struct NumberRange {
    double lowest = -std::numeric_limits<double>::max();
    double highest = std::numeric_limits<double>::max();
    bool lowestExcluded = false;  ///< (lowest, highest] instead of [lowest, highest]

    static NumberRange positive(double highest) { return {0.0, highest, true}; }
    static NumberRange between(double lowest, double highest) { return {lowest, highest, false}; }
    bool contains(double x) const;
    std::string describe() const;  ///< e.g. "(0, 1e+06]"
};

class CommandLine {
public:
    /** `program` prefixes every message; `summary` opens the help text. */
    CommandLine(std::string program, std::string summary);

    /** Whole number in [lowest, highest]. */
    void addCount(const std::string& flag, int& target, int lowest, int highest,
                  const std::string& help);
    /** Whole number in [lowest, highest], or `auto` for `automatic` (the library's choice,
    e.g. ReductionOptions::kAutomatic; `automaticMeans` says what it resolves to in the help). */
    void addCountOrAuto(const std::string& flag, int& target, int automatic, int lowest,
                        int highest, const std::string& automaticMeans, const std::string& help);
    /** Comma-separated whole numbers, each in [lowest, highest]; at least one. */
    void addCountList(const std::string& flag, std::vector<int>& target, int lowest, int highest,
                      const std::string& help);
    /** Finite number within `range`. */
    void addNumber(const std::string& flag, double& target, NumberRange range,
                   const std::string& help);
    /** One of `choices`. */
    void addChoice(const std::string& flag, std::string& target,
                   std::vector<std::string> choices, const std::string& help);
    /** A path to write; must not be empty (it is opened before any work starts). */
    void addOutputPath(const std::string& flag, std::string& target, const std::string& help);
    /** A file the example reads: it must exist and be readable when the flag is parsed. */
    void addInputPath(const std::string& flag, std::string& target, const std::string& help);
    /** A flag without value that sets `target` to true. */
    void addSwitch(const std::string& flag, bool& target, const std::string& help);

    /** Reads argv into the registered targets. Returns false after printing the help text for
    `--help` (the caller exits with kExitSuccess); throws UsageError for anything else it does
    not accept. */
    bool parse(int argc, const char* const* argv) const;

    std::string usage() const;
    const std::string& getProgram() const { return program_; }

private:
    struct Flag {
        std::string name, valueName, help;
        std::function<void(const std::string&)> read;  // empty for a switch
        std::function<void()> set;                     // the switch's action
    };
    void add(Flag flag);

    std::string program_, summary_;
    std::vector<Flag> flags_;
};

/** Runs an example: parses `commandLine`, then `body`, and maps the outcome to an ExitCode.
A UsageError (from the parser or from `body`, e.g. an unwritable --out) prints the message and
where the help is, and returns kExitUsage; any other exception prints "<program>: <message>" and
returns kExitRunFailed; otherwise `body`'s own status is returned. */
int runExample(const CommandLine& commandLine, int argc, const char* const* argv,
               const std::function<int()>& body);

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_COMMON_COMMANDLINE_H_
