/** @file
Accuracy per cost on the planar spin-up (README, "Benchmarks"; docs/simbody.md §8). One run measures, on this
machine and under the same load:
  1. FlexBeam with 1, 2, 4 beams in series and 1-4 normal modes per beam;
  2. the native Simbody alternative, a chain of N rigid segments with rotational springs;
  3. the linear floating-frame model (it diverges: Omega exceeds the first bending frequency);
and prints each model's peak tip deflection, its error against the converged reference, its
states, integrator steps and median wall time; then the speed ratio at equal accuracy, the cost
of the second-order terms, the cost of N beams in series, the price of flexibility against a
rigid body on the same prescribed pin, and the integrators compared; and (--section
field-order) how much of one beam's error is its field's order (FieldOrderStudy.h).

Reference: the Richardson extrapolation of the two finest rigid chains. The chain is an
independent discretization of the same continuum (inextensible Euler-Bernoulli beam, exact
rigid-body kinematics) whose error is O(1/N^2) (RigidChainSpinUp.h); the benchmark prints the
observed convergence ratio of the three finest chains (4 for O(1/N^2)) so the assumption is
checked, not assumed. Axial extension, which the chain lacks, changes the tip by about
rho Omega^2 L^2 / E = 4e-5 of the length's effect: far below the 0.5 % accuracy band. */

#include <Simbody.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "AccuracyBands.h"
#include "CommandLine.h"
#include "FieldOrderStudy.h"
#include "RigidChainSpinUp.h"
#include "RootMomentConvergence.h"
#include "SpatialBladeSpinUp.h"
#include "SpinUp.h"
#include "TimeHistory.h"
#include "Timing.h"

namespace {

using flexbeam::benchmarks::Row;
using flexbeam::benchmarks::Timed;
using flexbeam::benchmarks::Alternated;
using flexbeam::benchmarks::cheapestConvergedWithin;
using flexbeam::benchmarks::timeAlternately;
using flexbeam::benchmarks::cheapestWithin;
using flexbeam::benchmarks::describeRefinements;
using flexbeam::benchmarks::relativeError;
using flexbeam::benchmarks::timeMedian;
using flexbeam::examples::SpinUpModel;
using flexbeam::examples::SpinUpOptions;
using flexbeam::examples::SpinUpResult;

/** The looser integrator accuracies that the headline and spatial sections offer both models
alike, beside the default 1e-6: a model's cheapest setting in a band is the loosest accuracy
whose error (and whose refinements' errors) stay in it, and a grid that only one model gets, or
that skips the step between 1e-6 and 1e-4, would choose for one model. Rungs a factor of 2 or
less apart: with 1e-5, 3e-5 and 1e-4 alone, the chain's 32 segments, which at 2e-5 typically
cost three quarters of their time at 1e-5 in the 0.2 % band, were not offered their cheapest
setting. */
const std::vector<double> kLooseAccuracies = {1e-5, 2e-5, 3e-5, 5e-5, 1e-4};

/** The spatial blade's cantilever rows that keep its first torsion mode (compareSpatialBlade). */
const char* const kWithTorsion = "+torsion";
/** The spatial blade's cantilever row that keeps its first two torsion modes (a family of its
own: it does not refine the '+torsion' rows). */
const char* const kWithTwoTorsion = "+2 torsion";
/** The spatial blade's row reduced with the library's default ReductionOptions. */
const char* const kLibraryDefaults = "library defaults";

/** The spatial blade's tip-twist score (compareSpatialBlade): the slow part is the centred
moving average over this long [s], longer than the first torsion period (6.7 ms at 939
rad/s) and than the lag and second flap periods (24 and 39 ms), shorter than the first flap
swing's (0.24 s); a row qualifies for a band only if its slow-twist RMS error is within
kSlowTwistTolerance. */
const double kTwistSmoothingSeconds = 0.11;
const double kSlowTwistTolerance = 0.03;

/** The nearby accuracies at which the headline and spatial sections run every row again
(AccuracyBands.h, Row::nearby), as factors of its own: a band then takes a setting at the
median cost of the three runs and the worst of their errors, not at one run's luck. */
const std::vector<double> kNearbyAccuracyFactors = {0.95, 1.05};

struct Settings {
    int runs = 3;
    double budget = 30;
    int maxSegments = 128;
    int spatialMaxSegments = 16;  ///< finest undamped chain of the spatial section
    bool quick = false;
    /** Planar runs observe the tip at the integrator's steps (SpinUpRun::observeSteps) unless
    --reports asks for the spinup example's 100 Hz interpolated reports. */
    bool reports = false;
    double duration = 20;
    std::string section = "all";
    /** Run each row at the nearby accuracies too (kNearbyAccuracyFactors), once each; a row
    whose own run took more than nearbyLimit seconds gets none and counts by its own run alone.
    The limit is on measured time, so a row near it may get them in one run of the benchmark and
    not in the next; in the published runs every row above it that passes a band costs more than
    twice its model's cheapest row there (the slow chains and series), so it does not choose. */
    bool nearby = false;
    double nearbyLimit = 2;
};

/** Whether a row whose own run took `seconds` gets nearby runs. */
bool wantsNearbyRuns(const Settings& settings, double seconds) {
    return settings.nearby && seconds <= settings.nearbyLimit;
}

/** `options` (any model's, with a SpinUpRun `run`) at its integrator accuracy times `factor`. */
template <class Options>
Options atAccuracyFactor(Options options, double factor) {
    options.run.accuracy *= factor;
    return options;
}

/** For a row whose own run took `seconds`: `run(options)` at each nearby accuracy
(kNearbyAccuracyFactors), timed once, as (factor, result, seconds); none unless
wantsNearbyRuns. */
template <class Options, class Run>
auto runNearby(const Settings& settings, double seconds, const Options& options, Run run) {
    using Result = decltype(run(options));
    struct Sample {
        double factor;
        Result result;
        double seconds;
    };
    std::vector<Sample> samples;
    if (!wantsNearbyRuns(settings, seconds)) return samples;
    for (double factor : kNearbyAccuracyFactors) {
        const Options nearby = atAccuracyFactor(options, factor);
        Result result{};
        const double t = timeMedian([&] { result = run(nearby); }, 1, 0).medianSeconds;
        samples.push_back({factor, result, t});
    }
    return samples;
}

std::string shortNumber(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    return text;
}

/** Rounds of the alternate re-timing of a band's two rows (Timing.h). */
int alternations(const Settings& settings) { return settings.quick ? 1 : std::max(settings.runs, 3); }

std::vector<Row> join(std::vector<Row> a, const std::vector<Row>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

/** A band's row as the ratio lines name it: its configuration, its typical time and, with
nearby runs, its own and their step counts and the accuracy factor of its typical run (the one
re-timed). */
std::string describeChoice(const Row& r) {
    char text[360];
    if (r.nearby.empty())
        std::snprintf(text, sizeof text, "%s %.3f s (%d steps)", r.configuration.c_str(),
                      r.seconds, r.steps);
    else
        std::snprintf(text, sizeof text, "%s typically %.3f s (%d steps; at %g and %g times its "
                      "accuracy %s; typical run at %g times it)", r.configuration.c_str(),
                      flexbeam::benchmarks::typicalSeconds(r), r.steps,
                      r.nearby.front().accuracyFactor, r.nearby.back().accuracyFactor,
                      flexbeam::benchmarks::describeNearbySteps(r).c_str(),
                      flexbeam::benchmarks::typicalAccuracyFactor(r));
    if (std::isfinite(r.requiredTolerance)) {  // the spatial blade's slow twist
        char required[64];
        std::snprintf(required, sizeof required, " [slow twist %.2f %%]",
                      100 * flexbeam::benchmarks::worstRequiredError(r));
        return text + std::string(required);
    }
    return text;
}

/** Each band's speed ratio (chain time / FlexBeam time) between the rows of least typical time
that have converged (AccuracyBands.h), the two re-timed alternately (Timing.h), each at the
accuracy of its typical run (a pair that wins several bands is re-timed once); then, for
comparison, the cheapest rows by their own errors alone. Bands are printed with `decimals`
decimals of a percent. */
void printSpeedRatios(const std::vector<Row>& beams, const std::vector<Row>& chains,
                      double reference, const std::vector<double>& tolerances, int decimals,
                      const Settings& settings, bool withoutCheckToo = true) {
    using flexbeam::benchmarks::typicalAccuracyFactor;
    using flexbeam::benchmarks::typicalSeconds;
    const std::vector<Row> all = join(beams, chains);
    const Row *retimedBeam = nullptr, *retimedChain = nullptr;
    Alternated retimed;
    const auto which = [](const Row* beam, const Row* chain) {
        return beam ? "the chain" : chain ? "FlexBeam" : "either model";
    };
    for (double tolerance : tolerances) {
        const Row* beam = cheapestConvergedWithin(beams, all, reference, tolerance);
        const Row* chain = cheapestConvergedWithin(chains, all, reference, tolerance);
        std::printf("error <= %.*f %%: ", decimals, 100 * tolerance);
        if (!beam || !chain) {
            std::printf("no row of %s passes\n", which(beam, chain));
            continue;
        }
        if (beam != retimedBeam || chain != retimedChain) {
            const double beamFactor = typicalAccuracyFactor(*beam);
            const double chainFactor = typicalAccuracyFactor(*chain);
            retimed = timeAlternately([&] { beam->rerun(beamFactor); },
                                      [&] { chain->rerun(chainFactor); }, alternations(settings));
        }
        retimedBeam = beam, retimedChain = chain;
        std::printf("FlexBeam %s (refined: %s), rigid chain %s (refined: %s): speed ratio %.1f "
                    "(re-timed alternately: %.3f s against %.3f s; from the table: %.1f)\n",
                    describeChoice(*beam).c_str(), describeRefinements(*beam, all, reference).c_str(),
                    describeChoice(*chain).c_str(), describeRefinements(*chain, all, reference).c_str(),
                    retimed.secondSeconds / retimed.firstSeconds, retimed.firstSeconds,
                    retimed.secondSeconds, typicalSeconds(*chain) / typicalSeconds(*beam));
    }
    if (!withoutCheckToo) return;
    std::printf("Without the refinement check (the row of least typical time whose own worst "
                "error is in the band):\n");
    for (double tolerance : tolerances) {
        const Row* beam = cheapestWithin(beams, reference, tolerance);
        const Row* chain = cheapestWithin(chains, reference, tolerance);
        std::printf("error <= %.*f %%: ", decimals, 100 * tolerance);
        if (beam && chain)
            std::printf("FlexBeam %s, rigid chain %s: speed ratio %.1f\n",
                        describeChoice(*beam).c_str(), describeChoice(*chain).c_str(),
                        typicalSeconds(*chain) / typicalSeconds(*beam));
        else
            std::printf("no row of %s within the band\n", which(beam, chain));
    }
}

/** A planar FlexBeam row's configuration column, e.g. "3 beam(s) x 0 modes, cpodes, beta=0.001,
acc=3e-05". */
std::string describeBeam(const SpinUpOptions& options) {
    std::string configuration = std::to_string(options.beams) + " beam(s) x " +
                                std::to_string(options.modes) + " modes, " + options.run.integrator;
    if (options.stiffnessDamping > 0)
        configuration += ", beta=" + shortNumber(options.stiffnessDamping);
    if (options.run.accuracy != 1e-6) configuration += ", acc=" + shortNumber(options.run.accuracy);
    if (options.axial == flexbeam::AxialModel::Dynamic) configuration += ", dynamic axial";
    if (options.basis == flexbeam::ReductionBasis::CraigBampton) configuration += ", Craig-Bampton";
    if (options.basis == flexbeam::ReductionBasis::CantileverModes)
        configuration += ", cantilever modes";
    if (options.fieldOrder != 2)
        configuration += ", field order " + std::to_string(options.fieldOrder);
    if (options.elementsPerBeam != SpinUpOptions().elementsPerBeam)
        configuration += ", " + std::to_string(options.elementsPerBeam) + " elements";
    return configuration;
}

/** A planar chain row's configuration column, e.g. "64 segments, cpodes, beta=0.001". */
std::string describeChain(const flexbeam::benchmarks::RigidChainOptions& options) {
    std::string configuration =
        std::to_string(options.segments) + " segments, " + options.run.integrator;
    if (options.stiffnessDamping > 0)
        configuration += ", beta=" + shortNumber(options.stiffnessDamping);
    if (options.run.accuracy != 1e-6) configuration += ", acc=" + shortNumber(options.run.accuracy);
    return configuration;
}

Row measureBeam(const Settings& settings, SpinUpOptions options, const std::string& model) {
    options.run.duration = settings.duration;
    options.run.observeSteps = !settings.reports;
    SpinUpResult result;
    const Timed t = timeMedian([&] { result = flexbeam::examples::runSpinUp(options); },
                               settings.runs, settings.budget);
    const bool craigBampton = options.basis == flexbeam::ReductionBasis::CraigBampton;
    const bool cantilever = options.basis == flexbeam::ReductionBasis::CantileverModes;
    Row row{model, describeBeam(options),
            result.states, result.steps, t.runs, t.medianSeconds, result.maxDeflection,
            result.timeOfMax, result.diverged};
    row.beams = options.beams, row.modes = options.modes, row.accuracy = options.run.accuracy;
    row.fieldOrder = options.fieldOrder, row.elements = options.elementsPerBeam;
    // The fields beyond second order, at any number of elements, are one family: their next
    // order and twice their elements refine them (AccuracyBands.h).
    const bool higher = options.fieldOrder > 2;
    row.family = std::string(options.fieldOrder == 1 ? "linear" : higher ? "higher-order" : "second-order") +
                 (options.axial == flexbeam::AxialModel::Dynamic ? ", dynamic axial" : "") +
                 (craigBampton ? ", Craig-Bampton" : "") + (cantilever ? ", cantilever modes" : "") +
                 (higher ? "" : ", " + std::to_string(options.elementsPerBeam) + " elements");
    const auto run = [](const SpinUpOptions& o) { return flexbeam::examples::runSpinUp(o); };
    row.rerun = [options, run](double factor) { run(atAccuracyFactor(options, factor)); };
    for (const auto& n : runNearby(settings, row.seconds, options, run))
        row.nearby.push_back({n.factor, n.result.steps, n.seconds, n.result.maxDeflection,
                              n.result.diverged});
    return row;
}

Row measureChain(const Settings& settings, int segments, const std::string& integrator,
                 double accuracy = 1e-6, double stiffnessDamping = 0) {
    flexbeam::benchmarks::RigidChainOptions options;
    options.segments = segments;
    options.run.accuracy = accuracy;
    options.stiffnessDamping = stiffnessDamping;
    options.run.duration = settings.duration;
    options.run.observeSteps = !settings.reports;
    options.run.integrator = integrator;
    flexbeam::benchmarks::RigidChainResult result;
    const Timed t = timeMedian(
        [&] { result = flexbeam::benchmarks::runRigidChainSpinUp(options); }, settings.runs,
        settings.budget);
    Row row{"rigid chain", describeChain(options),
            result.states, result.steps, t.runs, t.medianSeconds, result.maxDeflection,
            result.timeOfMax, false};
    row.segments = segments, row.accuracy = accuracy, row.family = "rigid chain";
    const auto run = [](const flexbeam::benchmarks::RigidChainOptions& o) {
        return flexbeam::benchmarks::runRigidChainSpinUp(o);
    };
    row.rerun = [options, run](double factor) { run(atAccuracyFactor(options, factor)); };
    for (const auto& n : runNearby(settings, row.seconds, options, run))
        row.nearby.push_back({n.factor, n.result.steps, n.seconds, n.result.maxDeflection, false});
    return row;
}

/** The nearby accuracy factors as the printouts name them with the row's own: "0.95, 1 and
1.05". */
std::string describeNearbyFactors() {
    std::string text = shortNumber(kNearbyAccuracyFactors.front()) + ", 1";
    for (std::size_t i = 1; i < kNearbyAccuracyFactors.size(); ++i)
        text += (i + 1 == kNearbyAccuracyFactors.size() ? " and " : ", ") +
                shortNumber(kNearbyAccuracyFactors[i]);
    return text;
}

/** An error in percent for a table: "diverged" for an infinite one, "-" without a reference. */
std::string percentText(double error, double reference) {
    if (std::isinf(error)) return "diverged";
    if (std::isnan(reference)) return "-";
    char text[16];
    std::snprintf(text, sizeof text, "%.3f", 100 * error);
    return text;
}

/** The columns both tables end with: the nearby step counts, the typical time (the median of
the three runs) and the worst error of the three (AccuracyBands.h). */
std::string nearbyColumns(const Row& r, double reference) {
    char text[64];
    std::snprintf(text, sizeof text, "%12s %9.3f %8s",
                  flexbeam::benchmarks::describeNearbySteps(r).c_str(),
                  flexbeam::benchmarks::typicalSeconds(r),
                  percentText(flexbeam::benchmarks::worstError(r, reference), reference).c_str());
    return text;
}

/** The table: each row's own run (steps, median time of its `runs`, peak, error), then, when
it has nearby runs (Row::nearby), nearbyColumns. */
void printRows(const std::vector<Row>& rows, double reference) {
    std::printf("%-12s %-62s %6s %8s %10s %4s %12s %7s %9s %12s %9s %8s\n", "model",
                "configuration", "states", "steps", "wall_s", "runs", "max_defl_m", "at_t_s",
                "error_%", "nearby_steps", "typical_s", "worst_%");
    for (const Row& r : rows) {
        std::printf("%-12s %-62s %6d %8d %10.3f %4d %12.6f %7.2f ", r.model.c_str(),
                    r.configuration.c_str(), r.states, r.steps, r.seconds, r.runs,
                    r.maxDeflection, r.timeOfMax);
        std::printf("%9s %s\n",
                    r.diverged ? "diverged" : percentText(relativeError(r, reference), reference).c_str(),
                    nearbyColumns(r, reference).c_str());
    }
}

/** What one derivative evaluation (realize through Acceleration after a change of q, as an
integrator does per stage) of each system costs, at a deformed, spinning state. Independent of
step-size control, so it isolates what one evaluation costs. The systems are timed in interleaved
rounds, one batch of about 10 ms of each per round, and each ratio is the median over rounds of
the two systems' times in the same round: a drift of the machine's speed (on this VM up to 1.8x
within minutes) then affects both sides of every ratio alike. */
struct EvaluationCosts {
    std::vector<double> seconds;  ///< per system: the median over rounds [s]
    std::vector<double> ratio;    ///< per system: the median over rounds of its time / system 0's
};

EvaluationCosts secondsPerEvaluation(const std::vector<SimTK::MultibodySystem*>& systems,
                                     const Settings& settings) {
    struct Case {
        SimTK::MultibodySystem* system;
        SimTK::State state;
        int evaluations = 0;
        std::vector<double> seconds;
    };
    const auto batch = [](Case& c, int evaluations) {
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < evaluations; ++i) {
            c.state.updQ();  // invalidates Position and above, as a new trial state does
            c.system->realize(c.state, SimTK::Stage::Acceleration);
        }
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    std::vector<Case> cases;
    for (SimTK::MultibodySystem* system : systems) {
        Case c{system, system->realizeTopology(), 0, {}};
        system->realizeModel(c.state);
        c.state.setTime(5.0);  // spinning up: every inertial term is non-zero
        for (int i = 0; i < c.state.getNY(); ++i) c.state.updY()[i] += 1e-4 * std::sin(1.0 + i);
        system->realize(c.state, SimTK::Stage::Time);
        system->prescribe(c.state);  // the hub's prescribed angle and rate at t = 5 s
        system->realize(c.state, SimTK::Stage::Acceleration);
        const int calibration = 20;
        const double each = batch(c, calibration) / calibration;
        c.evaluations = std::clamp(int(std::ceil(0.01 / each)), calibration, 1000000);
        cases.push_back(std::move(c));
    }
    const int rounds = std::max(settings.runs, 31);
    for (int r = 0; r < rounds; ++r)
        for (Case& c : cases) c.seconds.push_back(batch(c, c.evaluations) / c.evaluations);
    std::vector<std::vector<double>> perRound;
    for (const Case& c : cases) perRound.push_back(c.seconds);
    EvaluationCosts costs;
    costs.ratio = flexbeam::benchmarks::medianRatiosToFirst(perRound);
    for (Case& c : cases) costs.seconds.push_back(flexbeam::benchmarks::median(c.seconds));
    return costs;
}

/** The same hub carrying the beam as one rigid body: what flexibility costs. */
struct RigidBodyOnPin {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    RigidBodyOnPin() {
        const double length = flexbeam::examples::kSpinUpLength;
        const double massPerLength = flexbeam::examples::kSpinUpDensity * flexbeam::examples::kSpinUpArea;
        const double mass = massPerLength * length;
        const SimTK::MassProperties rod(
            mass, SimTK::Vec3(length / 2, 0, 0),
            SimTK::UnitInertia::cylinderAlongX(1e-3, length / 2).shiftFromCentroid(
                SimTK::Vec3(-length / 2, 0, 0)) * mass);
        SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), SimTK::Body::Rigid(rod),
                                      SimTK::Transform());
        flexbeam::examples::prescribeSpinUp(pin, SpinUpOptions().manoeuvre);
    }
};

/** The rigid body integrated and observed exactly as the beam (integrateSpinUp, the beam's
default run settings), so that the two times differ only by the model. */
struct RigidBodyRun {
    Timed timing;
    int steps = 0;
};
RigidBodyRun timeRigidBodySpinUp(const Settings& settings, bool reports) {
    flexbeam::examples::SpinUpRun run = SpinUpOptions().run;
    run.duration = settings.duration;
    run.observeSteps = !reports;
    RigidBodyRun measured;
    measured.timing = timeMedian(
        [&] {
            RigidBodyOnPin rigid;
            measured.steps = flexbeam::examples::integrateSpinUp(
                rigid.system, run,
                [](const SimTK::State& s) {
                    return flexbeam::examples::SpinUpSample{s.getTime(), 0, 0, 0, 0};
                },
                nullptr,
                [](const SimTK::State&) { return flexbeam::examples::TipTransverseMotion{0, 0}; })
                .steps;
        },
        settings.runs, settings.budget);
    return measured;
}

/** The benchmark's second-order rows: `beams` beams in the free-tip basis with `modes` modes each
(the settings of its published tables; the library's defaults have their own row,
defaultOptions). */
SpinUpOptions beamOptions(int beams, int modes) {
    SpinUpOptions o;
    o.beams = beams, o.modes = modes;
    o.basis = flexbeam::ReductionBasis::FreeTipModes, o.fieldOrder = 2;
    return o;
}

/** The spin-up as a user builds it, every reduction option the library's default, with those
defaults made (ReductionOptions::resolved) so that the row is labelled and refined like the
others. */
SpinUpOptions defaultOptions() {
    SpinUpOptions o;
    const flexbeam::ReductionOptions r = o.reduction().resolved(o.beams);
    o.basis = r.basis, o.fieldOrder = r.fieldOrder, o.modes = r.normalModes;
    return o;
}

/** The chain's best setting, for both models: implicit CPodes with stiffness-proportional
damping beta = 1e-3 s, which damps the fastest modes each keeps (the chain's stiff joint modes;
the beam's highest bending modes, 208 rad/s with 2 modes at zeta = 0.10, or its axial mode,
980 rad/s for one 8 m beam, with the dynamic axial model) and leaves the first bending mode at
zeta = 0.0015. Undamped, those fast modes must be followed by any integrator held to
accuracy. */
SpinUpOptions recommendedOptions(int beams, int modes) {
    SpinUpOptions o = beamOptions(beams, modes);
    o.run.integrator = "cpodes";
    o.stiffnessDamping = 1e-3;
    return o;
}

/** Models, errors and costs, the reference, and the speed ratio at equal accuracy. Returns the
reference. */
double compareAccuracyAndCost(const Settings& settings) {
    const std::vector<int> beamCounts = settings.quick ? std::vector<int>{1, 2}
                                                       : std::vector<int>{1, 2, 4};
    const std::vector<int> modeCounts = settings.quick ? std::vector<int>{2}
                                                       : std::vector<int>{1, 2, 3, 4};
    std::vector<int> segmentCounts;
    for (int n = 4; n <= (settings.quick ? 8 : settings.maxSegments); n *= 2)
        segmentCounts.push_back(n);
    if (segmentCounts.size() < 2)
        throw std::invalid_argument("--max-segments must be at least 8 (two chains for the "
                                    "reference)");

    std::vector<Row> beams, recommended, chains;
    for (int b : beamCounts)
        for (int m : modeCounts) beams.push_back(measureBeam(settings, beamOptions(b, m), "FlexBeam"));
    for (int b : beamCounts)
        recommended.push_back(measureBeam(settings, recommendedOptions(b, 2), "FlexBeam"));
    SpinUpOptions linear = beamOptions(1, 2);
    linear.fieldOrder = 1;
    const Row linearRow = measureBeam(settings, linear, "linear FFR");
    for (int n : segmentCounts) chains.push_back(measureChain(settings, n, "rkmerson"));
    // The chain in FlexBeam's recommended setting too: the same damping law (c = beta k on every
    // joint) and CPodes, so that neither model is compared with a better integrator setting.
    std::vector<Row> dampedChains;
    for (int n : segmentCounts)
        if (n <= 64) dampedChains.push_back(measureChain(settings, n, "cpodes", 1e-6, 1e-3));

    // Reference: Richardson extrapolation of the two finest chains, error O(1/N^2).
    const std::size_t c = chains.size();
    const double n1 = segmentCounts[c - 2], n2 = segmentCounts[c - 1];
    const double d1 = chains[c - 2].maxDeflection, d2 = chains[c - 1].maxDeflection;
    const double reference = (n2 * n2 * d2 - n1 * n1 * d1) / (n2 * n2 - n1 * n1);
    std::printf("Spin-up, %.0f s simulated; integrator accuracy 1e-6 unless the row says acc; "
                "Runge-Kutta-Merson unless it says cpodes.\n",
                settings.duration);
    std::printf("Reference (Richardson, chains of %d and %d segments): %.6f m\n", int(n1), int(n2),
                reference);
    if (c >= 3) {
        const double ratio = (chains[c - 3].maxDeflection - chains[c - 2].maxDeflection) /
                             (chains[c - 2].maxDeflection - chains[c - 1].maxDeflection);
        std::printf("Observed chain convergence ratio (%d, %d, %d segments): %.2f "
                    "(4 for O(1/N^2))\n",
                    segmentCounts[c - 3], int(n1), int(n2), ratio);
    }
    std::printf("\n");
    printRows(join(join(join(join(beams, recommended), {linearRow}), chains), dampedChains),
              reference);

    // Each model at its cheapest: the integrator accuracy loosened while the error stays in the
    // band. The beam is tried in the recommended setting, the chain in the same and with
    // Runge-Kutta-Merson.
    std::vector<Row> looseBeams, looseChains;
    for (double accuracy : settings.quick ? std::vector<double>{1e-4}
                                          : std::vector<double>{1e-3, 1e-4, 1e-5}) {
        for (int b : settings.quick ? std::vector<int>{1} : std::vector<int>{1, 2}) {
            SpinUpOptions o = recommendedOptions(b, 2);
            o.run.accuracy = accuracy;
            looseBeams.push_back(measureBeam(settings, o, "FlexBeam"));
        }
        for (int n : settings.quick ? std::vector<int>{8} : std::vector<int>{16, 32}) {
            looseChains.push_back(measureChain(settings, n, "rkmerson", accuracy));
            looseChains.push_back(measureChain(settings, n, "cpodes", accuracy, 1e-3));
        }
    }
    std::printf("\nLooser integrator accuracy (acc):\n");
    printRows(join(looseBeams, looseChains), reference);

    const auto printRatio = [&](double tolerance, const char* label,
                                const std::vector<Row>& beamRows,
                                const std::vector<Row>& chainRows) {
        const Row* bestBeam = cheapestWithin(beamRows, reference, tolerance);
        const Row* bestChain = cheapestWithin(chainRows, reference, tolerance);
        std::printf("error <= %.2f %%, %s:\n  ", 100 * tolerance, label);
        if (bestBeam && bestChain)
            std::printf("FlexBeam %s %.3f s, rigid chain %s %.3f s: speed ratio %.2f\n",
                        bestBeam->configuration.c_str(), bestBeam->seconds,
                        bestChain->configuration.c_str(), bestChain->seconds,
                        bestChain->seconds / bestBeam->seconds);
        else
            std::printf("no %s reaches it in this run\n",
                        bestBeam ? "rigid chain" : "FlexBeam case");
    };
    std::printf("\nSpeed ratio at equal accuracy (rigid-chain time / FlexBeam time):\n");
    for (double tolerance : {0.005, 0.002, 0.0005})
        printRatio(tolerance, "both undamped, Runge-Kutta-Merson, accuracy 1e-6", beams, chains);
    for (double tolerance : {0.005, 0.002, 0.0005})
        printRatio(tolerance, "both cpodes, beta = 1e-3, accuracy 1e-6", recommended,
                   dampedChains);
    const std::vector<Row> allBeams = join(join(beams, recommended), looseBeams);
    const std::vector<Row> allChains = join(join(chains, dampedChains), looseChains);
    for (double tolerance : {0.005, 0.002, 0.0005})
        printRatio(tolerance, "each model's cheapest row", allBeams, allChains);
    return reference;
}

/** The cost of the second-order terms: below the first bending frequency the linear model is
stable, so both models can run the same manoeuvre. */
void compareWithLinearModel(const Settings& settings) {
    SpinUpOptions secondOrder = beamOptions(1, 2), linear = beamOptions(1, 2);
    secondOrder.manoeuvre.omega = linear.manoeuvre.omega = 2.0;
    linear.fieldOrder = 1;
    const Row slow2 = measureBeam(settings, secondOrder, "FlexBeam");
    const Row slow1 = measureBeam(settings, linear, "linear FFR");
    SpinUpModel secondOrderModel(secondOrder), linearModel(linear);
    const EvaluationCosts evaluation = secondsPerEvaluation(
        {&linearModel.updSystem(), &secondOrderModel.updSystem()}, settings);
    std::printf("\nCost of the second-order terms (1 beam x 2 modes, Omega = 2 rad/s < 2.91, both "
                "stable):\n  second-order %.3f s (%d steps), linear %.3f s (%d steps): ratio %.2f; "
                "per evaluation %.1f us vs %.1f us: ratio %.2f\n",
                slow2.seconds, slow2.steps, slow1.seconds, slow1.steps,
                slow2.seconds / slow1.seconds, 1e6 * evaluation.seconds[1],
                1e6 * evaluation.seconds[0], evaluation.ratio[1]);
}

/** Beams in series: the cost of one evaluation (the coupling pre-solve) against N. */
void measureSeriesScaling(const Settings& settings) {
    std::printf("\nBeams in series (2 modes each): cost of one derivative evaluation\n");
    std::printf("%6s %7s %14s %12s %14s\n", "beams", "states", "us_per_eval", "vs_1_beam",
                "vs_1_beam/N");
    const std::vector<int> counts =
        settings.quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 5, 10, 20, 50};
    std::vector<std::unique_ptr<SpinUpModel>> models;
    std::vector<SimTK::MultibodySystem*> systems;
    for (int n : counts) {
        models.push_back(std::make_unique<SpinUpModel>(beamOptions(n, 2)));
        systems.push_back(&models.back()->updSystem());
    }
    const EvaluationCosts e = secondsPerEvaluation(systems, settings);
    for (std::size_t i = 0; i < counts.size(); ++i) {
        const int states = systems[i]->realizeTopology().getNY();
        std::printf("%6d %7d %14.1f %12.2f %14.2f\n", counts[i], states, 1e6 * e.seconds[i],
                    e.ratio[i], e.ratio[i] / counts[i]);
    }
}

/** The price of flexibility: the same prescribed pin carrying one rigid body. */
void measurePriceOfFlexibility(const Settings& settings) {
    const Row beam = measureBeam(settings, beamOptions(1, 2), "FlexBeam");
    const Row recommended = measureBeam(settings, recommendedOptions(1, 2), "FlexBeam");
    const RigidBodyRun rigid = timeRigidBodySpinUp(settings, settings.reports);
    RigidBodyOnPin rigidModel;
    SpinUpModel beamModel(beamOptions(1, 2));
    const EvaluationCosts evaluation =
        secondsPerEvaluation({&rigidModel.system, &beamModel.updSystem()}, settings);
    const double rigidEvaluation = evaluation.seconds[0], beamEvaluation = evaluation.seconds[1];
    // The rigid body on a prescribed pin has no free motion, so its run takes a handful of
    // steps: the whole-run ratio is mostly a ratio of step counts; the evaluation is the measure.
    std::printf("\nPrice of flexibility (1 beam x 2 modes vs one rigid body on the same pin):\n"
                "  per evaluation %.1f us vs %.1f us: ratio %.2f; whole run %.3f s (%d steps) vs "
                "%.4f s (%d steps, no free motion): ratio %.1f\n",
                1e6 * beamEvaluation, 1e6 * rigidEvaluation, evaluation.ratio[1],
                beam.seconds, beam.steps, rigid.timing.medianSeconds, rigid.steps,
                beam.seconds / rigid.timing.medianSeconds);
    std::printf("  recommended setting (cpodes, beta = 1e-3): whole run %.3f s (%d steps)\n",
                recommended.seconds, recommended.steps);
    // Every whole-run time includes building the model: the beam's reduction and invariants.
    const Timed build = timeMedian(
        [&] {
            SpinUpModel model(beamOptions(1, 2));
            SimTK::State s = model.updSystem().realizeTopology();
            model.updSystem().realizeModel(s);
        },
        std::max(settings.runs, 5), settings.budget);
    std::printf("  building the beam (%d elements, 2 modes, reduction and invariants) and its "
                "system, part of every whole run: %.1f ms\n",
                SpinUpOptions().elementsPerBeam, 1e3 * build.medianSeconds);

    // What the spinup example's 100 Hz reports add: each is an interpolated State (a State copy
    // in Simbody) realized through Report and sampled. The same run with and without them.
    Settings other = settings;
    other.reports = !settings.reports;
    const Row beamOther = measureBeam(other, beamOptions(1, 2), "FlexBeam");
    const RigidBodyRun rigidOther = timeRigidBodySpinUp(other, other.reports);
    const double reportCount = std::round(settings.duration / SpinUpOptions().run.reportInterval) + 1;
    const double beamWith = settings.reports ? beam.seconds : beamOther.seconds;
    const double beamWithout = settings.reports ? beamOther.seconds : beam.seconds;
    const double rigidWith =
        (settings.reports ? rigid : rigidOther).timing.medianSeconds;
    const double rigidWithout =
        (settings.reports ? rigidOther : rigid).timing.medianSeconds;
    std::printf("  the spinup example's %.0f reports (every %g s) add %.3f s to the beam's run "
                "(%.0f us each) and %.3f s to the rigid body's (%.0f us each); the other runs of "
                "this benchmark %s\n",
                reportCount, SpinUpOptions().run.reportInterval, beamWith - beamWithout,
                1e6 * (beamWith - beamWithout) / reportCount, rigidWith - rigidWithout,
                1e6 * (rigidWith - rigidWithout) / reportCount,
                settings.reports ? "include them (--reports)"
                                 : "observe the integrator's steps instead (no reports)");
}

/** One run of measureEvaluations, in a function of its own: scripts/count-jacobians.sh has
callgrind dump its counts after each call (--dump-after), one file per run. noipa: no clone or
inlined copy hides it from that option. */
[[gnu::noipa]] SpinUpResult runCountedCase(const std::function<SpinUpResult()>& run) {
    return run();
}

/** How many derivative evaluations the rows that decide the published headline's bands take
(printHeadline, docs/benchmark-spinup.txt): each row run once at each of the accuracies a band
judges it by (its own and kNearbyAccuracyFactors times it, in the order 0.95, 1, 1.05; a band
takes the typical one), observed as the headline observes it, with its steps and Simbody's
realizations (Integrator::getNumRealizations, every derivative evaluation). These are fixed
copies of the published winners, so they must follow the bands when those change. How many of
the evaluations are CPodes's difference-quotient Jacobians (one evaluation per state each)
Simbody does not say; scripts/count-jacobians.sh counts them. */
void measureEvaluations(const Settings& settings) {
    std::printf("\nDerivative evaluations of the rows that decide the headline's bands, each run "
                "once at %s times its accuracy (scripts/count-jacobians.sh counts how many of "
                "them are CPodes's Jacobians):\n",
                describeNearbyFactors().c_str());
    std::printf("%-12s %-80s %6s %7s %12s %9s\n", "model", "configuration", "states", "steps",
                "realizations", "per_step");
    const auto print = [](const char* model, const std::string& configuration,
                          const SpinUpResult& r) {
        std::printf("%-12s %-80s %6d %7d %12d %9.2f\n", model, configuration.c_str(), r.states,
                    r.steps, r.realizations, double(r.realizations) / std::max(r.steps, 1));
    };
    const std::vector<double> factors = {kNearbyAccuracyFactors.front(), 1.0,
                                         kNearbyAccuracyFactors.back()};
    // FlexBeam's: one beam in cantilever modes with the third-order field (2 modes for the
    // 0.5 % and 0.2 % bands, 3 for 0.05 %); then, with the second-order field alone, the 0.5 %
    // band's (the static reduction, explicit) and the finer bands' (three beams, CPodes).
    SpinUpOptions cubic2 = beamOptions(1, 2), cubic3 = beamOptions(1, 3);
    for (SpinUpOptions* o : {&cubic2, &cubic3})
        o->basis = flexbeam::ReductionBasis::CantileverModes, o->fieldOrder = 3;
    SpinUpOptions coarse = beamOptions(1, 0);
    coarse.basis = flexbeam::ReductionBasis::CraigBampton;
    SpinUpOptions fine = recommendedOptions(3, 0);
    fine.run.accuracy = 3e-5;
    for (SpinUpOptions o : {cubic2, cubic3, coarse, fine}) {
        o.run.duration = settings.duration, o.run.observeSteps = !settings.reports;
        for (double factor : factors) {
            const SpinUpOptions at = atAccuracyFactor(o, factor);
            print("FlexBeam", describeBeam(at),
                  runCountedCase([&] { return flexbeam::examples::runSpinUp(at); }));
        }
    }
    // The chain's: 16, 32 and 64 segments for the 0.5 %, 0.2 % and 0.05 % bands (2 to 8 with
    // --quick).
    for (const auto& [segments, accuracy] : {std::make_pair(16, 1e-5), std::make_pair(32, 2e-5),
                                              std::make_pair(64, 1e-6)}) {
        flexbeam::benchmarks::RigidChainOptions o;
        o.segments = settings.quick ? segments / 8 : segments;
        o.run.integrator = "cpodes", o.stiffnessDamping = 1e-3, o.run.accuracy = accuracy;
        o.run.duration = settings.duration, o.run.observeSteps = !settings.reports;
        for (double factor : factors) {
            const flexbeam::benchmarks::RigidChainOptions at = atAccuracyFactor(o, factor);
            print("rigid chain", describeChain(at),
                  runCountedCase([&] { return flexbeam::benchmarks::runRigidChainSpinUp(at); }));
        }
    }
}

/** Explicit Runge-Kutta-Merson against implicit CPodes (BDF), undamped and damped. */
void compareIntegrators(const Settings& settings, double reference) {
    std::printf("\nIntegrators (accuracy 1e-6):\n");
    std::vector<Row> rows;
    for (const std::string name : {"rkmerson", "cpodes"}) {
        for (int b : settings.quick ? std::vector<int>{1} : std::vector<int>{1, 2}) {
            SpinUpOptions o = beamOptions(b, 2);
            o.run.integrator = name;
            rows.push_back(measureBeam(settings, o, "FlexBeam"));
        }
        rows.push_back(measureChain(settings, settings.quick ? 8 : 16, name));
    }
    for (int b : settings.quick ? std::vector<int>{1} : std::vector<int>{1, 2})
        for (const std::string name : {"rkmerson", "cpodes"}) {
            SpinUpOptions o = recommendedOptions(b, 2);
            o.run.integrator = name;
            rows.push_back(measureBeam(settings, o, "FlexBeam"));
        }
    printRows(rows, reference);
}

/** The headline figures in a few minutes: steps with and without the axial vibration, the cost
of one evaluation against one rigid body, mesh independence, and the speed ratio against the
rigid chain at equal accuracy, each model in its cheapest setting measured here. */
/** The row of the library's defaults beside the bands' winners: its error and, in each band it
passes by the same rule (its worst error of the nearby runs and its refinements', among `rows`),
its speed ratio against the band's chain row, re-timed alternately. */
void printDefaultsRow(const Row& defaults, const std::vector<Row>& rows,
                      const std::vector<Row>& chains, double reference,
                      const std::vector<double>& tolerances, const Settings& settings) {
    using flexbeam::benchmarks::typicalAccuracyFactor;
    const std::vector<Row> all = join(rows, chains);
    std::printf("The library's defaults (SpinUpOptions() and ReductionOptions(): %s): peak "
                "%.6f m, error %.3f %% (refined: %s)\n", defaults.configuration.c_str(),
                defaults.maxDeflection, 100 * std::abs(defaults.maxDeflection / reference - 1),
                describeRefinements(defaults, all, reference).c_str());
    for (double tolerance : tolerances) {
        std::printf("  error <= %.2f %%: ", 100 * tolerance);
        const Row* chain = cheapestConvergedWithin(chains, all, reference, tolerance);
        if (!cheapestConvergedWithin(std::vector<Row>{defaults}, all, reference, tolerance)) {
            std::printf("the defaults are not within this band (missed)\n");
            continue;
        }
        if (!chain) {
            std::printf("no chain row passes\n");
            continue;
        }
        const Alternated t = timeAlternately([&] { defaults.rerun(typicalAccuracyFactor(defaults)); },
                                             [&] { chain->rerun(typicalAccuracyFactor(*chain)); },
                                             alternations(settings));
        std::printf("against the rigid chain %s: speed ratio %.1f (re-timed alternately: %.3f s "
                    "against %.3f s)\n", describeChoice(*chain).c_str(),
                    t.secondSeconds / t.firstSeconds, t.firstSeconds, t.secondSeconds);
    }
}

void printHeadline(const Settings& given) {
    // In a few minutes: a case that is slow (and so never a band's cheapest) is timed once.
    Settings settings = given;
    settings.budget = std::min(given.budget, 8.0);
    settings.nearby = true;
    // Reference: Richardson extrapolation of the 16- and 32-segment chains (error O(1/N^2)).
    std::vector<Row> chains;
    for (int n : {8, 16, 32}) chains.push_back(measureChain(settings, n, "rkmerson"));
    for (int n : {8, 16, 32, 64, 128})
        chains.push_back(measureChain(settings, n, "cpodes", 1e-6, 1e-3));
    // Each model is offered the same looser accuracies in CPodes (kLooseAccuracies), the
    // setting in which loosening pays for both: the cheapest row in a band may be either. The
    // chain's Runge-Kutta-Merson step is held by its stiffest joint, not by accuracy; one row
    // shows it.
    for (double accuracy : kLooseAccuracies)
        for (int n : {16, 32, 64}) chains.push_back(measureChain(settings, n, "cpodes", accuracy, 1e-3));
    chains.push_back(measureChain(settings, 16, "rkmerson", 1e-4));
    const double d16 = chains[1].maxDeflection, d32 = chains[2].maxDeflection;
    const double reference = (32.0 * 32 * d32 - 16.0 * 16 * d16) / (32.0 * 32 - 16.0 * 16);

    // FlexBeam: undamped Runge-Kutta-Merson, and the chain's best setting, CPodes with the same
    // stiffness-proportional damping beta = 1e-3, in the spinup example's basis (free-tip modes,
    // Craig-Bampton for all but the last beam of a series). The paper's model (Craig-Bampton,
    // dynamic axis) and Craig-Bampton rows for comparison; Craig-Bampton with 0 normal modes is
    // the static (Guyan) reduction. The rows include the refinements (one more mode, twice the
    // beams) that a band's cheapest row must pass.
    std::vector<Row> beams;
    SpinUpOptions dynamic = beamOptions(1, 2);
    dynamic.axial = flexbeam::AxialModel::Dynamic;
    dynamic.basis = flexbeam::ReductionBasis::CraigBampton;
    beams.push_back(measureBeam(settings, dynamic, "FlexBeam"));
    for (const auto& bm : std::vector<std::pair<int, int>>{{1, 0}, {1, 1}, {1, 2}, {1, 3}, {2, 0}}) {
        SpinUpOptions o = beamOptions(bm.first, bm.second);
        o.basis = flexbeam::ReductionBasis::CraigBampton;
        beams.push_back(measureBeam(settings, o, "FlexBeam"));
    }
    for (const auto& bm : std::vector<std::pair<int, int>>{{1, 0}, {1, 1}, {1, 2}, {1, 3}, {2, 0}, {2, 1}, {4, 0}, {6, 0}})
        beams.push_back(measureBeam(settings, beamOptions(bm.first, bm.second), "FlexBeam"));
    for (const auto& bm : std::vector<std::pair<int, int>>{
             {1, 0}, {1, 1}, {1, 2}, {2, 0}, {2, 1}, {2, 2}, {3, 0}, {3, 1}, {4, 0}, {4, 1}, {4, 2}})
        beams.push_back(measureBeam(settings, recommendedOptions(bm.first, bm.second), "FlexBeam"));
    for (double accuracy : kLooseAccuracies)
        for (const auto& bm : std::vector<std::pair<int, int>>{{1, 1}, {2, 0}, {2, 1}, {3, 0}, {4, 0}, {4, 1}}) {
            SpinUpOptions o = recommendedOptions(bm.first, bm.second);
            o.run.accuracy = accuracy;
            beams.push_back(measureBeam(settings, o, "FlexBeam"));
        }
    // One beam's undamped explicit step can be set by accuracy (its fastest vibration is slow).
    for (int b : {1, 2}) {
        SpinUpOptions o = beamOptions(b, 0);
        o.run.accuracy = 1e-4;
        beams.push_back(measureBeam(settings, o, "FlexBeam"));
    }
    // The last beam in cantilever modes alone, without tip body: 2 + k of them span the
    // free-tip subspace of k normal modes (the same model, docs/theory.md §12), 1 is the first
    // bending mode alone.
    for (const auto& bm : std::vector<std::pair<int, int>>{{1, 1}, {1, 2}, {1, 3}, {1, 4}, {2, 2}}) {
        SpinUpOptions o = beamOptions(bm.first, bm.second);
        o.basis = flexbeam::ReductionBasis::CantileverModes;
        beams.push_back(measureBeam(settings, o, "FlexBeam"));
        if (bm == std::make_pair(1, 2)) {
            o.run.accuracy = 1e-4;
            beams.push_back(measureBeam(settings, o, "FlexBeam"));
        }
    }
    // One beam in cantilever modes with its field beyond second order (docs/theory.md §14):
    // orders 3 and 4, and 5 as order 4's refinement (its next order, AccuracyBands.h), each
    // with the modes that refine the one before, and orders 3 and 4 with twice the elements
    // (the refinement of their mesh).
    const std::size_t secondOrderRows = beams.size();
    for (int order : {3, 4, 5})
        for (int modes = 2; modes <= (order == 5 ? 4 : 5); ++modes)
            for (int elements : {12, 24}) {
                if (order == 5 && elements == 24) continue;
                SpinUpOptions o = beamOptions(1, modes);
                o.basis = flexbeam::ReductionBasis::CantileverModes;
                o.fieldOrder = order, o.elementsPerBeam = elements;
                beams.push_back(measureBeam(settings, o, "FlexBeam"));
            }
    std::printf("Headline: spin-up, %.0f s simulated; accuracy 1e-6 unless acc; inextensible axis "
                "unless 'dynamic axial'; free-tip modes (on the last beam of a series) unless "
                "'Craig-Bampton' or 'cantilever modes' (the last beam's modes alone); the paper's "
                "second-order field unless 'field order'; undamped unless beta (D = beta K, "
                "joints c = beta k); %s.\n",
                settings.duration,
                settings.reports ? "100 Hz interpolated reports, as the spinup example"
                                 : "the tip observed at the integrator's steps (no reports)");
    std::printf("Reference (Richardson, rkmerson chains of 16 and 32 segments): %.6f m\n\n",
                reference);
    printRows(join(beams, chains), reference);

    RigidBodyOnPin rigidModel;
    SpinUpOptions coarse = beamOptions(1, 2), fine = beamOptions(1, 2), modal = beamOptions(1, 4);
    coarse.elementsPerBeam = 8, fine.elementsPerBeam = 64, dynamic.elementsPerBeam = 8;
    modal.elementsPerBeam = 8, modal.basis = flexbeam::ReductionBasis::CantileverModes;
    SpinUpOptions cubic2 = modal, cubic3 = modal, quartic = modal;
    cubic2.modes = 2, cubic2.fieldOrder = 3;
    cubic3.modes = 3, cubic3.fieldOrder = 3;
    quartic.modes = 3, quartic.fieldOrder = 4;
    SpinUpModel coarseModel(coarse), fineModel(fine), dynamicModel(dynamic), modalModel(modal),
        cubic2Model(cubic2), cubic3Model(cubic3), quarticModel(quartic);
    const EvaluationCosts e = secondsPerEvaluation(
        {&rigidModel.system, &coarseModel.updSystem(), &fineModel.updSystem(),
         &dynamicModel.updSystem(), &modalModel.updSystem(), &cubic2Model.updSystem(),
         &cubic3Model.updSystem(), &quarticModel.updSystem()},
        settings);
    std::printf("\nOne derivative evaluation against one rigid body on the same prescribed pin:\n");
    for (int i : {1, 2})
        std::printf("  1 beam x 2 modes, built from %2d elements: %.1f us vs %.1f us: ratio %.2f\n",
                    i == 1 ? 8 : 64, 1e6 * e.seconds[i], 1e6 * e.seconds[0], e.ratio[i]);
    std::printf("  1 beam x 2 modes, dynamic axial, 8 elements: %.1f us: ratio %.2f\n",
                1e6 * e.seconds[3], e.ratio[3]);
    std::printf("  1 beam x 4 cantilever modes (the same subspace, no tip body), 8 elements: "
                "%.1f us: ratio %.2f\n", 1e6 * e.seconds[4], e.ratio[4]);
    for (int i : {5, 6, 7})
        std::printf("  1 beam x %d cantilever modes, field order %d, 8 elements: %.1f us: ratio "
                    "%.2f\n", i == 5 ? 2 : 3, i == 7 ? 4 : 3, 1e6 * e.seconds[i], e.ratio[i]);

    std::printf("\nSpeed ratio at equal accuracy (rigid-chain time / FlexBeam time), each "
                "model's row of least typical time (the median of its runs at %s "
                "times its accuracy) whose worst error of those runs is in the band, and so are "
                "its refinements' (FlexBeam: one more mode, twice the beams, or for a field "
                "beyond second order one more mode, the next order and twice the elements; "
                "chain: twice the segments; either: accuracy 1e-6):\n",
                describeNearbyFactors().c_str());
    printSpeedRatios(beams, chains, reference, {0.005, 0.002, 0.0005}, 2, settings);
    std::printf("\n");
    Row defaults = measureBeam(settings, defaultOptions(), "FlexBeam");
    defaults.configuration = "library defaults = " + defaults.configuration;
    printDefaultsRow(defaults, beams, chains, reference, {0.005, 0.002, 0.0005}, settings);
    std::printf("\nThe same with FlexBeam's second-order rows only (the paper's field; the "
                "previous headline's rows):\n");
    printSpeedRatios(std::vector<Row>(beams.begin(), beams.begin() + secondOrderRows), chains,
                     reference, {0.005, 0.002, 0.0005}, 2, settings, false);
}

/** The spatial table's name of a basis: "" for Craig-Bampton's. */
std::string basisTag(flexbeam::ReductionBasis basis) {
    switch (basis) {
        case flexbeam::ReductionBasis::FreeTipModes: return ", free-tip";
        case flexbeam::ReductionBasis::CantileverModes: return ", cantilever";
        default: return "";
    }
}

/** One run of the spatial blade (SpatialBladeSpinUp.h). */
struct BladeRow {
    std::string model, configuration;
    flexbeam::benchmarks::SpatialBladeResult result;
    int runs = 0;
    double seconds = 0;
    /** The case again at its accuracy times the factor, for the alternate re-timing. */
    std::function<void(double accuracyFactor)> rerun = nullptr;
    /** The same case at the nearby accuracies (Settings::nearby): factor, result, seconds. */
    struct Nearby {
        double accuracyFactor;
        flexbeam::benchmarks::SpatialBladeResult result;
        double seconds;
    };
    std::vector<Nearby> nearby;
    int beams = 0, modes = 0, segments = 0;  ///< the discretization (AccuracyBands.h, Row)
    double accuracy = 1e-6;
    /** FlexBeam's reduction basis and mode selection (each a family of its own). */
    flexbeam::ReductionBasis basis = flexbeam::ReductionBasis::CraigBampton;
    std::string selection;
    /** The tip-twist errors of its own run and of each nearby run (in order), against the
    reference twist (TimeHistory.h, scoreHistory); set once the reference is known. */
    flexbeam::benchmarks::HistoryScore twist;
    std::vector<flexbeam::benchmarks::HistoryScore> nearbyTwist;
    /** The larger relative error of the flap and lag peaks against the reference. */
    double error(double flap, double lag) const { return errorOf(result, flap, lag); }
    static double errorOf(const flexbeam::benchmarks::SpatialBladeResult& r, double flap,
                          double lag) {
        return std::max(std::abs(r.maxFlap - flap) / std::abs(flap),
                        std::abs(r.maxLag - lag) / std::abs(lag));
    }
};

/** `selection`: FlexBeam's mode selection in words, appended to its basis in the configuration
and, like the basis, a family of its own for the refinement check ("" for the lowest modes). */
BladeRow measureBlade(const Settings& settings, flexbeam::benchmarks::SpatialBladeOptions o,
                      const std::string& selection = "") {
    o.run.observeSteps = !settings.reports;
    BladeRow row;
    const Timed t = timeMedian([&] { row.result = flexbeam::benchmarks::runSpatialBladeSpinUp(o); },
                               settings.runs, settings.budget);
    row.runs = t.runs, row.seconds = t.medianSeconds;
    const auto run = [](const flexbeam::benchmarks::SpatialBladeOptions& options) {
        return flexbeam::benchmarks::runSpatialBladeSpinUp(options);
    };
    row.rerun = [o, run](double factor) { run(atAccuracyFactor(o, factor)); };
    for (const auto& n : runNearby(settings, row.seconds, o, run))
        row.nearby.push_back({n.factor, n.result, n.seconds});
    row.accuracy = o.run.accuracy;
    const int modes = o.modeSelection == flexbeam::ModeSelection::PerFamily
                          ? std::accumulate(o.modesPerFamily.begin(), o.modesPerFamily.end(), 0)
                          : o.modes;
    if (o.segments > 0) row.segments = o.segments;
    else row.beams = o.beams, row.modes = o.libraryDefaults ? 0 : modes;
    row.model = o.segments > 0 ? "rigid chain" : "FlexBeam";
    row.configuration = o.segments > 0 ? std::to_string(o.segments) + " segments"
                                       : std::to_string(o.beams) + " beam(s) x " +
                                             std::to_string(modes) + " modes";
    row.configuration += ", " + o.run.integrator;
    row.basis = o.basis, row.selection = selection;
    if (o.libraryDefaults)  // modes and basis are the library's: the states column counts them
        row.configuration = std::to_string(o.beams) + " beam(s), " + kLibraryDefaults + ", " +
                            o.run.integrator;
    else if (o.segments == 0) row.configuration += basisTag(o.basis) + selection;
    if (o.stiffnessDamping > 0) row.configuration += ", beta=" + shortNumber(o.stiffnessDamping);
    if (o.run.accuracy != 1e-6) row.configuration += ", acc=" + shortNumber(o.run.accuracy);
    return row;
}

/** The spatial blade: FlexBeam against the Gimbal chain, accuracy per cost and speed ratios. */
void compareSpatialBlade(const Settings& given) {
    using flexbeam::benchmarks::SpatialBladeOptions;
    Settings settings = given;
    settings.nearby = true;
    const double duration = settings.quick ? 0.2 : 3.0;
    const auto chain = [&](int segments, const std::string& integrator, double beta,
                           double accuracy = 1e-6) {
        SpatialBladeOptions o;
        o.segments = segments, o.run.integrator = integrator, o.stiffnessDamping = beta;
        o.run.accuracy = accuracy, o.run.duration = duration;
        return measureBlade(settings, o);
    };
    const auto beam = [&](int beams, int modes, const std::string& integrator, double beta,
                          double accuracy,
                          flexbeam::ReductionBasis basis = flexbeam::ReductionBasis::CraigBampton) {
        SpatialBladeOptions o;
        o.beams = beams, o.modes = modes, o.run.integrator = integrator, o.stiffnessDamping = beta;
        o.run.accuracy = accuracy, o.run.duration = duration, o.basis = basis;
        return measureBlade(settings, o);
    };
    // beta = 1e-4 s damps the fastest vibration of the beam (the table's last column: 2543 rad/s
    // for Craig-Bampton's 1 beam x 2 modes, at zeta = 0.13) and leaves the first flap mode
    // (26 rad/s) at 0.0013.
    const double beta = 1e-4;
    std::vector<BladeRow> chains, beams;
    std::vector<int> undamped = settings.quick ? std::vector<int>{2, 4} : std::vector<int>{4, 8, 16};
    while (!settings.quick && undamped.back() * 2 <= settings.spatialMaxSegments)
        undamped.push_back(undamped.back() * 2);
    for (int n : undamped) chains.push_back(chain(n, "rkmerson", 0));
    for (int n : settings.quick ? std::vector<int>{4} : std::vector<int>{4, 8, 16, 32})
        chains.push_back(chain(n, "cpodes", beta));
    for (int b : settings.quick ? std::vector<int>{1} : std::vector<int>{1, 2})
        beams.push_back(beam(b, 2, "rkmerson", 0, 1e-6));
    beams.push_back(beam(1, 1, "rkmerson", 0, 1e-6));
    if (!settings.quick) beams.push_back(beam(1, 3, "rkmerson", 0, 1e-6));  // refines 1 x 2
    for (int b : settings.quick ? std::vector<int>{1} : std::vector<int>{1, 2})
        beams.push_back(beam(b, 2, "cpodes", beta, 1e-6));
    beams.push_back(beam(1, 2, "rkmerson", 0, 1e-4));
    // The blade's tip is free: the free-tip basis, whose bending frequencies are the blade's own
    // (its fastest, 1614 rad/s with 2 modes, is the stiff plane's second bending mode, which
    // the tip's lag slope needs; torsion keeps its static tip shape in both bases).
    const flexbeam::ReductionBasis freeTip = flexbeam::ReductionBasis::FreeTipModes;
    if (!settings.quick)
        for (int m : {1, 2, 3}) beams.push_back(beam(1, m, "rkmerson", 0, 1e-6, freeTip));
    beams.push_back(beam(1, 2, "rkmerson", 0, 1e-4, freeTip));
    if (!settings.quick) beams.push_back(beam(2, 2, "rkmerson", 0, 1e-6, freeTip));
    // Cantilever modes alone, without tip body (docs/theory.md §12): the lowest of the tip-free
    // blade, 3 being two flap and one lag mode (26, 162, 258 rad/s), with no stiff-plane second
    // mode (1614 rad/s) for a tip slope; refined by one more mode and by two beams.
    const flexbeam::ReductionBasis modal = flexbeam::ReductionBasis::CantileverModes;
    beams.push_back(beam(1, 3, "rkmerson", 0, 1e-4, modal));
    if (!settings.quick) {
        for (int m : {3, 4, 5}) beams.push_back(beam(1, m, "rkmerson", 0, 1e-6, modal));
        beams.push_back(beam(2, 3, "rkmerson", 0, 1e-6, modal));
        for (double accuracy : kLooseAccuracies)
            if (accuracy != 1e-4) beams.push_back(beam(1, 3, "rkmerson", 0, accuracy, modal));
    }
    // The same with the blade's first torsion mode (940 rad/s, the fastest): m cantilever modes
    // chosen per family as 1 lag, m - 2 flap and 1 torsion mode; refined by one more flap mode
    // and by two beams.
    const auto twisting = [&](int count, int modes, double accuracy) {
        SpatialBladeOptions o;
        o.beams = count, o.run.integrator = "rkmerson", o.run.accuracy = accuracy;
        o.run.duration = duration, o.basis = modal;
        o.modeSelection = flexbeam::ModeSelection::PerFamily;
        o.modesPerFamily = {0, 1, modes - 2, 1};  // axial, lag (b2), flap (b3), torsion
        return measureBlade(settings, o, kWithTorsion);
    };
    beams.push_back(twisting(1, 4, 1e-4));
    if (!settings.quick) {
        beams.push_back(twisting(1, 4, 1e-6));
        beams.push_back(twisting(1, 5, 1e-6));
        beams.push_back(twisting(2, 4, 1e-6));
        for (double accuracy : kLooseAccuracies)
            if (accuracy != 1e-4) beams.push_back(twisting(1, 4, accuracy));
        // With the second torsion mode too (about 3 x 939 rad/s): 1 lag, 2 flap, 2 torsion.
        SpatialBladeOptions o;
        o.run.integrator = "rkmerson", o.run.duration = duration, o.basis = modal;
        o.modeSelection = flexbeam::ModeSelection::PerFamily;
        o.modesPerFamily = {0, 1, 2, 2};
        beams.push_back(measureBlade(settings, o, kWithTwoTorsion));
    }
    // What a user gets who sets nothing: a default-constructed ReductionOptions, only its
    // variant set (SpatialBladeOptions::libraryDefaults), in the default integrator setting.
    {
        SpatialBladeOptions o;
        o.libraryDefaults = true, o.run.integrator = "rkmerson", o.run.duration = duration;
        beams.push_back(measureBlade(settings, o, std::string(", ") + kLibraryDefaults));
    }
    // The same looser accuracies for both models (kLooseAccuracies), in CPodes for both and in
    // Runge-Kutta-Merson for the beam, whose explicit step accuracy can set.
    if (!settings.quick) {
        beams.push_back(beam(1, 2, "cpodes", beta, 1e-6, freeTip));
        for (double accuracy : kLooseAccuracies) {
            beams.push_back(beam(1, 2, "cpodes", beta, accuracy, freeTip));
            if (accuracy != 1e-4) beams.push_back(beam(1, 2, "rkmerson", 0, accuracy, freeTip));
            for (int n : {8, 16, 32}) chains.push_back(chain(n, "cpodes", beta, accuracy));
        }
    }

    // Reference: Richardson extrapolation of the two finest undamped chains (O(1/N^2)) of the
    // peaks. The tip twist's, pointwise in time, is from the three finest: the chain's twist
    // converges about as 1/N, not 1/N^2 (the ratios printed below are near 2; a spring on a
    // Gimbal's first angle a holds the joint's rotation-vector twist less b c / 2, b and c its
    // bending angles, an O(h) strain error), so the two finest alone would remove only a third
    // of the finest chain's error; quick runs, with two chains, take the two-level one.
    using flexbeam::benchmarks::convergenceRatio;
    using flexbeam::benchmarks::richardsonSecondOrder;
    const std::size_t c = undamped.size();
    const double n1 = undamped[c - 2], n2 = undamped[c - 1];
    const double flap = richardsonSecondOrder(chains[c - 2].result.maxFlap,
                                              chains[c - 1].result.maxFlap, n1, n2);
    const double lag = richardsonSecondOrder(chains[c - 2].result.maxLag,
                                             chains[c - 1].result.maxLag, n1, n2);
    const std::vector<double> twoLevelTwist = richardsonSecondOrder(
        chains[c - 2].result.tipTwist, chains[c - 1].result.tipTwist, n1, n2);
    const std::vector<double> twist =
        c >= 3 ? flexbeam::benchmarks::richardsonFirstAndSecondOrder(
                     chains[c - 3].result.tipTwist, chains[c - 2].result.tipTwist,
                     chains[c - 1].result.tipTwist)
               : twoLevelTwist;
    const double interval = SpatialBladeOptions().run.reportInterval;
    const int window = flexbeam::benchmarks::centredWindowSamples(kTwistSmoothingSeconds, interval);
    const std::vector<double> slowTwist =
        flexbeam::benchmarks::centredMovingAverage(twist, window);
    const auto scoreTwist = [&](const flexbeam::benchmarks::SpatialBladeResult& r) {
        return flexbeam::benchmarks::scoreHistory(r.tipTwist, twist, window);
    };
    for (std::vector<BladeRow>* rows : {&beams, &chains})
        for (BladeRow& b : *rows) {
            b.twist = scoreTwist(b.result);
            for (const BladeRow::Nearby& n : b.nearby) b.nearbyTwist.push_back(scoreTwist(n.result));
        }
    // The sample of largest |value|.
    const auto peakOf = [](const std::vector<double>& y) {
        return std::size_t(std::max_element(y.begin(), y.end(), [](double a, double b) {
                               return std::abs(a) < std::abs(b);
                           }) - y.begin());
    };
    const std::size_t twistPeak = peakOf(twist), slowPeak = peakOf(slowTwist);
    std::printf("\nSpatial blade: 1 m, 50 x 5 mm aluminium, pitched 20 deg, hub spun up about the "
                "vertical to %g rad/s in 2 s, gravity, %.1f s simulated; accuracy 1e-6 unless acc; "
                "undamped unless beta.\n", 10.0, duration);
    std::printf("Reference (Richardson, rkmerson chains of %d and %d segments): flap %.6f m, "
                "lag %.6f m\n", int(n1), int(n2), flap, lag);
    std::printf("Reference tip twist (the tip section's rotation about the root section's axis "
                "b1, relative to the pitched root frame, the b1 component of the rotation "
                "vector): %s, extrapolated pointwise in time at the %d report times "
                "(every %g s); largest |twist| %.6f rad at t = %.3f s; its slow part (centred "
                "moving average over %d samples, %.3f s, where the window fits) largest %.6f "
                "rad at t = %.3f s\n",
                c >= 3 ? ("the chains of " + std::to_string(undamped[c - 3]) + ", " +
                          std::to_string(int(n1)) + " and " + std::to_string(int(n2)) +
                          " segments, error c1/N + c2/N^2 (8 y_4N - 6 y_2N + y_N) / 3")
                             .c_str()
                       : "the same two chains, error O(1/N^2)",
                int(twist.size()), interval, twist[twistPeak], double(twistPeak) * interval,
                window, double(window - 1) * interval, slowTwist[slowPeak],
                double(slowPeak + std::size_t(window / 2)) * interval);
    if (c >= 3) {
        const auto& a = chains[c - 3].result, &b = chains[c - 2].result, &d = chains[c - 1].result;
        std::printf("Observed chain convergence ratio (%d, %d, %d segments): flap %.2f, lag %.2f "
                    "(4 for O(1/N^2))\n", undamped[c - 3], int(n1), int(n2),
                    convergenceRatio(a.maxFlap, b.maxFlap, d.maxFlap),
                    convergenceRatio(a.maxLag, b.maxLag, d.maxLag));
        const auto slowAt = [&](const std::vector<double>& y) {
            return flexbeam::benchmarks::centredMovingAverage(y, window)[slowPeak];
        };
        const auto rmsRatio = [&](const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& z) {
            // ||x - y|| / ||y - z||: the same ratio over the whole run, in magnitude.
            double xy = 0, yz = 0;
            for (std::size_t i = 0; i < x.size(); ++i)
                xy += (x[i] - y[i]) * (x[i] - y[i]), yz += (y[i] - z[i]) * (y[i] - z[i]);
            return std::sqrt(xy / yz);
        };
        const auto slow = [&](const std::vector<double>& y) {
            return flexbeam::benchmarks::centredMovingAverage(y, window);
        };
        std::printf("  tip twist: at its largest |twist| %.2f; at its largest slow twist %.2f; "
                    "RMS over the run of the successive differences %.2f (full), %.2f (slow) "
                    "(2 for O(1/N))\n",
                    convergenceRatio(a.tipTwist[twistPeak], b.tipTwist[twistPeak],
                                     d.tipTwist[twistPeak]),
                    convergenceRatio(slowAt(a.tipTwist), slowAt(b.tipTwist), slowAt(d.tipTwist)),
                    rmsRatio(a.tipTwist, b.tipTwist, d.tipTwist),
                    rmsRatio(slow(a.tipTwist), slow(b.tipTwist), slow(d.tipTwist)));
    }
    if (c >= 3) {
        const flexbeam::benchmarks::HistoryScore gap =
            flexbeam::benchmarks::scoreHistory(twoLevelTwist, twist, window);
        std::printf("  the two finest chains' second-order extrapolation against this reference: "
                    "slow %.2f %%, full %.2f %% (as the scores below)\n", 100 * gap.slow,
                    100 * gap.full);
    }
    std::printf("Twist scores: the RMS over the run of (twist - reference twist) relative to the "
                "largest |reference twist| (twist_full_%%), and the same of the two smoothed by "
                "the moving average, relative to the largest |smoothed reference| "
                "(twist_slow_%%).\n");
    std::printf("Band rule: a row qualifies for a band only if its deflection error is within "
                "the band (as below) AND its slow-twist RMS error is within %g %% (the worst of "
                "its runs at the nearby accuracies too; its refinements are held to the "
                "deflection band only).\n", 100 * kSlowTwistTolerance);
    // The bands' rows as the planar headline chooses them (AccuracyBands.h): converged, i.e.
    // with their refinements in the band too, each row's error the larger of flap and lag.
    const auto asRows = [&](const std::vector<BladeRow>& blades, const std::string& family) {
        std::vector<Row> rows;
        for (const BladeRow& b : blades) {
            Row r;
            r.model = b.model, r.configuration = b.configuration;
            r.states = b.result.states, r.steps = b.result.steps, r.runs = b.runs;
            r.seconds = b.seconds, r.rerun = b.rerun;
            r.family = family + (b.segments == 0 ? basisTag(b.basis) + b.selection : std::string());
            r.beams = b.beams, r.modes = b.modes, r.segments = b.segments, r.accuracy = b.accuracy;
            r.errorGiven = true, r.givenError = b.error(flap, lag);
            r.requiredError = b.twist.slow, r.requiredTolerance = kSlowTwistTolerance;
            for (std::size_t i = 0; i < b.nearby.size(); ++i) {
                const BladeRow::Nearby& n = b.nearby[i];
                flexbeam::benchmarks::NearbyRun run;
                run.accuracyFactor = n.accuracyFactor, run.steps = n.result.steps;
                run.seconds = n.seconds, run.givenError = BladeRow::errorOf(n.result, flap, lag);
                run.requiredError = b.nearbyTwist[i].slow;
                r.nearby.push_back(run);
            }
            rows.push_back(r);
        }
        return rows;
    };
    const std::vector<Row> beamRows = asRows(beams, "FlexBeam"),
                           chainRows = asRows(chains, "rigid chain");
    std::printf("\n%-12s %-62s %6s %8s %10s %4s %11s %11s %9s %13s %13s %13s %12s %9s %8s "
                "%13s\n", "model", "configuration", "states", "steps", "wall_s", "runs",
                "max_flap_m", "max_lag_m", "error_%", "twist_slow_%", "twist_full_%",
                "fastest_rad_s", "nearby_steps", "typical_s", "worst_%", "worst_slow_%");
    for (const auto& pair : {std::make_pair(&beams, &beamRows), std::make_pair(&chains, &chainRows)})
        for (std::size_t i = 0; i < pair.first->size(); ++i) {
            const BladeRow& r = (*pair.first)[i];
            const Row& row = (*pair.second)[i];
            std::printf("%-12s %-62s %6d %8d %10.3f %4d %11.6f %11.6f %9.3f %13.2f %13.2f %13s "
                        "%s %13.2f\n",
                        r.model.c_str(), r.configuration.c_str(), r.result.states, r.result.steps,
                        r.seconds, r.runs, r.result.maxFlap, r.result.maxLag,
                        100 * r.error(flap, lag), 100 * r.twist.slow, 100 * r.twist.full,
                        r.result.fastestBeamFrequency > 0
                            ? shortNumber(std::round(r.result.fastestBeamFrequency)).c_str()
                            : "-",
                        nearbyColumns(row, 0).c_str(),
                        100 * flexbeam::benchmarks::worstRequiredError(row));
        }
    std::printf("\nSpeed ratio at equal accuracy (rigid-chain time / FlexBeam time), each "
                "model's row of least typical time (the median of its runs at %s "
                "times its accuracy) whose worst error of those runs is in the band and whose "
                "worst slow-twist error of those runs is within %g %%, and whose refinements' "
                "errors are in the band (FlexBeam: one more mode, twice the beams; chain: twice "
                "the segments; either: accuracy 1e-6; in any integrator setting, the worst), the "
                "two re-timed alternately:\n",
                describeNearbyFactors().c_str(), 100 * kSlowTwistTolerance);
    printSpeedRatios(beamRows, chainRows, 0, {0.01, 0.005, 0.002}, 1, settings);
    // The blade's three lowest cantilever modes, which won the bands on deflection alone, hold
    // no torsion (a cantilever-mode beam twists only through the torsion modes it keeps,
    // docs/theory.md §12.3): what keeping the first one costs, by the same rules (the twist
    // rule included).
    const std::string withTorsionTag = basisTag(modal) + kWithTorsion;  // ", cantilever+torsion"
    const std::string withTorsion = "FlexBeam" + withTorsionTag;
    std::vector<Row> twistingRows;
    for (const Row& r : beamRows)
        if (r.family == withTorsion) twistingRows.push_back(r);
    std::printf("With the blade's first torsion mode kept (FlexBeam's '%s' rows only: 1 lag, "
                "m - 2 flap and 1 torsion cantilever mode), by the same rules:\n",
                withTorsionTag.substr(2).c_str());
    printSpeedRatios(twistingRows, chainRows, 0, {0.01, 0.005, 0.002}, 1, settings,
                     /*withoutCheckToo*/ false);
}

/** How fast the root bending moment converges with modes and beams (RootMomentConvergence.h);
accuracy only, nothing is timed. */
void compareRootMoments(const Settings& settings) {
    const double duration = settings.quick ? 2 : 10;
    const std::vector<int> segments = settings.quick ? std::vector<int>{8, 16}
                                                     : std::vector<int>{16, 32, 64};
    const std::vector<std::pair<int, int>> cases =
        settings.quick ? std::vector<std::pair<int, int>>{{1, 2}, {2, 2}}
                       : std::vector<std::pair<int, int>>{{1, 1}, {1, 2}, {1, 3}, {1, 4},
                                                          {2, 2}, {4, 2}};
    const flexbeam::benchmarks::RootMomentStudy study =
        flexbeam::benchmarks::studyRootMoment(duration, segments, cases);
    std::printf("\nRoot bending moment, spin-up, %.0f s simulated (Runge-Kutta-Merson, accuracy "
                "1e-6):\n", duration);
    for (std::size_t i = 0; i < study.segments.size(); ++i)
        std::printf("  rigid chain %3d segments: peak %.4f N m\n", study.segments[i],
                    study.chainPeaks[i]);
    std::printf("  reference (Richardson, O(1/N^2)): peak %.4f N m", study.referencePeak);
    if (study.observedRatio != 0)
        std::printf("; observed convergence ratio %.2f (4 for O(1/N^2))", study.observedRatio);
    std::printf("\n%-22s %12s %14s %22s\n", "FlexBeam", "peak_Nm", "peak_error_%",
                "largest_history_error_%");
    for (const flexbeam::benchmarks::RootMomentRow& r : study.beams)
        std::printf("%d beam(s) x %d mode(s)  %12.4f %14.3f %22.3f\n", r.beams, r.modes, r.peak,
                    100 * r.peakError, 100 * r.historyError);
}

/** How much of one beam's error is its field's order (FieldOrderStudy.h, docs/theory.md §13). */
void compareFieldOrders(const Settings& settings) {
    const int maxModes = settings.quick ? 2 : 5;
    const flexbeam::benchmarks::FieldOrderStudy study = flexbeam::benchmarks::studyFieldOrders(
        settings.duration, maxModes, settings.quick ? 4 : 16, 1e-10);
    std::printf("\nOne beam's error and its field's order: the modal elastica (clamped-free "
                "modes, the axis expanded in the section angle to the order given, Lagrange's "
                "equations of that field; classical Runge-Kutta, step %g s, %d x %d Gauss "
                "nodes), spin-up, %.0f s simulated.\n",
                flexbeam::benchmarks::ModalElasticaOptions().timeStep,
                flexbeam::benchmarks::ModalElasticaOptions().segments,
                flexbeam::benchmarks::ModalElasticaOptions().nodesPerSegment, settings.duration);
    std::printf("Reference (Richardson, rkmerson chains of %d and %d segments: %.6f, %.6f m): "
                "%.6f m\n",
                study.segments[0], study.segments[1], study.chainPeaks[0], study.chainPeaks[1],
                study.reference);
    std::printf("FlexBeam: 1 beam in as many cantilever modes with the field of the same order "
                "(ReductionOptions::fieldOrder), rkmerson, accuracy %g, built from finite "
                "elements and invariants\n\n",
                study.flexBeamAccuracy);
    std::printf("%-14s %5s %12s %8s %9s %10s %14s %18s\n", "field", "modes", "max_defl_m",
                "at_t_s", "error_%", "fastest", "FlexBeam_m", "FlexBeam-elastica");
    const auto print = [&](const flexbeam::benchmarks::FieldOrderRow& r, const char* note) {
        std::printf("%-14s %5d %12.7f %8.4f %9.4f %10.1f", describeElasticaField(r.field),
                    r.modes, r.result.maxDeflection, r.result.atTime,
                    100 * (r.result.maxDeflection / study.reference - 1),
                    r.result.fastestFrequency);
        if (std::isnan(r.flexBeamPeak))
            std::printf(" %14s %18s", "-", "-");
        else
            std::printf(" %14.7f %18.2e", r.flexBeamPeak, r.flexBeamPeak - r.result.maxDeflection);
        std::printf("%s\n", note);
    };
    for (const flexbeam::benchmarks::FieldOrderRow& r : study.rows) print(r, "");
    print(study.halfStep, "  (half the time step)");
    print(study.doubleQuadrature, "  (twice the quadrature segments)");
    std::printf("error_%%: against the reference, signed (+: the tip deflects more); fastest: "
                "the highest mode's clamped-free "
                "frequency [rad/s]; FlexBeam-elastica [m].\n");
}

void run(const Settings& settings) {
    if (settings.section == "headline") return printHeadline(settings);
    if (settings.section == "spatial") return compareSpatialBlade(settings);
    if (settings.section == "loads") return compareRootMoments(settings);
    if (settings.section == "evaluations") return measureEvaluations(settings);
    if (settings.section == "field-order") return compareFieldOrders(settings);
    const bool all = settings.section == "all";
    double reference = std::nan("");
    if (all || settings.section == "accuracy") reference = compareAccuracyAndCost(settings);
    if (all || settings.section == "linear") compareWithLinearModel(settings);
    if (all || settings.section == "series") measureSeriesScaling(settings);
    if (all || settings.section == "flexibility") measurePriceOfFlexibility(settings);
    if (all || settings.section == "integrators") compareIntegrators(settings, reference);
    if (all) compareSpatialBlade(settings);
    if (all) compareRootMoments(settings);
    if (all) measureEvaluations(settings);
    if (all) compareFieldOrders(settings);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace flexbeam::examples;
    Settings settings;
    CommandLine command(
        "spinup_benchmark",
        "Accuracy per cost of FlexBeam against rigid-segment chains on the spin-up.");
    command.addCount("--runs", settings.runs, 1, 100,
                     "timed repetitions per case, median reported (a case stops repeating once "
                     "it has used --budget seconds)");
    command.addNumber("--budget", settings.budget, NumberRange::between(0, 1e5),
                      "wall-time budget per case [s]");
    command.addCount("--max-segments", settings.maxSegments, 8, 1024,
                     "finest rigid chain: 4, 8, 16, ... segments up to N");
    command.addCount("--spatial-max-segments", settings.spatialMaxSegments, 16, 256,
                     "finest undamped chain of the spatial section (32 adds about 3 minutes)");
    command.addSwitch("--quick", settings.quick,
                      "smoke run: 2 s simulated, few cases, one run each (numbers not "
                      "meaningful)");
    command.addSwitch("--reports", settings.reports,
                      "time the planar runs with the spinup example's 100 Hz interpolated "
                      "reports (default: the tip observed at the integrator's steps, its peak "
                      "interpolated between them)");
    command.addChoice("--section", settings.section,
                      {"all", "accuracy", "linear", "series", "flexibility", "integrators",
                       "spatial", "loads", "evaluations", "field-order", "headline"},
                      "only one part (headline: the headline ratios in a few minutes, not part "
                      "of all)");
    return runExample(command, argc, argv, [&] {
        if (settings.quick) settings.runs = 1, settings.duration = 2;
        run(settings);
        return int(kExitSuccess);
    });
}
