// The Princeton beam experiment (Princeton.h): every load and root angle of the paper's Table 1
// for each count of beams in series, as a table and a CSV. Exit status as CommandLine.h; 1 also
// when a case within the validity range did not converge.

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "AtomicOutputFile.h"
#include "CommandLine.h"
#include "Princeton.h"

int main(int argc, char** argv) {
    using namespace flexbeam::examples;
    std::string out = "princeton.csv", axial = "dynamic";
    std::vector<int> beamCounts = {1, 5};
    int modes = 2;
    CommandLine command("princeton",
                        "Static tip deflections of the Princeton beam (loads 4.448, 8.896, "
                        "13.345 N; root angles 0-90 deg).");
    command.addCountList("--beams", beamCounts, 1, 50, "beams in series to compare");
    command.addCount("--modes", modes, 0, 12, "normal modes per beam");
    command.addChoice("--axial", axial, {"dynamic", "inextensible"},
                      "axial model (dynamic: the paper's; inextensible: no axial strain)");
    command.addOutputPath("--out", out, "CSV output");

    return runExample(command, argc, argv, [&] {
        AtomicOutputFile csv(out, "--out");  // fails here, before solving, if unwritable
        csv.stream() << "load_N,theta_deg,beams,flap_m,lag_m,axial_m,twist_deg\n";
        csv.stream().precision(8);
        std::printf("%7s %6s %5s %10s %10s %11s %9s\n", "load_N", "theta", "beams", "flap_m",
                    "lag_m", "axial_m", "twist_deg");
        int failures = 0;
        double worstResidual = 0;
        for (double load : {4.448, 8.896, 13.345})
            for (int beams : beamCounts)
                for (int theta = 0; theta <= 90; theta += 15) {
                    const PrincetonTip t = solvePrinceton(
                        load, theta, beams, modes, 1e-6,
                        axial == "dynamic" ? flexbeam::AxialModel::Dynamic
                                           : flexbeam::AxialModel::Inextensible);
                    // A case beyond the model's range may stall at a larger residual: it is
                    // reported, but only cases within the range decide the exit status.
                    if (!t.converged && t.withinValidityRange) ++failures;
                    worstResidual = std::max(worstResidual, t.residual);
                    csv.stream() << load << ',' << theta << ',' << beams << ',' << t.flap << ','
                                 << t.lag << ',' << t.axial << ',' << t.twistDeg << '\n';
                    std::printf("%7.3f %6d %5d %10.6f %10.6f %11.6f %9.4f%s%s\n", load, theta,
                                beams, t.flap, t.lag, t.axial, t.twistDeg,
                                t.converged ? "" : "  NOT CONVERGED",
                                t.withinValidityRange
                                    ? ""
                                    : "  (beyond the validity range: use more beams)");
                }
        std::cout << "largest generalized force left at equilibrium: " << worstResidual << "\n";
        // A table with unconverged cases in it is not a result: the earlier file stays (the
        // uncommitted .partial is removed when csv goes out of scope).
        if (failures > 0) {
            std::cerr << "princeton: " << failures
                      << " case(s) within the validity range did not converge\n";
            return int(kExitRunFailed);
        }
        csv.commit();
        std::cout << "wrote " << out << "\n";
        return int(kExitSuccess);
    });
}
