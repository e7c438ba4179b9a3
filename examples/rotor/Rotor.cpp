#include "Rotor.h"

#include <Simbody.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "ModelSize.h"
#include "ReportLoop.h"
#include "flexbeam/FlexBeam.h"

namespace flexbeam {
namespace examples {
namespace {

using namespace SimTK;

/** The rotor system, its hub either spun up or steady. */
class RotorSystem {
public:
    RotorSystem(const RotorOptions& o, const std::function<void(MobilizedBody::Pin&)>& prescribe)
        : matter_(system_), forces_(system_) {
        if (o.gravity) Force::Gravity(forces_, matter_, -ZAxis, 9.81);
        beams_.reset(new FlexibleBeamSubsystem(system_));  // after every other force subsystem
        ReductionOptions reduction;
        reduction.elements = o.elements;
        reduction.variant = BeamVariant::Spatial;
        // The Campbell diagram's families, each from its own modes: Craig-Bampton's
        // fixed-interface modes per family, as the documented frequencies were computed.
        reduction.basis = ReductionBasis::CraigBampton;
        reduction.modeSelection = ModeSelection::PerFamily;
        reduction.modesPerFamily = {0, o.bendingModes, o.bendingModes, o.torsionModes};
        const BeamDefinition blade = BeamDefinition::fromStationTable(o.bladeTable);
        MobilizedBody::Pin hub(matter_.Ground(), Transform(),
                               Body::Rigid(MassProperties(20, Vec3(0), Inertia(2))), Transform());
        prescribe(hub);
        hub_ = hub;
        // The root: at the hub radius along x, tilted up out of the rotation plane by the
        // precone (a rotation about -y turns x towards +z).
        const Transform X_FB(Rotation(-o.preconeDegrees * Pi / 180, YAxis), Vec3(o.hubRadius, 0, 0));
        series_.reset(new FlexibleBeamSeries(*beams_, hub_, X_FB, blade, o.beams, reduction));
        state_ = system_.realizeTopology();
    }

    MultibodySystem& system() { return system_; }
    const SimbodyMatterSubsystem& matter() const { return matter_; }
    const FlexibleBeamSubsystem& beams() const { return *beams_; }
    const FlexibleBeamSeries& series() const { return *series_; }
    const MobilizedBody::Pin& hub() const { return hub_; }
    State& state() { return state_; }

private:
    MultibodySystem system_;
    SimbodyMatterSubsystem matter_;
    GeneralForceSubsystem forces_;
    std::unique_ptr<FlexibleBeamSubsystem> beams_;
    MobilizedBody::Pin hub_;
    std::unique_ptr<FlexibleBeamSeries> series_;
    State state_;
};

RotorSample sampleOf(const RotorSystem& rotor, const State& s) {
    RotorSample r;
    r.t = s.getTime();
    r.hubAngle = rotor.hub().getOneQ(s, 0);
    r.hubRate = rotor.hub().getOneU(s, 0);
    const FlexibleBeamSeries& series = rotor.series();
    const Vec3 tip = series.calcTipTransformInRootFrame(s).p();
    r.lag = tip[1], r.flap = tip[2];
    r.twist = series.calcTipTwist(s);
    const SpatialVec root = series.getBeam(0).calcSectionLoads(s, 0);
    r.rootTorsion = root[0][0], r.rootFlapMoment = root[0][1], r.rootLagMoment = root[0][2];
    r.rootAxialForce = root[1][0];
    Vector motionForces;
    rotor.matter().findMotionForces(s, motionForces);
    // findMotionForces gives the prescribed-motion forces with Simbody's multiplier sign: the
    // torque the hub's Motion applies is their negative (the energy balance checks it).
    r.hubTorque = -motionForces[rotor.hub().getFirstUIndex(s)];
    r.energy = rotor.beams().calcEnergy(s);
    return r;
}

}  // namespace

void RotorOptions::validate() const {
    if (bladeTable.empty()) throw std::invalid_argument("bladeTable: give a station table");
    if (beams < 1) throw std::invalid_argument("beams must be at least 1");
    if (bendingModes < 1) throw std::invalid_argument("bendingModes must be at least 1");
    if (torsionModes < 0) throw std::invalid_argument("torsionModes must be at least 0");
    if (elements < 2) throw std::invalid_argument("elements must be at least 2");
    checkModelSize(elements, 6 + 2 * bendingModes + torsionModes,
                   "6 at the tip, 2 x " + std::to_string(bendingModes) + " bending and " +
                       std::to_string(torsionModes) + " torsion modes");
    if (!(hubRadius >= 0 && std::isfinite(hubRadius)))
        throw std::invalid_argument("hubRadius must be finite and >= 0");
    if (!(std::abs(preconeDegrees) < 30))
        throw std::invalid_argument("preconeDegrees must be within +-30");
    if (!(accuracy > 0 && accuracy < 1)) throw std::invalid_argument("accuracy must be in (0, 1)");
    SpinUpLaw{finalRate, spinUpTime}.validate();
    checkReportSchedule(duration, reportInterval);
}

RotorRun runRotorSpinUp(const RotorOptions& o,
                        const std::function<void(const RotorSample&)>& onSample) {
    o.validate();
    RotorSystem rotor(o, [&](MobilizedBody::Pin& hub) {
        prescribeSpinUp(hub, SpinUpLaw{o.finalRate, o.spinUpTime});
    });
    // Start at rest in static equilibrium under gravity (the hub is prescribed, so it is not
    // a free state): the blade hangs in its droop instead of being released from straight.
    if (!solveSteadyState(rotor.beams(), rotor.state()).converged)
        throw std::runtime_error("rotor: no static equilibrium of the blade at rest");
    RungeKuttaMersonIntegrator integrator(rotor.system());
    integrator.setAccuracy(o.accuracy);
    integrator.initialize(rotor.state());
    RotorRun run;
    integrateWithReports(rotor.system(), integrator, o.duration, o.reportInterval,
                         [&](const State& s) {
                             const RotorSample sample = sampleOf(rotor, s);
                             run.samples.push_back(sample);
                             for (int b = 0; b < rotor.series().size(); ++b)
                                 run.withinValidityRange = run.withinValidityRange &&
                                     rotor.series().getBeam(b).isWithinValidityRange(s);
                             if (onSample) onSample(sample);
                             return true;
                         });
    run.steps = integrator.getNumStepsTaken();
    return run;
}

std::vector<RotorCampbellPoint> calcRotorCampbell(const RotorOptions& o,
                                                  const std::vector<double>& spins, int threads) {
    o.validate();
    return sweepInParallel<RotorCampbellPoint>(int(spins.size()), [&](int i) {
        RotorSystem rotor(o, [&](MobilizedBody::Pin& hub) { Motion::Steady(hub, spins[i]); });
        const SteadyStateResult steady = solveSteadyState(rotor.beams(), rotor.state());
        if (!steady.converged)
            throw std::runtime_error("rotor: no steady coned state at " + std::to_string(spins[i]) +
                                     " rad/s");
        const SystemLinearization linear(rotor.beams(), rotor.state());
        RotorCampbellPoint point;
        point.spin = spins[i];
        const std::vector<SystemMode> modes = linear.getVibrationModes();
        const std::vector<ModeFamily> families = rotor.series().classifyModes(linear, modes);
        // ModeFamily order: axial, bending along b2 (lag), along b3 (flap), torsion.
        std::vector<double>* into[] = {&point.axial, &point.lag, &point.flap, &point.torsion};
        for (std::size_t m = 0; m < modes.size(); ++m)
            into[int(families[m])]->push_back(modes[m].frequency);
        return point;
    }, threads);
}

}  // namespace examples
}  // namespace flexbeam
