#include "SpinUp.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

#include "ReportLoop.h"
#include "Visualization.h"

namespace flexbeam {
namespace examples {
namespace {

using namespace SimTK;

/** Hub angle of eq. 36 as a Simbody Motion. */
class SpinUpMotion : public Motion::Custom::Implementation {
public:
    SpinUpMotion(double omega, double T) : omega_(omega), T_(T) {}
    Implementation* clone() const override { return new SpinUpMotion(*this); }
    Motion::Level getLevel(const State&) const override { return Motion::Position; }
    void calcPrescribedPosition(const State& s, int, Real* q) const override {
        double rate, accel;
        spinUpAngle(s.getTime(), omega_, T_, q[0], rate, accel);
    }
    void calcPrescribedPositionDot(const State& s, int, Real* qdot) const override {
        double theta, accel;
        spinUpAngle(s.getTime(), omega_, T_, theta, qdot[0], accel);
    }
    void calcPrescribedPositionDotDot(const State& s, int, Real* qddot) const override {
        double theta, rate;
        spinUpAngle(s.getTime(), omega_, T_, theta, rate, qddot[0]);
    }

private:
    double omega_, T_;
};

const double kLength = kSpinUpLength, kArea = kSpinUpArea, kSecondMoment = kSpinUpSecondMoment,
             kDensity = kSpinUpDensity;

double sinc(double x) { return std::abs(x) < 1e-4 ? 1 - x * x / 6 : std::sin(x) / x; }

}  // namespace

void spinUpAngle(double t, double omega, double T, double& theta, double& rate, double& accel) {
    const double pi = 3.14159265358979323846;
    if (t < T) {
        // Eq. 36 with c = T/2pi, theta = Omega/T [t^2/2 + c^2 (cos(t/c) - 1)], written through
        // sinc so that no c^2 is formed: it neither overflows for a huge T nor cancels at
        // small t. c^2 (cos(t/c) - 1) = -(t^2/2) sinc^2(t/2c) and c sin(t/c) = t sinc(t/c).
        const double x = pi * t / T;  // t / 2c
        const double s = sinc(x);
        theta = omega / T * (t * t / 2) * (1 - s * s);
        rate = omega / T * t * (1 - sinc(2 * x));
        accel = omega / T * 2 * std::sin(x) * std::sin(x);  // 1 - cos(t/c)
    } else {
        theta = omega * (t - T / 2), rate = omega, accel = 0;
    }
}

void prescribeSpinUp(MobilizedBody::Pin& pin, const SpinUpManoeuvre& manoeuvre) {
    char text[160];
    if (!(std::isfinite(manoeuvre.omega))) {
        std::snprintf(text, sizeof text, "spin rate omega must be finite; got %.17g", manoeuvre.omega);
        throw std::invalid_argument(text);
    }
    if (!(std::isfinite(manoeuvre.spinUpTime) && manoeuvre.spinUpTime > 0)) {
        std::snprintf(text, sizeof text, "spin-up time T must be positive and finite; got %.17g",
                      manoeuvre.spinUpTime);
        throw std::invalid_argument(text);
    }
    Motion::Custom(pin, new SpinUpMotion(manoeuvre.omega, manoeuvre.spinUpTime));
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
    ReductionOptions reduction;
    reduction.elements = o.elementsPerBeam;
    reduction.normalModes = o.modes;
    reduction.variant = BeamVariant::Planar;
    reduction.secondOrder = !o.linear;
    reduction.axial = o.axial;
    series_.reset(new FlexibleBeamSeries(
        beams_, BeamDefinition::uniform(kLength, section, damping), o.beams, reduction,
        [&](const Body& hub) {
            MobilizedBody::Pin pin(matter_.Ground(), Transform(), hub, Transform());
            prescribeSpinUp(pin, o.manoeuvre);
            return pin;
        }));
}

SpinUpSample SpinUpModel::sample(const State& s) const {
    // Tip centroid in the hub (root) frame, which rotates with the prescribed angle.
    const MobilizedBody& hub = getHub();
    const Vec3 tipInHub = ~hub.getBodyTransform(s) * getTip().getBodyOriginLocation(s);
    const double rootMoment = series_->getBeam(0).calcSectionLoads(s, 0)[0][2];  // M3, about b3
    return SpinUpSample{s.getTime(), tipInHub[1], tipInHub[0] - kLength, hub.getOneQ(s, 0),
                        rootMoment};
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

SpinUpResult integrateSpinUp(MultibodySystem& system, const SpinUpRun& run,
                             const std::function<SpinUpSample(const State&)>& sample,
                             const std::function<void(const SpinUpSample&)>& onSample) {
    checkRun(run);
    State state = system.realizeTopology();
    system.realizeModel(state);
    const std::unique_ptr<Integrator> integrator = makeIntegrator(run.integrator, system);
    integrator->setAccuracy(run.accuracy);
    integrator->initialize(state);

    SpinUpResult result;
    result.states = state.getNY();
    integrateWithReports(system, *integrator, run.duration, run.reportInterval,
                         [&](const State& s) {
        const SpinUpSample report = sample(s);
        result.samples.push_back(report);
        if (onSample) onSample(report);
        if (std::abs(report.tipTransverse) > std::abs(result.maxDeflection))
            result.maxDeflection = report.tipTransverse, result.timeOfMax = report.time;
        result.diverged = std::isfinite(run.divergenceLimit) &&
                          (!std::isfinite(report.tipTransverse) ||
                           std::abs(report.tipTransverse) > run.divergenceLimit);
        return !result.diverged;
    });
    result.steps = integrator->getNumStepsTaken();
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
    const SpinUpResult result = integrateSpinUp(
        system, o.run,
        [&](const State& s) {
            if (visualizer) visualizer->report(s);
            return model.sample(s);
        },
        onSample);
    if (visualizer && o.visualizeHold > 0)
        std::this_thread::sleep_for(std::chrono::duration<double>(o.visualizeHold));
    return result;
}

}  // namespace examples
}  // namespace flexbeam
