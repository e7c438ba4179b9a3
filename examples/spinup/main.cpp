// The planar spin-up benchmark of the paper (§3.2) with the literature's definitions
// (docs/simbody.md §5). Run with --help for the flags; the exit status is that of CommandLine.h
// (1 also when the run diverges).

#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>

#include "AtomicOutputFile.h"
#include "CommandLine.h"
#include "SpinUp.h"

int main(int argc, char** argv) {
    using namespace flexbeam::examples;
    SpinUpOptions options;  // the library's recommended model: cantilever modes, field order 3
    std::string out = "spinup.csv", axial = "inextensible", basis = "auto";
    bool linear = false;
    constexpr int kAuto = flexbeam::ReductionOptions::kAutomatic;
    CommandLine command("spinup", "The planar spin-up of a flexible beam on a prescribed hub.");
    command.addCount("--beams", options.beams, 1, 100, "beams in series");
    command.addCountOrAuto("--modes", options.modes, kAuto, 0, 20,
                           "the library's: 2 (0 with --basis free-tip)",
                           "normal modes per beam (in cantilever modes: the last beam's only "
                           "coordinates, at least 1)");
    command.addSwitch("--linear", linear,
                      "classical linear floating-frame model (field order 1: no second-order "
                      "terms)");
    command.addCountOrAuto("--field-order", options.fieldOrder, kAuto, 1,
                           flexbeam::ReductionOptions::kMaxFieldOrder,
                           "the library's: 3 for one beam in cantilever modes, 2 otherwise",
                           "order of the field in the section angle (1: linear, 2: the paper's; "
                           "3 to 5: one beam in cantilever modes, docs/theory.md §14)");
    command.addChoice("--axial", axial, {"inextensible", "dynamic"},
                      "axial model (inextensible: no axial vibration; dynamic: the paper's)");
    command.addChoice("--basis", basis, {"auto", "free-tip", "craig-bampton", "cantilever"},
                      "reduction basis (auto: the library's choice, cantilever modes for this "
                      "free tip; cantilever: the last beam's modes alone, without tip "
                      "coordinates or tip body; free-tip: the tip-free beam's modes with the "
                      "tip's coordinates; craig-bampton: the paper's)");
    command.addNumber("--E", options.youngsModulus, NumberRange::between(1e6, 1e13),
                      "Young's modulus [Pa]; the classic benchmark's is 6.8952e10");
    command.addNumber("--omega", options.manoeuvre.omega, NumberRange::between(-1e3, 1e3),
                      "final spin rate [rad/s]");
    command.addNumber("--T", options.manoeuvre.spinUpTime, NumberRange::positive(1e6),
                      "spin-up time [s]");
    command.addNumber("--duration", options.run.duration, NumberRange::positive(1e5),
                      "simulated time [s]");
    command.addOutputPath("--out", out, "CSV output");
    command.addChoice("--integrator", options.run.integrator, {"rkmerson", "cpodes"},
                      "time integrator");
    command.addNumber("--accuracy", options.run.accuracy, NumberRange::between(1e-12, 0.1),
                      "integrator accuracy");
    command.addNumber("--stiffness-damping", options.stiffnessDamping, NumberRange::between(0, 1),
                      "damping D = BETA K [s] (0: undamped, the benchmark)");
    command.addSwitch("--visualize", options.visualize, "show the run in simbody-visualizer");
    command.addNumber("--hold", options.visualizeHold, NumberRange::between(0, 3600),
                      "with --visualize: seconds the final frame stays on screen [s]");

    return runExample(command, argc, argv, [&] {
        options.axial = axial == "dynamic" ? flexbeam::AxialModel::Dynamic
                                           : flexbeam::AxialModel::Inextensible;
        options.basis = basis == "craig-bampton" ? flexbeam::ReductionBasis::CraigBampton
                        : basis == "cantilever"  ? flexbeam::ReductionBasis::CantileverModes
                        : basis == "free-tip"    ? flexbeam::ReductionBasis::FreeTipModes
                                                 : flexbeam::ReductionBasis::Automatic;
        if (linear) {
            if (options.fieldOrder != kAuto && options.fieldOrder != 1)
                throw UsageError("--linear is field order 1; it contradicts --field-order " +
                                 std::to_string(options.fieldOrder));
            options.fieldOrder = 1;
        }
        // The library's rules (ReductionOptions::validate), reported in terms of the flags.
        const flexbeam::ReductionOptions reduction = options.reduction();
        const bool cantilever =
            reduction.resolvedBasis() == flexbeam::ReductionBasis::CantileverModes;
        if (cantilever && options.modes == 0)
            throw UsageError("--modes must be at least 1 in cantilever modes (--basis auto or "
                             "cantilever: the modes are the last beam's only coordinates); got 0");
        if (options.fieldOrder > 2 &&
            (!cantilever || options.beams != 1 || axial == "dynamic"))
            throw UsageError("--field-order " + std::to_string(options.fieldOrder) +
                             " needs cantilever modes (--basis auto or cantilever), --beams 1 "
                             "and the inextensible axis: the field beyond second order is "
                             "derived for one planar inextensible beam without tip body "
                             "(docs/theory.md §14)");
        AtomicOutputFile csv(out, "--out");  // fails here, before simulating, if unwritable
        csv.stream() << "t,tip_transverse_m,tip_axial_m,theta_rad,root_moment_Nm\n";
        csv.stream().precision(10);
        std::cout << "FlexBeam planar spin-up: " << options.beams << " beam(s); "
                  << (options.beams > 1 ? "the last " : "")
                  << flexbeam::describe(reduction.resolved(options.beams))
                  << "; E = " << options.youngsModulus
                  << " Pa, Omega = " << options.manoeuvre.omega
                  << " rad/s, T = " << options.manoeuvre.spinUpTime << " s, "
                  << options.run.duration << " s simulated\n";
        const SpinUpResult result = runSpinUp(options, [&](const SpinUpSample& s) {
            csv.stream() << s.time << ',' << s.tipTransverse << ',' << s.tipAxial << ','
                         << s.theta << ',' << s.rootMoment << '\n';
        });
        // A diverged run's rows are not a result: the file is not replaced (the uncommitted
        // .partial is removed when csv goes out of scope).
        if (!result.diverged) {
            csv.commit();
            std::cout << "wrote " << out << " (" << result.samples.size() << " samples, "
                      << result.steps << " integrator steps)\n";
        }
        // What holds an explicit integrator's step (docs/simbody.md §8).
        std::printf("fastest_beam_vibration_rad_s=%.1f\n", result.fastestBeamFrequency);
        std::printf("max_tip_deflection_m=%.6f at_t_s=%.3f\n", result.maxDeflection,
                    result.timeOfMax);
        if (result.diverged) {
            std::cerr << "spinup: diverged: the tip deflection left the " << options.run.divergenceLimit
                      << " m limit at t = " << result.samples.back().time
                      << " s (the linear model diverges above the first bending frequency)\n";
            return int(kExitRunFailed);
        }
        return int(kExitSuccess);
    });
}
