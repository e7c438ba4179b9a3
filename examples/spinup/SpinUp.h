#ifndef FLEXBEAM_EXAMPLES_SPINUP_H_
#define FLEXBEAM_EXAMPLES_SPINUP_H_

/** @file
The planar spin-up benchmark (paper §3.2, eq. 36; docs/simbody.md §5): a beam clamped to a hub
whose angle is prescribed, theta(t) = Omega/T [t^2/2 + (T/2pi)^2 (cos(2 pi t/T) - 1)] for t < T,
Omega (t - T/2) after. Defaults: the classic benchmark (Wu & Haug 1988) with E = 6.8952e10 Pa;
the paper prints E = 1.3359e10, which does not give its own Table 2 (several metres of
deflection instead of 0.54 m). */

#include <Simbody.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "flexbeam/FlexibleBeamSeries.h"

namespace flexbeam {
namespace examples {

/** The classic benchmark beam (docs/simbody.md §5): length [m], area [m^2], second moment [m^4],
density [kg/m^3]. */
constexpr double kSpinUpLength = 8.0, kSpinUpArea = 7.2968e-5, kSpinUpSecondMoment = 8.2189e-9,
                 kSpinUpDensity = 2766.67;

/** How a spin-up is integrated and reported, whatever models the beam. */
struct SpinUpRun {
    std::string integrator = "rkmerson";  ///< as makeIntegrator()
    double accuracy = 1e-6;               ///< integrator accuracy, in (0, 1)
    double duration = 20.0;               ///< simulated time [s]
    double reportInterval = 0.01;         ///< [s]
    /** Stop (and report divergence) when the deflection is not finite or exceeds this [m];
    infinity: never stop. */
    double divergenceLimit = 8.0;
    /** Benchmark mode: no reports (`samples` stays empty). The tip is observed at the
    integrator's own steps and its peak found between them by cubic Hermite interpolation
    (StepPeak.h), so that a timing measures the simulation and not Simbody's interpolated
    reports, each of which copies the State (as costly as several derivative evaluations,
    whatever the model). */
    bool observeSteps = false;
};

/** The hub's prescribed spin-up (eq. 36). */
struct SpinUpManoeuvre {
    double omega = 4.0;        ///< final spin rate [rad/s]
    double spinUpTime = 15.0;  ///< T [s]
};

struct SpinUpOptions {
    int beams = 1;            ///< in series
    /** The beams' reduction, as ReductionOptions (every default is the library's: the
    recommended model, docs/options.md). normalModes: per beam, beyond the tip's coordinates,
    or with cantilever modes the last beam's only coordinates (the others, Craig-Bampton, get
    as many beyond their tips'); kAutomatic: the library's choice (2). */
    int modes = ReductionOptions::kAutomatic;
    /** ReductionOptions::fieldOrder: 1 the classical linear FFR model, 2 the paper's, 3 to 5 for
    one beam in cantilever modes (docs/theory.md §14); kAutomatic: the library's choice (3 for
    one beam in cantilever modes, 2 otherwise). */
    int fieldOrder = ReductionOptions::kAutomatic;
    /** Axial treatment: Inextensible (the default) or Dynamic (the paper's model with its axial
    vibration). */
    AxialModel axial = AxialModel::Inextensible;
    /** Reduction basis: Automatic (the default: the spin-up's tip carries nothing, so cantilever
    modes), FreeTipModes, CraigBampton (the paper's) or CantileverModes. With beams in series
    only the last uses FreeTipModes or CantileverModes. */
    ReductionBasis basis = ReductionBasis::Automatic;
    double youngsModulus = 6.8952e10;
    int elementsPerBeam = 12; ///< finite elements used to build each beam's invariants
    /** beta of stiffness-proportional damping D = beta K [s]; 0 (the benchmark) is undamped. A
    small beta damps the stiff axial mode (zeta = beta omega / 2) and barely the bending ones. */
    double stiffnessDamping = 0;
    SpinUpManoeuvre manoeuvre;
    /** How it is integrated. The integrator "cpodes" (implicit BDF) suits stiff axial modes. */
    SpinUpRun run;
    bool visualize = false;   ///< show the run in simbody-visualizer
    /** With `visualize`: seconds the final frame stays on screen before the run returns (for a
    screenshot; scripts/render-spinup-frame.sh). */
    double visualizeHold = 0;

    /** The beams' ReductionOptions (planar, elementsPerBeam, modes, fieldOrder, axial, basis). */
    ReductionOptions reduction() const;
};

struct SpinUpSample {
    double time;           ///< [s]
    double tipTransverse;  ///< tip deflection normal to the hub's x axis, in the hub frame [m]
    double tipAxial;       ///< tip displacement along it (negative: foreshortening) [m]
    double theta;          ///< hub angle [rad]
    /** Bending moment at the root about the spin axis: what the beam exerts on the hub, from
    its elastic strains (FlexibleBeam::calcSectionLoads at x = 0) [N m]. */
    double rootMoment;
};

/** The tip's deflection normal to the hub's x axis, in the hub frame, and its rate measured in
the rotating hub frame: what SpinUpRun::observeSteps observes. */
struct TipTransverseMotion {
    double deflection;  ///< [m]
    double rate;        ///< [m/s]
};

struct SpinUpResult {
    std::vector<SpinUpSample> samples;
    double maxDeflection = 0;  ///< signed value of largest |tip transverse deflection| [m]
    double timeOfMax = 0;
    bool diverged = false;
    int steps = 0;  ///< integrator steps taken
    /** The integrator's realizations of the system to Acceleration (Integrator::
    getNumRealizations): the derivative evaluations, each a full Simbody realization. */
    int realizations = 0;
    int states = 0; ///< continuous states (q, u and the beams' modal velocities z)
    /** runSpinUp: the fastest vibration of any one beam clamped at its root
    (ReducedBeam::calcClampedFrequencies), which holds an explicit integrator's step [rad/s]. */
    double fastestBeamFrequency = 0;
};

/** The spin-up system, built but not simulated: the example runs it, the benchmarks time its
parts (benchmarks/). */
class SpinUpModel {
public:
    explicit SpinUpModel(const SpinUpOptions& options);
    SpinUpModel(const SpinUpModel&) = delete;
    SpinUpModel& operator=(const SpinUpModel&) = delete;

    SimTK::MultibodySystem& updSystem() { return system_; }
    const SimTK::MultibodySystem& getSystem() const { return system_; }
    const SimTK::MobilizedBody& getHub() const { return series_->getBeam(0).getFrameBody(); }
    /** The last beam's tip body; throws for a cantilever-mode last beam, which has none. */
    const SimTK::MobilizedBody& getTip() const { return series_->getTipBody(); }
    /** The beams (alike but for the basis: with ReductionBasis::FreeTipModes or CantileverModes
    only the last uses it). */
    const FlexibleBeamSeries& getSeries() const { return *series_; }
    /** The report of state `s` (realized through Position): tip centroid in the hub frame. */
    SpinUpSample sample(const SimTK::State& s) const;
    /** The tip centroid's transverse deflection and rate in the hub frame (`s` realized through
    Velocity). */
    TipTransverseMotion calcTipTransverseMotion(const SimTK::State& s) const;

private:
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;  // the flexible-beam subsystem must come last
    FlexibleBeamSubsystem beams_;
    std::unique_ptr<FlexibleBeamSeries> series_;
};

/** Makes the integrator named by `name` ("rkmerson" or "cpodes"; otherwise throws
std::invalid_argument naming the parameter). */
std::unique_ptr<SimTK::Integrator> makeIntegrator(const std::string& name,
                                                  SimTK::MultibodySystem& system);

/** The hub's prescribed angle (eq. 36) as a Simbody Motion on `pin`; throws
std::invalid_argument for a non-finite omega or a T that is not positive and finite. */
void prescribeSpinUp(SimTK::MobilizedBody::Pin& pin, const SpinUpManoeuvre& manoeuvre);

/** The fastest vibration of any one beam of `series` clamped at its root
(ReducedBeam::calcClampedFrequencies), which holds an explicit integrator's step [rad/s]. */
double calcFastestBeamFrequency(const FlexibleBeamSeries& series);

/** The series' last tip point (its tip body's origin, or the deformed tip section's axis point
read from the modes when the last beam has no tip body) measured in `body`: its location in
`body`'s frame (Position stage), and its velocity relative to `body`, the time derivative of
that location, in `body`'s frame (Velocity stage). */
SimTK::Vec3 findTipLocationInBody(const FlexibleBeamSeries& series, const SimTK::State& s,
                                  const SimTK::MobilizedBody& body);
SimTK::Vec3 findTipVelocityInBody(const FlexibleBeamSeries& series, const SimTK::State& s,
                                  const SimTK::MobilizedBody& body);


/** Throws std::invalid_argument naming the setting when `run`'s accuracy is not in (0, 1) or
its report schedule is not valid (checkReportSchedule); the integrator name is checked by
makeIntegrator. */
void checkRun(const SpinUpRun& run);

/** Integrates `system` from its default state and reports every `run.reportInterval`: each
accepted state is realized through Report, turned into a sample by `sample`, passed to
`onSample` and tracked for the peak. With `run.observeSteps`, nothing is reported: `tip` is
read at every integrator step and the peak found between steps (StepPeak.h); `tip` is then
required (std::invalid_argument otherwise). Shared by the flexible beam and the benchmark's rigid
chain, so that both do the same work per report. */
SpinUpResult integrateSpinUp(
    SimTK::MultibodySystem& system, const SpinUpRun& run,
    const std::function<SpinUpSample(const SimTK::State&)>& sample,
    const std::function<void(const SpinUpSample&)>& onSample,
    const std::function<TipTransverseMotion(const SimTK::State&)>& tip = nullptr);

/** Runs the benchmark; `onSample` sees each report as it is made. */
SpinUpResult runSpinUp(const SpinUpOptions& options,
                       const std::function<void(const SpinUpSample&)>& onSample = nullptr);

/** The prescribed hub angle of eq. 36 and its first two time derivatives. */
void spinUpAngle(double t, double omega, double T, double& theta, double& rate, double& accel);

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_SPINUP_H_
