// The README's usage example, built in CI against the installed FlexBeam package
// (tests/CMakeLists.txt: installed_package_consumer): a flexible blade clamped to a hub on a
// pin, with a rigid link on an elbow pin at the blade's tip, swinging under gravity; then the
// same system linearized hanging at rest.
#include <Simbody.h>

#include <cmath>
#include <cstdio>

#include "flexbeam/FlexibleBeam.h"

int main() {
    using namespace SimTK;
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::Gravity gravity(forces, matter, -YAxis, 9.81);
    flexbeam::FlexibleBeamSubsystem beams(system);  // after every other force subsystem

    const flexbeam::BeamSection section =
        flexbeam::BeamSection::rectangle(/*E*/ 7.0e10, /*G*/ 2.6e10, /*rho*/ 2700,
                                         /*width*/ 0.03, /*height*/ 0.01);
    flexbeam::ReductionOptions options;              // the recommended model for...
    options.tip = flexbeam::TipAttachment::Body;     // ...a tip that carries a body
    const flexbeam::ReducedBeam model(/*length*/ 1.0, section, options);
    MobilizedBody::Pin hub(matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(1.0, Vec3(0), Inertia(0.1))), Transform());
    flexbeam::FlexibleBeam blade(beams, hub, Transform(), model);  // root clamped to the hub
    MobilizedBody::Pin elbow(blade.updTipBody(), Transform(),       // a rigid link at the tip
                             Body::Rigid(MassProperties(0.5, Vec3(0.2, 0, 0),
                                                        Inertia(0.005, 0.03, 0.03))),
                             Transform());

    State state = system.realizeTopology();
    elbow.setOneQ(state, 0, 0.5);
    RungeKuttaMersonIntegrator integrator(system);
    integrator.setAccuracy(1e-8);
    integrator.initialize(state);
    system.realize(integrator.getState(), Stage::Dynamics);
    const double e0 = beams.calcEnergy(integrator.getState());  // the whole system's energy
    while (integrator.getTime() < 0.2) integrator.stepTo(0.2);
    system.realize(integrator.getState(), Stage::Dynamics);
    const double drift = std::abs(beams.calcEnergy(integrator.getState()) / e0 - 1);
    std::printf("tip deflection %.6g m, energy drift %.2g\n",
                blade.calcElasticCoordinates(integrator.getState())(1), drift);

    // Hanging straight down, the system's small vibrations: the double pendulum's swings and
    // the blade's bending (flexbeam/Linearization.h).
    State hanging = system.realizeTopology();
    hub.setOneQ(hanging, 0, -Pi / 2);
    const flexbeam::SteadyStateResult steady = flexbeam::solveSteadyState(beams, hanging);
    const flexbeam::SystemLinearization linear(beams, hanging);
    const flexbeam::SystemMode lowest = linear.getVibrationModes().at(0);
    std::printf("at rest hanging: lowest frequency %.6g rad/s, damping ratio %.2g\n",
                lowest.frequency, lowest.dampingRatio);
    const bool linearOk = steady.converged && lowest.frequency > 0 &&
                          std::abs(lowest.dampingRatio) < 1e-6;
    return std::isfinite(drift) && drift < 1e-5 && linearOk ? 0 : 1;
}
