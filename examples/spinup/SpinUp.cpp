#include "SpinUp.h"

#include <Simbody.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "flexbeam/FlexibleBeam.h"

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

// Classic benchmark data (DESIGN.md §5).
const double kLength = 8.0, kArea = 7.2968e-5, kSecondMoment = 8.2189e-9, kDensity = 2766.67;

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

SpinUpResult runSpinUp(const SpinUpOptions& o,
                       const std::function<void(const SpinUpSample&)>& onSample) {
    BeamSection section;  // Euler-Bernoulli, planar: no rotary inertia
    section.axialStiffness = o.youngsModulus * kArea;
    section.bendingStiffness3 = o.youngsModulus * kSecondMoment;
    section.bendingStiffness2 = section.bendingStiffness3;      // unused by the planar beam
    section.torsionalStiffness = section.bendingStiffness3;     // unused by the planar beam
    section.massPerLength = kDensity * kArea;

    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    FlexibleBeamSubsystem beams(system);
    ReductionOptions reduction;
    reduction.elements = o.elementsPerBeam;
    reduction.normalModes = o.modes;
    reduction.variant = BeamVariant::Planar;
    reduction.secondOrder = !o.linear;
    FlexibleBeamSeries series(
        beams, BeamDefinition::uniform(kLength, section), o.beams, reduction,
        [&](const Body& hub) {
            MobilizedBody::Pin pin(matter.Ground(), Transform(), hub, Transform());
            Motion::Custom(pin, new SpinUpMotion(o.omega, o.spinUpTime));
            return pin;
        });
    const MobilizedBody& hub = series.getBeam(0).getFrameBody();
    const MobilizedBody& tip = series.getTipBody();

    std::unique_ptr<Visualizer> visualizer;
    if (o.visualize) {
        visualizer.reset(new Visualizer(system));
        system.addEventReporter(new Visualizer::Reporter(*visualizer, 1.0 / 30));
    }
    State state = system.realizeTopology();
    system.realizeModel(state);
    std::unique_ptr<Integrator> integratorPtr;
    if (o.integrator == "rkmerson") integratorPtr.reset(new RungeKuttaMersonIntegrator(system));
    else if (o.integrator == "cpodes") integratorPtr.reset(new CPodesIntegrator(system));
    else throw std::invalid_argument("integrator must be rkmerson or cpodes; got '" + o.integrator + "'");
    Integrator& integrator = *integratorPtr;
    integrator.setAccuracy(o.accuracy);
    integrator.initialize(state);

    SpinUpResult result;
    const int reports = int(std::lround(o.duration / o.reportInterval));
    for (int i = 0; i <= reports; ++i) {
        const double t = i * o.reportInterval;
        while (integrator.getTime() < t) integrator.stepTo(t);
        const State& s = integrator.getState();
        system.realize(s, Stage::Report);  // the accepted state: the validity check runs here
        // Tip centroid in the hub (root) frame, which rotates with the prescribed angle.
        const Vec3 tipInHub = ~hub.getBodyTransform(s) * tip.getBodyOriginLocation(s);
        const SpinUpSample sample{s.getTime(), tipInHub[1], tipInHub[0] - kLength,
                                  hub.getOneQ(s, 0)};
        result.samples.push_back(sample);
        if (onSample) onSample(sample);
        if (std::abs(sample.tipTransverse) > std::abs(result.maxDeflection))
            result.maxDeflection = sample.tipTransverse, result.timeOfMax = sample.time;
        if (!std::isfinite(sample.tipTransverse) ||
            std::abs(sample.tipTransverse) > o.divergenceLimit) {
            result.diverged = true;
            break;
        }
    }
    result.steps = integrator.getNumStepsTaken();
    return result;
}

}  // namespace examples
}  // namespace flexbeam
