// The Princeton beam experiment (paper §3.2, Table 1; DESIGN.md §5): a cantilever whose root is
// rotated about the beam axis by theta, under a dead vertical tip load. At theta = 0 the load
// acts along the chord (strong bending, EI = 36.28 N m^2), at 90 deg along the thickness (weak,
// EI = 2.429 N m^2). Loads 4.448, 8.896 and 13.345 N (the paper's Table 1 prints kN, a typo).
// Each case is a static equilibrium solved by Newton on the total potential energy
// (flexbeam::solveStaticEquilibrium, generalized forces below 1e-6 N or N m; the largest
// residual left is printed). Outputs are tip
// displacements in the clamp frame (flap along the thickness, lag along the chord, axial) and
// the tip section's twist about the beam axis.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "Princeton.h"

namespace {

std::vector<int> parseList(const std::string& text) {
    std::vector<int> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        const long v = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || v < 1 || v > 50)
            throw std::invalid_argument("--beams needs a comma list of counts in [1, 50]; got '" + text + "'");
        values.push_back(int(v));
    }
    return values;
}

}  // namespace

int main(int argc, char** argv) {
    std::string out = "princeton.csv";
    std::vector<int> beamCounts = {1, 5};
    int modes = 2;
    const char* usage =
        "usage: princeton [--beams 1,5] [--modes K] [--out PATH]\n"
        "  --beams LIST  beams in series to compare (default 1,5)\n"
        "  --modes K     normal modes per beam (default 2)\n"
        "  --out PATH    CSV output (default princeton.csv in the working directory)\n";
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string flag = argv[i];
            const auto value = [&]() -> std::string {
                if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
                return argv[++i];
            };
            if (flag == "--help") { std::cout << usage; return 0; }
            else if (flag == "--beams") beamCounts = parseList(value());
            else if (flag == "--modes") {
                const std::string v = value();
                char* end = nullptr;
                modes = int(std::strtol(v.c_str(), &end, 10));
                if (v.empty() || *end != '\0' || modes < 0 || modes > 12)
                    throw std::invalid_argument("--modes needs a whole number in [0, 12]; got '" + v + "'");
            } else if (flag == "--out") out = value();
            else throw std::invalid_argument("unknown option '" + flag + "'");
        }
    } catch (const std::exception& e) {
        std::cerr << "princeton: " << e.what() << "\n" << usage;
        return 2;
    }
    const std::string partial = out + ".partial";  // renamed when complete
    std::ofstream csv(partial);
    if (!csv) {
        std::cerr << "princeton: cannot write the output file '" << out
                  << "' (use --out PATH with a writable location)\n";
        return 1;
    }
    csv << "load_N,theta_deg,beams,flap_m,lag_m,axial_m,twist_deg\n";
    csv.precision(8);
    std::printf("%7s %6s %5s %10s %10s %11s %9s\n", "load_N", "theta", "beams", "flap_m", "lag_m",
                "axial_m", "twist_deg");
    int failures = 0;
    double worstResidual = 0;
    try {
        for (double load : {4.448, 8.896, 13.345})
            for (int beams : beamCounts)
                for (int theta = 0; theta <= 90; theta += 15) {
                    const flexbeam::examples::PrincetonTip t =
                        flexbeam::examples::solvePrinceton(load, theta, beams, modes);
                    // A case beyond the model's range may stall at a larger residual: it is
                    // reported, but only cases within the range decide the exit status.
                    if (!t.converged && t.withinValidityRange) ++failures;
                    worstResidual = std::max(worstResidual, t.residual);
                    csv << load << ',' << theta << ',' << beams << ',' << t.flap << ',' << t.lag << ','
                        << t.axial << ',' << t.twistDeg << '\n';
                    std::printf("%7.3f %6d %5d %10.6f %10.6f %11.6f %9.4f%s%s\n", load, theta, beams,
                                t.flap, t.lag, t.axial, t.twistDeg, t.converged ? "" : "  NOT CONVERGED",
                                t.withinValidityRange ? "" : "  (beyond the validity range: use more beams)");
                }
    } catch (const std::exception& e) {
        std::cerr << "princeton: " << e.what() << "\n";
        csv.close();
        std::remove(partial.c_str());
        return 1;
    }
    csv.close();
    if (!csv || std::rename(partial.c_str(), out.c_str()) != 0) {
        std::cerr << "princeton: could not finish writing '" << out << "'\n";
        std::remove(partial.c_str());
        return 1;
    }
    std::cout << "largest generalized force left at equilibrium: " << worstResidual << "\n"
              << "wrote " << out << "\n";
    return failures == 0 ? 0 : 1;
}
