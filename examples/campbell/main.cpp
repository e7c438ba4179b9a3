// Campbell diagram of a uniform rotating cantilever (Campbell.h): the lowest flap and lag
// frequencies for dimensionless spin delta = 0 ... 12, as CSV and a table.
// Known: lambda(0) = 3.5160, 22.0345; flap omega^2 ~ omega_0^2 + 1.193 Omega^2 at small delta;
// lag softer (0.193). Exit status as CommandLine.h.

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "AtomicOutputFile.h"
#include "Campbell.h"
#include "CommandLine.h"

int main(int argc, char** argv) {
    using namespace flexbeam::examples;
    std::string out = "campbell.csv";
    CampbellOptions options;
    CommandLine command("campbell",
                        "Flap and lag frequencies of a rotating cantilever against its spin.");
    command.addCount("--beams", options.beams, 1, 50, "beams in series");
    command.addCount("--modes", options.modes, 2, 20, "normal modes per beam");
    command.addCount("--elements", options.elements, 2, 200,
                     "finite elements used to build each beam");
    command.addOutputPath("--out", out, "CSV output");

    return runExample(command, argc, argv, [&] {
        AtomicOutputFile csv(out, "--out");  // fails here, before any work, if unwritable
        csv.stream() << "spin_rad_s,delta,mode,direction,frequency_rad_s,lambda\n";
        csv.stream().precision(10);
        std::printf("%6s %10s %10s %10s %10s\n", "delta", "flap1", "flap2", "lag1", "lag2");
        for (int step = 0; step <= 24; ++step) {
            const double delta = 0.5 * step;
            // The unit beam (Campbell.h): delta is the spin rate and lambda the frequency.
            const std::vector<double> f =
                calcCampbellFrequencies(CampbellDirection::Flap, delta, options);
            const std::vector<double> l =
                calcCampbellFrequencies(CampbellDirection::Lag, delta, options);
            for (int mode = 0; mode < 2; ++mode) {
                csv.stream() << delta << ',' << delta << ',' << mode + 1 << ",flap," << f[mode]
                             << ',' << f[mode] << '\n';
                csv.stream() << delta << ',' << delta << ',' << mode + 1 << ",lag," << l[mode]
                             << ',' << l[mode] << '\n';
            }
            std::printf("%6.1f %10.4f %10.4f %10.4f %10.4f\n", delta, f[0], f[1], l[0], l[1]);
        }
        csv.commit();
        std::cout << "wrote " << out << "\n";
        return int(kExitSuccess);
    });
}
