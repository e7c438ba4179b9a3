#include "SpinUp.h"

#include <cmath>
#include <memory>
#include <stdexcept>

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

}  // namespace

void spinUpAngle(double t, double omega, double T, double& theta, double& rate, double& accel) {
    const double pi = 3.14159265358979323846;
    if (t < T) {
        const double c = T / (2 * pi);
        theta = omega / T * (t * t / 2 + c * c * (std::cos(t / c) - 1));
        rate = omega / T * (t - c * std::sin(t / c));
        accel = omega / T * (1 - std::cos(t / c));
    } else {
        theta = omega * (t - T / 2), rate = omega, accel = 0;
    }
}

void prescribeSpinUp(MobilizedBody::Pin& pin, double omega, double T) {
    Motion::Custom(pin, new SpinUpMotion(omega, T));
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
            prescribeSpinUp(pin, o.omega, o.spinUpTime);
            return pin;
        }));
}

SpinUpSample SpinUpModel::sample(const State& s) const {
    // Tip centroid in the hub (root) frame, which rotates with the prescribed angle.
    const MobilizedBody& hub = getHub();
    const Vec3 tipInHub = ~hub.getBodyTransform(s) * getTip().getBodyOriginLocation(s);
    return SpinUpSample{s.getTime(), tipInHub[1], tipInHub[0] - kLength, hub.getOneQ(s, 0)};
}

std::unique_ptr<Integrator> makeIntegrator(const std::string& name, MultibodySystem& system) {
    if (name == "rkmerson") return std::unique_ptr<Integrator>(new RungeKuttaMersonIntegrator(system));
    if (name == "cpodes") return std::unique_ptr<Integrator>(new CPodesIntegrator(system));
    throw std::invalid_argument("integrator must be rkmerson or cpodes; got '" + name + "'");
}

SpinUpResult integrateSpinUp(MultibodySystem& system, const SpinUpRun& run,
                             const std::function<SpinUpSample(const State&)>& sample,
                             const std::function<void(const SpinUpSample&)>& onSample) {
    State state = system.realizeTopology();
    system.realizeModel(state);
    const std::unique_ptr<Integrator> integrator = makeIntegrator(run.integrator, system);
    integrator->setAccuracy(run.accuracy);
    integrator->initialize(state);

    SpinUpResult result;
    result.states = state.getNY();
    const int reports = int(std::lround(run.duration / run.reportInterval));
    for (int i = 0; i <= reports; ++i) {
        const double t = i * run.reportInterval;
        while (integrator->getTime() < t) integrator->stepTo(t);
        const State& s = integrator->getState();
        system.realize(s, Stage::Report);  // the accepted state: the validity check runs here
        const SpinUpSample report = sample(s);
        result.samples.push_back(report);
        if (onSample) onSample(report);
        if (std::abs(report.tipTransverse) > std::abs(result.maxDeflection))
            result.maxDeflection = report.tipTransverse, result.timeOfMax = report.time;
        if (std::isfinite(run.divergenceLimit) &&
            (!std::isfinite(report.tipTransverse) ||
             std::abs(report.tipTransverse) > run.divergenceLimit)) {
            result.diverged = true;
            break;
        }
    }
    result.steps = integrator->getNumStepsTaken();
    return result;
}

SpinUpResult runSpinUp(const SpinUpOptions& o,
                       const std::function<void(const SpinUpSample&)>& onSample) {
    SpinUpModel model(o);
    MultibodySystem& system = model.updSystem();
    std::unique_ptr<Visualizer> visualizer;
    if (o.visualize) {
        visualizer.reset(new Visualizer(system));
        system.addEventReporter(new Visualizer::Reporter(*visualizer, 1.0 / 30));
    }
    const SpinUpRun run{o.integrator, o.accuracy, o.duration, o.reportInterval,
                        o.divergenceLimit};
    return integrateSpinUp(system, run, [&](const State& s) { return model.sample(s); },
                           onSample);
}

}  // namespace examples
}  // namespace flexbeam
