// Campbell diagram of a uniform rotating cantilever (Campbell.h): the lowest flap and lag
// frequencies for dimensionless spin delta = 0 ... 12, as CSV and a table.
// Known: lambda(0) = 3.5160, 22.0345; flap omega^2 ~ omega_0^2 + 1.193 Omega^2 at small delta;
// lag softer (0.193).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "Campbell.h"

int main(int argc, char** argv) {
    std::string out = "campbell.csv";
    flexbeam::examples::CampbellOptions options;
    const char* usage =
        "usage: campbell [--beams N] [--modes K] [--elements N] [--out PATH]\n"
        "  --beams N      beams in series (default 1)\n"
        "  --modes K      normal modes per beam (default 4)\n"
        "  --elements N   finite elements used to build each beam (default 16)\n"
        "  --out PATH     CSV output (default campbell.csv in the working directory)\n";
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string flag = argv[i];
            const auto count = [&](int lo, int hi) {
                if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
                const std::string v = argv[++i];
                char* end = nullptr;
                const long x = std::strtol(v.c_str(), &end, 10);
                if (v.empty() || *end != '\0' || x < lo || x > hi)
                    throw std::invalid_argument(flag + " needs a whole number in [" +
                                                std::to_string(lo) + ", " + std::to_string(hi) +
                                                "]; got '" + v + "'");
                return int(x);
            };
            if (flag == "--help") { std::cout << usage; return 0; }
            else if (flag == "--beams") options.beams = count(1, 50);
            else if (flag == "--modes") options.modes = count(2, 20);
            else if (flag == "--elements") options.elements = count(2, 200);
            else if (flag == "--out") {
                if (i + 1 >= argc) throw std::invalid_argument("--out needs a value");
                out = argv[++i];
            } else throw std::invalid_argument("unknown option '" + flag + "'");
        }
    } catch (const std::exception& e) {
        std::cerr << "campbell: " << e.what() << "\n" << usage;
        return 2;
    }
    const std::string partial = out + ".partial";
    std::ofstream csv(partial);
    if (!csv) {
        std::cerr << "campbell: cannot write the output file '" << out
                  << "' (use --out PATH with a writable location)\n";
        return 1;
    }
    csv << "spin_rad_s,delta,mode,direction,frequency_rad_s,lambda\n";
    csv.precision(10);
    std::printf("%6s %10s %10s %10s %10s\n", "delta", "flap1", "flap2", "lag1", "lag2");
    try {
    for (int step = 0; step <= 24; ++step) {
        const double delta = 0.5 * step;
        // The unit beam (Campbell.h): delta is the spin rate and lambda the frequency.
        using flexbeam::examples::CampbellDirection;
        const std::vector<double> f = calcCampbellFrequencies(CampbellDirection::Flap, delta, options);
        const std::vector<double> l = calcCampbellFrequencies(CampbellDirection::Lag, delta, options);
        for (int mode = 0; mode < 2; ++mode) {
            csv << delta << ',' << delta << ',' << mode + 1 << ",flap," << f[mode] << ',' << f[mode] << '\n';
            csv << delta << ',' << delta << ',' << mode + 1 << ",lag," << l[mode] << ',' << l[mode] << '\n';
        }
        std::printf("%6.1f %10.4f %10.4f %10.4f %10.4f\n", delta, f[0], f[1], l[0], l[1]);
    }
    } catch (const std::exception& e) {
        csv.close();
        std::remove(partial.c_str());
        std::cerr << e.what() << "\n";
        return 1;
    }
    csv.close();
    if (!csv || std::rename(partial.c_str(), out.c_str()) != 0) {
        std::cerr << "campbell: could not finish writing '" << out << "'\n";
        std::remove(partial.c_str());
        return 1;
    }
    std::cout << "wrote " << out << "\n";
    return 0;
}
