#include "SpatialBladeSpinUp.h"

#include <Simbody.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "ReportLoop.h"
#include "SpinUp.h"
#include "StepPeak.h"
#include "TimeHistory.h"
#include "flexbeam/FlexibleBeamSeries.h"

namespace flexbeam {
namespace benchmarks {
namespace {

using namespace SimTK;

const double kLength = 1.0, kChord = 0.05, kThickness = 0.005, kPitch = 20 * Pi / 180;
const examples::SpinUpManoeuvre kManoeuvre{10.0, 2.0};  // Omega [rad/s], T [s]

BeamSection bladeSection() {
    return BeamSection::rectangle(/*E*/ 7.0e10, /*G*/ 2.6e10, /*rho*/ 2700, kChord, kThickness);
}

/** The rigid chain: segment j on a Gimbal from the end of segment j-1 (or the pitched root
frame on the hub), its three angles on springs by the trapezoidal rule (file comment). */
MobilizedBody addChain(GeneralForceSubsystem& forces, MobilizedBody& hub, const Transform& X_HB,
                       int segments, double beta, Vec3& tipStation) {
    const BeamSection s = bladeSection();
    const double h = kLength / segments, m = s.massPerLength * h;
    const Vec3 p_BC(h / 2, 0, 0);
    const Inertia centroidal(s.getPolarRotaryInertia() * h, m * h * h / 12 + s.rotaryInertia2 * h,
                             m * h * h / 12 + s.rotaryInertia3 * h);
    const Body::Rigid body(MassProperties(m, p_BC, centroidal.shiftFromMassCenter(-p_BC, m)));
    const Vec3 stiffness(s.torsionalStiffness / h, s.bendingStiffness2 / h, s.bendingStiffness3 / h);
    MobilizedBody parent = hub;
    for (int j = 0; j < segments; ++j) {
        const Transform X_PF = j == 0 ? X_HB : Transform(Vec3(h, 0, 0));
        MobilizedBody::Gimbal segment(parent, X_PF, body, Transform());
        for (int axis = 0; axis < 3; ++axis) {
            const double k = (j == 0 ? 2 : 1) * stiffness[axis];
            Force::MobilityLinearSpring(forces, segment, axis, k, 0);
            if (beta > 0) Force::MobilityLinearDamper(forces, segment, axis, beta * k);
        }
        parent = segment;
    }
    tipStation = Vec3(h, 0, 0);
    return parent;
}

}  // namespace

SpatialBladeResult runSpatialBladeSpinUp(const SpatialBladeOptions& o) {
    if (o.segments < 0) throw std::invalid_argument("segments must be >= 0 (0: FlexBeam)");
    if (o.beams < 1) throw std::invalid_argument("beams must be at least 1");
    if (o.modes < 0) throw std::invalid_argument("modes must be >= 0");
    if (!(o.stiffnessDamping >= 0)) throw std::invalid_argument("stiffnessDamping must be >= 0");
    examples::checkRun(o.run);

    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::Gravity(forces, matter, -YAxis, 9.81);
    FlexibleBeamSubsystem beams(system);
    // Hub on a pin about Ground y: its frame has z up (Ground y), x along the blade, y = -Ground z.
    const double hubMass = 1.0;
    MobilizedBody::Pin hub(matter.Ground(), Transform(Rotation(-Pi / 2, XAxis)),
                           Body::Rigid(MassProperties(hubMass, Vec3(0), Inertia(0.1))),
                           Transform());
    examples::prescribeSpinUp(hub, kManoeuvre);
    const Transform X_HB(Rotation(kPitch, XAxis));  // the blade's root section, pitched

    std::unique_ptr<FlexibleBeamSeries> series;
    MobilizedBody tip;
    Vec3 tipStation(0);
    if (o.segments > 0) {
        tip = addChain(forces, hub, X_HB, o.segments, o.stiffnessDamping, tipStation);
    } else {
        // With libraryDefaults, the library's defaults: nothing but the variant set.
        ReductionOptions reduction;
        reduction.variant = BeamVariant::Spatial;
        if (!o.libraryDefaults) {
            // PerFamily reads its counts, not normalModes (ReductionOptions::validate).
            reduction.normalModes =
                o.modeSelection == ModeSelection::Lowest ? o.modes : ReductionOptions::kAutomatic;
            reduction.modeSelection = o.modeSelection;
            reduction.modesPerFamily = o.modesPerFamily;
            reduction.axial = AxialModel::Inextensible;
            reduction.basis = o.basis;
        }
        BeamDamping damping;
        damping.stiffnessProportional = o.stiffnessDamping;
        series.reset(new FlexibleBeamSeries(beams, hub, X_HB,
                                            BeamDefinition::uniform(kLength, bladeSection(), damping),
                                            o.beams, reduction));
    }

    State state = system.realizeTopology();
    SpatialBladeResult result;
    if (series) result.fastestBeamFrequency = examples::calcFastestBeamFrequency(*series);
    result.states = state.getNY();
    const std::unique_ptr<Integrator> integrator = examples::makeIntegrator(o.run.integrator, system);
    integrator->setAccuracy(o.run.accuracy);
    // The tip in the hub frame and its velocity relative to the hub: the chain's last segment's
    // station, or the beam's tip (examples::findTipLocationInBody: a cantilever-mode blade has
    // no tip body).
    const auto tipInHub = [&](const State& s) {
        return series ? examples::findTipLocationInBody(*series, s, hub)
                      : tip.findStationLocationInAnotherBody(s, tipStation, hub);
    };
    const auto tipRateInHub = [&](const State& s) {
        return series ? examples::findTipVelocityInBody(*series, s, hub)
                      : tip.findStationVelocityInAnotherBody(s, tipStation, hub);
    };
    // The tip twist (file comment): the tip section's rotation relative to the pitched root
    // frame, as a rotation vector in that frame, along its b1.
    const auto tipTwist = [&](const State& s) {
        if (series) return series->calcTipTwist(s);
        const Rotation R_BT = ~X_HB.R() * tip.findBodyRotationInAnotherBody(s, hub);
        const Vec4 angleAxis = R_BT.convertRotationToAngleAxis();
        return angleAxis[0] * angleAxis[1];
    };
    const auto track = [&](double time, double flap, double lag) {
        if (std::abs(flap) > std::abs(result.maxFlap)) result.maxFlap = flap, result.timeOfMaxFlap = time;
        if (std::abs(lag) > std::abs(result.maxLag)) result.maxLag = lag;
    };
    if (o.run.observeSteps) {
        // As SpinUpRun::observeSteps: no reports; flap and lag at every step end, with their
        // rates in the hub frame, and their peaks between steps (StepPeak.h); the twist at every
        // step end, interpolated at the report times after the run.
        examples::StepPeakTracker flap, lag;
        std::vector<double> stepTimes, stepTwists;
        examples::integrateObservingSteps(system, *integrator, state, o.run.duration,
                                          [&](const State& s) {
            const Vec3 p = tipInHub(s), v = tipRateInHub(s);
            flap.add({s.getTime(), p[2], v[2]}), lag.add({s.getTime(), p[1], v[1]});
            if (stepTimes.empty() || s.getTime() > stepTimes.back())
                stepTimes.push_back(s.getTime()), stepTwists.push_back(tipTwist(s));
            return true;
        });
        track(flap.largest().t, flap.largest().y, lag.largest().y);
        const long long reports = std::llround(o.run.duration / o.run.reportInterval);
        std::vector<double> times;
        for (long long i = 0; i <= reports; ++i) times.push_back(double(i) * o.run.reportInterval);
        result.tipTwist = resampleCubic(stepTimes, stepTwists, times);
    } else {
        integrator->initialize(state);
        examples::integrateWithReports(system, *integrator, o.run.duration, o.run.reportInterval,
                                       [&](const State& s) {
            const Vec3 p_H = tipInHub(s);
            track(s.getTime(), p_H[2], p_H[1]);
            result.tipTwist.push_back(tipTwist(s));
            return true;
        });
    }
    result.steps = integrator->getNumStepsTaken();
    return result;
}

}  // namespace benchmarks
}  // namespace flexbeam
