// The planar spin-up benchmark of the paper (§3.2) with the literature's definitions
// (docs/simbody.md §5). Run with --help for the flags.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "SpinUp.h"

namespace {

using flexbeam::examples::SpinUpOptions;

const char* kUsage =
    "usage: spinup [options]\n"
    "  --beams N      beams in series (default 1)\n"
    "  --modes K      normal modes per beam (default 2)\n"
    "  --linear       classical linear floating-frame model (no second-order terms)\n"
    "  --axial MODE   inextensible (default: no axial vibration) or dynamic (the paper's model)\n"
    "  --E VALUE      Young's modulus [Pa] (default 6.8952e10, the classic benchmark)\n"
    "  --omega VALUE  final spin rate [rad/s] (default 4)\n"
    "  --T VALUE      spin-up time [s] (default 15)\n"
    "  --duration S   simulated time [s] (default 20)\n"
    "  --out PATH     CSV output (default spinup.csv in the working directory)\n"
    "  --integrator I rkmerson (default) or cpodes\n"
    "  --accuracy A   integrator accuracy (default 1e-6)\n"
    "  --stiffness-damping BETA  damping D = BETA K [s] (default 0: undamped, the benchmark)\n"
    "  --visualize    show the run in simbody-visualizer\n"
    "  --help         this text\n";

double parseNumber(const std::string& flag, const char* text, bool positive) {
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(value) || (positive && value <= 0))
        throw std::invalid_argument(flag + " needs a " + (positive ? "positive " : "") +
                                    "number; got '" + text + "'");
    return value;
}

int parseCount(const std::string& flag, const char* text, int minimum) {
    const double value = parseNumber(flag, text, false);
    if (value != std::floor(value) || value < minimum || value > 1000)
        throw std::invalid_argument(flag + " needs a whole number >= " + std::to_string(minimum) +
                                    "; got '" + text + "'");
    return int(value);
}

}  // namespace

int main(int argc, char** argv) {
    SpinUpOptions options;
    std::string out = "spinup.csv";
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string flag = argv[i];
            const auto value = [&]() -> const char* {
                if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
                return argv[++i];
            };
            if (flag == "--help") { std::cout << kUsage; return 0; }
            else if (flag == "--beams") options.beams = parseCount(flag, value(), 1);
            else if (flag == "--modes") options.modes = parseCount(flag, value(), 0);
            else if (flag == "--linear") options.linear = true;
            else if (flag == "--axial") {
                const std::string mode = value();
                if (mode == "inextensible") options.axial = flexbeam::AxialModel::Inextensible;
                else if (mode == "dynamic") options.axial = flexbeam::AxialModel::Dynamic;
                else throw std::invalid_argument("--axial must be inextensible or dynamic; got '" + mode + "'");
            }
            else if (flag == "--E") options.youngsModulus = parseNumber(flag, value(), true);
            else if (flag == "--omega") options.omega = parseNumber(flag, value(), false);
            else if (flag == "--T") options.spinUpTime = parseNumber(flag, value(), true);
            else if (flag == "--duration") options.duration = parseNumber(flag, value(), true);
            else if (flag == "--out") out = value();
            else if (flag == "--stiffness-damping") {
                options.stiffnessDamping = parseNumber(flag, value(), false);
                if (options.stiffnessDamping < 0)
                    throw std::invalid_argument("--stiffness-damping must be >= 0 (0: undamped)");
            }
            else if (flag == "--accuracy") {
                options.accuracy = parseNumber(flag, value(), true);
                if (options.accuracy >= 1)
                    throw std::invalid_argument("--accuracy must be below 1 (a relative tolerance)");
            }
            else if (flag == "--visualize") options.visualize = true;
            else if (flag == "--integrator") {
                options.integrator = value();
                if (options.integrator != "rkmerson" && options.integrator != "cpodes")
                    throw std::invalid_argument("--integrator must be rkmerson or cpodes");
            }
            else throw std::invalid_argument("unknown option '" + flag + "'");
        }
    } catch (const std::exception& e) {
        std::cerr << "spinup: " << e.what() << "\n" << kUsage;
        return 2;
    }

    // Write to a temporary file beside the target and rename at the end: the CSV is never
    // left half-written, and an unwritable path fails before simulating.
    const std::string partial = out + ".partial";
    std::ofstream csv(partial);
    if (!csv) {
        std::cerr << "spinup: cannot write the output file '" << out
                  << "' (use --out PATH with a writable location)\n";
        return 1;
    }
    csv << "t,tip_transverse_m,tip_axial_m,theta_rad\n";
    csv.precision(10);
    try {
        std::cout << "FlexBeam planar spin-up: " << options.beams << " beam(s) x "
                  << options.modes << " mode(s), " << (options.linear ? "linear FFR" : "second order")
                  << (options.axial == flexbeam::AxialModel::Inextensible ? ", inextensible axis" : ", dynamic axial")
                  << ", E = " << options.youngsModulus << " Pa, Omega = " << options.omega
                  << " rad/s, T = " << options.spinUpTime << " s, " << options.duration
                  << " s simulated\n";
        const auto result = flexbeam::examples::runSpinUp(
            options, [&](const flexbeam::examples::SpinUpSample& s) {
                csv << s.time << ',' << s.tipTransverse << ',' << s.tipAxial << ',' << s.theta
                    << '\n';
            });
        csv.close();
        if (!csv || std::rename(partial.c_str(), out.c_str()) != 0) {
            std::cerr << "spinup: could not finish writing '" << out << "'\n";
            std::remove(partial.c_str());
            return 1;
        }
        if (result.diverged)
            std::cout << "diverged: the tip deflection grew beyond the limit at t = "
                      << result.samples.back().time << " s\n";
        std::cout << "wrote " << out << " (" << result.samples.size() << " samples, "
                  << result.steps << " integrator steps)\n";
        std::printf("max_tip_deflection_m=%.6f at_t_s=%.3f\n", result.maxDeflection,
                    result.timeOfMax);
    } catch (const std::exception& e) {
        csv.close();
        std::remove(partial.c_str());
        std::cerr << "spinup: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
