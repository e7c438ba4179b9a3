// Campbell diagram of a uniform rotating cantilever (Campbell.h): every flap, lag and torsion
// frequency the linearized system has, for dimensionless spin delta = 0 ... 12, as CSV, and a
// table of the lowest ones. The speeds run in parallel on every core.
// Known: lambda(0) = 3.5160, 22.0345 (flap and lag); flap lambda = 4.1373 at delta = 2 and
// 13.1702 at delta = 12 (Wright et al. 1982); lag^2 = flap^2 - delta^2; torsion^2 grows by
// delta^2 (I3 - I2) / (I2 + I3) (the propeller moment). Exit status as CommandLine.h.

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "AtomicOutputFile.h"
#include "Campbell.h"
#include "CommandLine.h"
#include "MeshModes.h"

namespace {

void writeFamily(std::ostream& csv, double delta, const char* family,
                 const std::vector<double>& frequencies) {
    for (std::size_t i = 0; i < frequencies.size(); ++i)
        csv << delta << ',' << delta << ',' << i + 1 << ',' << family << ',' << frequencies[i]
            << ',' << frequencies[i] << '\n';
}

double first(const std::vector<double>& frequencies, std::size_t i) {
    return i < frequencies.size() ? frequencies[i] : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace flexbeam::examples;
    std::string out = "campbell.csv", axial = "inextensible";
    CampbellOptions options;
    CommandLine command("campbell",
                        "Flap, lag and torsion frequencies of a rotating cantilever against its "
                        "spin, from the library's linearization.");
    command.addCount("--beams", options.beams, 1, 50, "beams in series");
    command.addCount("--modes", options.bendingModes, 2, 20,
                     "normal modes per bending family (flap, lag) per beam");
    command.addCount("--torsion-modes", options.torsionModes, 0, 20,
                     "torsion normal modes per beam");
    command.addCount("--elements", options.elements, 2, 200,
                     "finite elements used to build each beam");
    command.addCount("--threads", options.threads, 0, 1024, "threads (0: every core)");
    command.addChoice("--axial", axial, {"inextensible", "dynamic"},
                      "axial model (inextensible: as the references; dynamic: the axial "
                      "vibration and stretch kept)");
    command.addOutputPath("--out", out, "CSV output");

    return runExample(command, argc, argv, [&] {
        options.axial = axial == "dynamic" ? flexbeam::AxialModel::Dynamic
                                           : flexbeam::AxialModel::Inextensible;
        requireElementsForModes(options.elements, options.bendingModes, options.torsionModes);
        AtomicOutputFile csv(out, "--out");  // fails here, before any work, if unwritable
        std::vector<double> spins;
        for (int step = 0; step <= 24; ++step) spins.push_back(0.5 * step);
        // The unit beam (Campbell.h): delta is the spin rate and lambda the frequency.
        const std::vector<CampbellPoint> diagram = calcCampbellDiagram(spins, options);

        csv.stream() << "spin_rad_s,delta,mode,direction,frequency_rad_s,lambda\n";
        csv.stream().precision(10);
        std::printf("%6s %10s %10s %10s %10s %10s\n", "delta", "flap1", "flap2", "lag1", "lag2",
                    "torsion1");
        for (const CampbellPoint& p : diagram) {
            writeFamily(csv.stream(), p.spin, "flap", p.flap);
            writeFamily(csv.stream(), p.spin, "lag", p.lag);
            writeFamily(csv.stream(), p.spin, "torsion", p.torsion);
            writeFamily(csv.stream(), p.spin, "axial", p.axial);
            std::printf("%6.1f %10.4f %10.4f %10.4f %10.4f %10.4f\n", p.spin, first(p.flap, 0),
                        first(p.flap, 1), first(p.lag, 0), first(p.lag, 1), first(p.torsion, 0));
        }
        csv.commit();
        std::cout << "wrote " << out << "\n";
        return int(kExitSuccess);
    });
}
