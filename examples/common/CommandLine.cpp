#include "CommandLine.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <utility>

namespace flexbeam {
namespace examples {
namespace {

std::string shortNumber(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    return text;
}

// strtod and strtoll skip leading blanks and accept a trailing remainder; a command-line value
// must be the number and nothing else.
bool startsLikeANumber(const std::string& text) {
    return !text.empty() && !std::isspace(static_cast<unsigned char>(text[0]));
}

bool readWholeNumber(const std::string& text, long long& value) {
    if (!startsLikeANumber(text)) return false;
    errno = 0;
    char* end = nullptr;
    value = std::strtoll(text.c_str(), &end, 10);
    return errno == 0 && end != text.c_str() && *end == '\0';
}

bool readFiniteNumber(const std::string& text, double& value) {
    if (!startsLikeANumber(text)) return false;
    errno = 0;
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    // ERANGE: overflow, or underflow to a denormal or zero; neither is the number typed.
    return errno == 0 && end != text.c_str() && *end == '\0' && std::isfinite(value);
}

int readCount(const std::string& flag, const std::string& text, int lowest, int highest,
              const std::string& what) {
    long long value = 0;
    if (!readWholeNumber(text, value) || value < lowest || value > highest)
        throw UsageError(flag + " needs " + what + " in [" + std::to_string(lowest) + ", " +
                         std::to_string(highest) + "]; got '" + text + "'");
    return int(value);
}

}  // namespace

bool NumberRange::contains(double x) const {
    return (lowestExcluded ? x > lowest : x >= lowest) && x <= highest;
}

std::string NumberRange::describe() const {
    return (lowestExcluded ? "(" : "[") + shortNumber(lowest) + ", " + shortNumber(highest) + "]";
}

CommandLine::CommandLine(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {}

void CommandLine::add(Flag flag) {
    for (const Flag& f : flags_)
        if (f.name == flag.name) throw std::logic_error("flag " + flag.name + " registered twice");
    flags_.push_back(std::move(flag));
}

void CommandLine::addCount(const std::string& flag, int& target, int lowest, int highest,
                           const std::string& help) {
    add({flag, "N", help + " [" + std::to_string(lowest) + ", " + std::to_string(highest) +
                        "] (default " + std::to_string(target) + ")",
         [&target, flag, lowest, highest](const std::string& text) {
             target = readCount(flag, text, lowest, highest, "a whole number");
         },
         nullptr});
}

void CommandLine::addCountOrAuto(const std::string& flag, int& target, int automatic,
                                 int lowest, int highest, const std::string& automaticMeans,
                                 const std::string& help) {
    const std::string shown = target == automatic ? "auto: " + automaticMeans
                                                  : std::to_string(target);
    add({flag, "N", help + " [" + std::to_string(lowest) + ", " + std::to_string(highest) +
                        "] or auto (default " + shown + ")",
         [&target, flag, automatic, lowest, highest](const std::string& text) {
             target = text == "auto" ? automatic
                                     : readCount(flag, text, lowest, highest,
                                                 "a whole number or auto");
         },
         nullptr});
}

void CommandLine::addCountList(const std::string& flag, std::vector<int>& target, int lowest,
                               int highest, const std::string& help) {
    std::string defaults;
    for (int v : target) defaults += (defaults.empty() ? "" : ",") + std::to_string(v);
    add({flag, "LIST", help + ", each in [" + std::to_string(lowest) + ", " +
                           std::to_string(highest) + "] (default " + defaults + ")",
         [&target, flag, lowest, highest](const std::string& text) {
             std::vector<int> values;
             std::string item;
             std::stringstream in(text);
             // getline drops a trailing empty item ("1,"): count the separators instead.
             const std::size_t items = std::size_t(std::count(text.begin(), text.end(), ',')) + 1;
             while (std::getline(in, item, ','))
                 values.push_back(readCount(flag, item, lowest, highest,
                                            "a comma-separated list of whole numbers"));
             if (text.empty() || values.size() != items)
                 throw UsageError(flag + " needs a comma-separated list of whole numbers in [" +
                                  std::to_string(lowest) + ", " + std::to_string(highest) +
                                  "]; got '" + text + "'");
             target = values;
         },
         nullptr});
}

void CommandLine::addNumber(const std::string& flag, double& target, NumberRange range,
                            const std::string& help) {
    add({flag, "X", help + " " + range.describe() + " (default " + shortNumber(target) + ")",
         [&target, flag, range](const std::string& text) {
             double value = 0;
             if (!readFiniteNumber(text, value) || !range.contains(value))
                 throw UsageError(flag + " needs a number in " + range.describe() + "; got '" +
                                  text + "'");
             target = value;
         },
         nullptr});
}

void CommandLine::addChoice(const std::string& flag, std::string& target,
                            std::vector<std::string> choices, const std::string& help) {
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : " or ") + c;
    add({flag, "NAME", help + ": " + list + " (default " + target + ")",
         [&target, flag, choices, list](const std::string& text) {
             for (const std::string& c : choices)
                 if (text == c) { target = text; return; }
             throw UsageError(flag + " needs " + list + "; got '" + text + "'");
         },
         nullptr});
}

void CommandLine::addOutputPath(const std::string& flag, std::string& target,
                                const std::string& help) {
    add({flag, "PATH", help + " (default " + target + ")",
         [&target, flag](const std::string& text) {
             if (text.empty()) throw UsageError(flag + " needs a file path; got ''");
             target = text;
         },
         nullptr});
}

void CommandLine::addInputPath(const std::string& flag, std::string& target,
                               const std::string& help) {
    add({flag, "PATH", help + " (default " + target + ")",
         [&target, flag](const std::string& text) {
             // An ifstream opens a directory without complaint; reading it fails later, as a
             // run failure.
             struct stat info;
             if (::stat(text.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
                 throw UsageError(flag + " needs a readable file; '" + text +
                                  "' is a directory");
             if (!std::ifstream(text))
                 throw UsageError(flag + " needs a readable file; cannot read '" + text + "'");
             target = text;
         },
         nullptr});
}

void CommandLine::addSwitch(const std::string& flag, bool& target, const std::string& help) {
    add({flag, "", help, nullptr, [&target] { target = true; }});
}

bool CommandLine::parse(int argc, const char* const* argv) const {
    for (int i = 1; i < argc; ++i) {
        const std::string name = argv[i];
        if (name == "--help" || name == "-h") {
            std::cout << usage();
            return false;
        }
        const Flag* flag = nullptr;
        for (const Flag& f : flags_)
            if (f.name == name) flag = &f;
        if (!flag) throw UsageError("unknown option '" + name + "'");
        if (flag->set) {
            flag->set();
            continue;
        }
        if (i + 1 >= argc) throw UsageError(name + " needs a value");
        flag->read(argv[++i]);
    }
    return true;
}

std::string CommandLine::usage() const {
    std::ostringstream text;
    text << "usage: " << program_ << " [options]\n" << summary_ << "\n";
    for (const Flag& f : flags_) {
        std::string left = "  " + f.name + (f.valueName.empty() ? "" : " " + f.valueName);
        if (left.size() < 22) left.resize(22, ' ');
        else left += "\n" + std::string(22, ' ');
        text << left << ' ' << f.help << "\n";
    }
    text << "  --help               this text\n"
         << "exit status: 0 success, 1 the run failed (diverged, not converged, or an error),\n"
         << "             2 bad command line or output path (nothing was run)\n";
    return text.str();
}

int runExample(const CommandLine& commandLine, int argc, const char* const* argv,
               const std::function<int()>& body) {
    const std::string& program = commandLine.getProgram();
    try {
        if (!commandLine.parse(argc, argv)) return kExitSuccess;
        return body();
    } catch (const UsageError& e) {
        std::cerr << program << ": " << e.what() << " (see " << program << " --help)\n";
        return kExitUsage;
    } catch (const std::exception& e) {
        std::cerr << program << ": " << e.what() << "\n";
        return kExitRunFailed;
    }
}

}  // namespace examples
}  // namespace flexbeam
