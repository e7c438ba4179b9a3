// A pretwisted, tapered rotor blade from a station table (blade.csv, made-up data) on a hub
// with precone, spun up under gravity: tip flap, lag and twist, root loads and hub torque to
// CSV; then the Campbell diagram of the assembled rotor at a few speeds, from the library's
// linearization (Rotor.h). Exit status as CommandLine.h.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "AtomicOutputFile.h"
#include "CommandLine.h"
#include "MeshModes.h"
#include "Rotor.h"

namespace {

double first(const std::vector<double>& frequencies, std::size_t i) {
    return i < frequencies.size() ? frequencies[i] : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace flexbeam::examples;
    RotorOptions options;
    options.bladeTable = FLEXBEAM_ROTOR_BLADE_TABLE;
    std::string out = "rotor.csv", campbellOut = "rotor-campbell.csv";
    bool noGravity = false;
    CommandLine command("rotor",
                        "A pretwisted, tapered blade from a station table on a hub with precone: "
                        "spin-up history and the rotor's Campbell diagram.");
    command.addInputPath("--table", options.bladeTable, "blade station table (CSV)");
    command.addCount("--beams", options.beams, 1, 50, "beams in series along the blade");
    command.addCount("--modes", options.bendingModes, 1, 20,
                     "normal modes per bending family (flap, lag) per beam");
    command.addCount("--torsion-modes", options.torsionModes, 0, 20, "torsion modes per beam");
    command.addCount("--elements", options.elements, 2, 200, "finite elements per beam");
    command.addNumber("--precone", options.preconeDegrees, NumberRange::between(-29, 29),
                      "precone [deg]");
    command.addNumber("--omega", options.finalRate, NumberRange::between(-100, 100),
                      "final hub rate [rad/s]");
    command.addNumber("--T", options.spinUpTime, NumberRange::positive(1e4), "spin-up time [s]");
    command.addNumber("--duration", options.duration, NumberRange::positive(1e4),
                      "simulated time [s]");
    command.addSwitch("--no-gravity", noGravity, "switch gravity off");
    command.addOutputPath("--out", out, "spin-up CSV output");
    command.addOutputPath("--campbell-out", campbellOut, "Campbell diagram CSV output");

    return runExample(command, argc, argv, [&] {
        options.gravity = !noGravity;
        requireElementsForModes(options.elements, options.bendingModes, options.torsionModes);
        AtomicOutputFile csv(out, "--out");  // fail before any work if unwritable
        AtomicOutputFile campbellCsv(campbellOut, "--campbell-out");
        csv.stream() << "t,hub_angle_rad,hub_rate_rad_s,tip_flap_m,tip_lag_m,tip_twist_rad,"
                        "root_torsion_Nm,root_flap_moment_Nm,root_lag_moment_Nm,"
                        "root_axial_force_N,hub_torque_Nm,energy_J\n";
        csv.stream().precision(10);
        double peakFlap = 0, peakLag = 0, peakTwist = 0;
        const RotorRun run = runRotorSpinUp(options, [&](const RotorSample& s) {
            csv.stream() << s.t << ',' << s.hubAngle << ',' << s.hubRate << ',' << s.flap << ','
                         << s.lag << ',' << s.twist << ',' << s.rootTorsion << ','
                         << s.rootFlapMoment << ',' << s.rootLagMoment << ','
                         << s.rootAxialForce << ',' << s.hubTorque << ',' << s.energy << '\n';
            if (std::abs(s.flap) > std::abs(peakFlap)) peakFlap = s.flap;
            if (std::abs(s.lag) > std::abs(peakLag)) peakLag = s.lag;
            if (std::abs(s.twist) > std::abs(peakTwist)) peakTwist = s.twist;
        });
        const RotorSample& last = run.samples.back();
        std::printf("spin-up to %.3g rad/s in %.3g s: %lld steps; peak tip flap %.6f m, lag %.6f m, "
                    "twist %.6f rad; at t = %.3g s root flap moment %.6g N m, lag moment %.6g N m%s\n",
                    options.finalRate, options.spinUpTime, run.steps, peakFlap, peakLag, peakTwist,
                    last.t, last.rootFlapMoment, last.rootLagMoment,
                    run.withinValidityRange ? "" : " (beyond the validity range: more beams)");

        std::vector<double> spins;
        for (int i = 0; i <= 4; ++i) spins.push_back(options.finalRate * i / 3.0);
        const std::vector<RotorCampbellPoint> diagram = calcRotorCampbell(options, spins);
        campbellCsv.stream() << "spin_rad_s,family,mode,frequency_rad_s\n";
        campbellCsv.stream().precision(10);
        std::printf("%10s %10s %10s %10s %10s %10s\n", "Omega", "flap1", "lag1", "flap2",
                    "torsion1", "1/rev");
        for (const RotorCampbellPoint& p : diagram) {
            const std::pair<const char*, const std::vector<double>*> families[] = {
                {"flap", &p.flap}, {"lag", &p.lag}, {"torsion", &p.torsion}, {"axial", &p.axial}};
            for (const auto& f : families)
                for (std::size_t i = 0; i < f.second->size(); ++i)
                    campbellCsv.stream() << p.spin << ',' << f.first << ',' << i + 1 << ','
                                         << (*f.second)[i] << '\n';
            std::printf("%10.4f %10.4f %10.4f %10.4f %10.4f %10.4f\n", p.spin, first(p.flap, 0),
                        first(p.lag, 0), first(p.flap, 1), first(p.torsion, 0), std::abs(p.spin));
        }
        csv.commit();
        campbellCsv.commit();
        std::cout << "wrote " << out << " and " << campbellOut << "\n";
        return int(kExitSuccess);
    });
}
