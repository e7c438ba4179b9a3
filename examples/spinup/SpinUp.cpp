#include "SpinUp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

#include "ReportLoop.h"
#include "StepPeak.h"
#include "flexbeam/SpinUpMotion.h"
#include "Visualization.h"

namespace flexbeam {
namespace examples {
namespace {

using namespace SimTK;

const double kLength = kSpinUpLength, kArea = kSpinUpArea, kSecondMoment = kSpinUpSecondMoment,
             kDensity = kSpinUpDensity;

}  // namespace

void spinUpAngle(double t, double omega, double T, double& theta, double& rate, double& accel) {
    SpinUpLaw{omega, T}.evaluate(t, theta, rate, accel);
}

void prescribeSpinUp(MobilizedBody::Pin& pin, const SpinUpManoeuvre& manoeuvre) {
    flexbeam::prescribeSpinUp(pin, SpinUpLaw{manoeuvre.omega, manoeuvre.spinUpTime});
}

double calcFastestBeamFrequency(const FlexibleBeamSeries& series) {
    double fastest = 0;
    for (int i = 0; i < series.size(); ++i) {
        const ReducedBeam& beam = series.getBeam(i).getModel();
        fastest = std::max(fastest,
                           beam.calcClampedFrequencies(beam.getNumClampedFrequencies()).maxCoeff());
    }
    return fastest;
}

SimTK::Vec3 findTipLocationInBody(const FlexibleBeamSeries& series, const State& s,
                                  const MobilizedBody& body) {
    const FlexibleBeam& last = series.getBeam(series.size() - 1);
    if (last.hasTipBody())
        return series.getTipBody().findStationLocationInAnotherBody(s, Vec3(0), body);
    return body.findStationAtGroundPoint(
        s, last.calcSectionTransformInGround(s, last.getModel().getLength()).p());
}

SimTK::Vec3 findTipVelocityInBody(const FlexibleBeamSeries& series, const State& s,
                                  const MobilizedBody& body) {
    const FlexibleBeam& last = series.getBeam(series.size() - 1);
    if (last.hasTipBody())
        return series.getTipBody().findStationVelocityInAnotherBody(s, Vec3(0), body);
    // The tip's velocity less that of the body's point it passes, in the body's frame.
    const Vec3 v_G = last.calcSectionVelocityInGround(s, last.getModel().getLength()) -
                     body.findStationVelocityInGround(s, findTipLocationInBody(series, s, body));
    return ~body.getBodyTransform(s).R() * v_G;
}

ReductionOptions SpinUpOptions::reduction() const {
    ReductionOptions r;
    r.elements = elementsPerBeam;
    r.normalModes = modes;
    r.variant = BeamVariant::Planar;
    r.fieldOrder = fieldOrder;
    r.axial = axial;
    r.basis = basis;
    return r;
}

SpinUpModel::SpinUpModel(const SpinUpOptions& o)
    : matter_(system_), forces_(system_), beams_(system_) {
    BeamSection section;  // Euler-Bernoulli, planar: no rotary inertia
    section.axialStiffness = o.youngsModulus * kArea;
    section.bendingStiffness3 = o.youngsModulus * kSecondMoment;
    section.bendingStiffness2 = section.bendingStiffness3;      // unused by the planar beam
    section.torsionalStiffness = section.bendingStiffness3;     // unused by the planar beam
    section.massPerLength = kDensity * kArea;

    BeamDamping damping;
    damping.stiffnessProportional = o.stiffnessDamping;
    series_.reset(new FlexibleBeamSeries(
        beams_, BeamDefinition::uniform(kLength, section, damping), o.beams, o.reduction(),
        [&](const Body& hub) {
            MobilizedBody::Pin pin(matter_.Ground(), Transform(), hub, Transform());
            prescribeSpinUp(pin, o.manoeuvre);
            return pin;
        }));
}

SpinUpSample SpinUpModel::sample(const State& s) const {
    // Tip centroid in the hub (root) frame, which rotates with the prescribed angle.
    const MobilizedBody& hub = getHub();
    const Vec3 tipInHub = findTipLocationInBody(*series_, s, hub);
    const double rootMoment = series_->getBeam(0).calcSectionLoads(s, 0)[0][2];  // M3, about b3
    return SpinUpSample{s.getTime(), tipInHub[1], tipInHub[0] - kLength, hub.getOneQ(s, 0),
                        rootMoment};
}

TipTransverseMotion SpinUpModel::calcTipTransverseMotion(const State& s) const {
    const MobilizedBody& hub = getHub();
    return TipTransverseMotion{findTipLocationInBody(*series_, s, hub)[1],
                               findTipVelocityInBody(*series_, s, hub)[1]};
}

std::unique_ptr<Integrator> makeIntegrator(const std::string& name, MultibodySystem& system) {
    if (name == "rkmerson") return std::unique_ptr<Integrator>(new RungeKuttaMersonIntegrator(system));
    if (name == "cpodes") return std::unique_ptr<Integrator>(new CPodesIntegrator(system));
    throw std::invalid_argument("integrator must be rkmerson or cpodes; got '" + name + "'");
}

void checkRun(const SpinUpRun& run) {
    if (!(run.accuracy > 0 && run.accuracy < 1)) {
        char text[120];
        std::snprintf(text, sizeof text, "integrator accuracy must be in (0, 1); got %.17g",
                      run.accuracy);
        throw std::invalid_argument(text);
    }
    checkReportSchedule(run.duration, run.reportInterval);
}

namespace {

/** Keeps the signed value of largest magnitude and its time, and flags divergence. */
void trackPeak(SpinUpResult& result, const SpinUpRun& run, double time, double deflection) {
    if (std::abs(deflection) > std::abs(result.maxDeflection))
        result.maxDeflection = deflection, result.timeOfMax = time;
    result.diverged = std::isfinite(run.divergenceLimit) &&
                      (!std::isfinite(deflection) || std::abs(deflection) > run.divergenceLimit);
}

/** SpinUpRun::observeSteps: the tip at every step end, the peak between steps (StepPeak.h). */
void observeSteps(const MultibodySystem& system, Integrator& integrator, const State& initial,
                  const SpinUpRun& run,
                  const std::function<TipTransverseMotion(const State&)>& tip,
                  SpinUpResult& result) {
    StepPeakTracker peaks;
    integrateObservingSteps(system, integrator, initial, run.duration, [&](const State& s) {
        const TipTransverseMotion m = tip(s);
        const SignalPeak onStep = peaks.add({s.getTime(), m.deflection, m.rate});
        trackPeak(result, run, onStep.t, onStep.y);
        // The step end itself too: a non-finite deflection is never a peak, but it diverged.
        if (!result.diverged) trackPeak(result, run, s.getTime(), m.deflection);
        return !result.diverged;
    });
}

}  // namespace

SpinUpResult integrateSpinUp(MultibodySystem& system, const SpinUpRun& run,
                             const std::function<SpinUpSample(const State&)>& sample,
                             const std::function<void(const SpinUpSample&)>& onSample,
                             const std::function<TipTransverseMotion(const State&)>& tip) {
    checkRun(run);
    if (run.observeSteps && !tip)
        throw std::invalid_argument(
            "integrateSpinUp: SpinUpRun::observeSteps needs the tip's motion (argument tip)");
    State state = system.realizeTopology();
    system.realizeModel(state);
    const std::unique_ptr<Integrator> integrator = makeIntegrator(run.integrator, system);
    integrator->setAccuracy(run.accuracy);

    SpinUpResult result;
    result.states = state.getNY();
    if (run.observeSteps) {
        observeSteps(system, *integrator, state, run, tip, result);
    } else {
        integrator->initialize(state);
        integrateWithReports(system, *integrator, run.duration, run.reportInterval,
                             [&](const State& s) {
            const SpinUpSample report = sample(s);
            result.samples.push_back(report);
            if (onSample) onSample(report);
            trackPeak(result, run, report.time, report.tipTransverse);
            return !result.diverged;
        });
    }
    result.steps = integrator->getNumStepsTaken();
    result.realizations = integrator->getNumRealizations();
    return result;
}

SpinUpResult runSpinUp(const SpinUpOptions& o,
                       const std::function<void(const SpinUpSample&)>& onSample) {
    SpinUpModel model(o);
    MultibodySystem& system = model.updSystem();
    std::unique_ptr<Visualizer> visualizer;
    if (o.visualize) {
        visualizer = startVisualizer(system);
        // Looking down the spin axis from 20 m: the 8 m beam stays in view as it turns.
        visualizer->setBackgroundType(Visualizer::SolidColor);
        visualizer->setBackgroundColor(Vec3(0.8, 0.9, 1.0));
        visualizer->setCameraTransform(Vec3(0, 0, 20));
    }
    SpinUpResult result = integrateSpinUp(
        system, o.run,
        [&](const State& s) {
            if (visualizer) visualizer->report(s);
            return model.sample(s);
        },
        onSample, [&](const State& s) { return model.calcTipTransverseMotion(s); });
    if (visualizer && o.visualizeHold > 0)
        std::this_thread::sleep_for(std::chrono::duration<double>(o.visualizeHold));
    result.fastestBeamFrequency = calcFastestBeamFrequency(model.getSeries());
    return result;
}

}  // namespace examples
}  // namespace flexbeam
