// A flexible double pendulum: a beam whose frame rides on a pin under gravity, and a rigid link
// on a pin at the beam's tip body. Without damping it conserves energy; made stiff, it follows
// the rigid double pendulum with the same mass properties (error falling as 1/stiffness).

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "TestBeams.h"
#include "SimbodyTestSupport.h"
#include "flexbeam/FlexibleBeam.h"

namespace flexbeam {
namespace {

using namespace SimTK;

const double kLength = 1.0;
const Body::Rigid kLink(MassProperties(0.8, Vec3(0.3, 0, 0), Inertia(0.01, 0.08, 0.08)));

BeamSection section(double scale) { return test::softSection(scale); }

using test::advanceTo;

struct FlexibleDoublePendulum : test::BeamTestSystem {
    explicit FlexibleDoublePendulum(double scale)
        : model(kLength, section(scale), test::paperOptions(6, 2, BeamVariant::Planar)) {
        Force::Gravity(forces, matter, -YAxis, 9.81);
        beam.reset(new FlexibleBeam(beams, model, [&](const Body& b) {
            return MobilizedBody::Pin(matter.Ground(), Transform(), b, Transform());
        }));
        elbow = MobilizedBody::Pin(beam->updTipBody(), Transform(), kLink, Transform());
        state = system.realizeTopology();
        beam->getFrameBody().setOneQ(state, 0, 0.3);
        elbow.setOneQ(state, 0, 0.8);
        elbow.setOneU(state, 0, -1.0);
    }
    ReducedBeam model;
    std::unique_ptr<FlexibleBeam> beam;
    MobilizedBody::Pin elbow;
    State state;
};

TEST(FlexibleDoublePendulum, ConservesEnergy) {
    FlexibleDoublePendulum p(1);
    RungeKuttaMersonIntegrator integrator(p.system);
    integrator.setAccuracy(1e-10);
    integrator.initialize(p.state);
    p.system.realize(integrator.getState(), Stage::Dynamics);
    const double e0 = p.beams.calcEnergy(integrator.getState());
    advanceTo(integrator, 1.5);
    const State& s = integrator.getState();
    p.system.realize(s, Stage::Dynamics);
    EXPECT_GT(p.beam->calcStrainEnergy(s), 1e-3);
    EXPECT_NEAR(p.beams.calcEnergy(s) / e0, 1, 1e-7);
}

TEST(FlexibleDoublePendulum, StiffBeamMatchesTheRigidDoublePendulum) {
    // Rigid twin: the beam as a rigid link with its mass properties, section inertia included.
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::Gravity(forces, matter, -YAxis, 9.81);
    const BeamSection s = section(1);
    const double m = s.massPerLength * kLength;
    MobilizedBody::Pin upper(matter.Ground(), Transform(),
                             Body::Rigid(MassProperties(
                                 m, Vec3(kLength / 2, 0, 0),
                                 Inertia(s.getPolarRotaryInertia() * kLength,
                                         m * kLength * kLength / 3 + s.rotaryInertia2 * kLength,
                                         m * kLength * kLength / 3 + s.rotaryInertia3 * kLength))),
                             Transform());
    MobilizedBody::Pin lower(upper, Transform(Vec3(kLength, 0, 0)), kLink, Transform());
    State rigid = system.realizeTopology();
    upper.setOneQ(rigid, 0, 0.3), lower.setOneQ(rigid, 0, 0.8), lower.setOneU(rigid, 0, -1.0);
    RungeKuttaMersonIntegrator ri(system);
    ri.setAccuracy(1e-10);
    ri.initialize(rigid);
    advanceTo(ri, 0.6);
    const double upperRigid = upper.getOneQ(ri.getState(), 0);
    const double lowerRigid = lower.getOneQ(ri.getState(), 0);

    double previous = 0;
    for (double scale : {30.0, 300.0}) {
        FlexibleDoublePendulum p(scale);
        RungeKuttaMersonIntegrator integrator(p.system);
        integrator.setAccuracy(1e-9);
        integrator.initialize(p.state);
        advanceTo(integrator, 0.6);
        const double error =
            std::abs(p.beam->getFrameBody().getOneQ(integrator.getState(), 0) - upperRigid) +
            std::abs(p.elbow.getOneQ(integrator.getState(), 0) - lowerRigid);
        if (previous > 0) {
            EXPECT_NEAR(previous / error, 10, 3) << "error must fall as 1/stiffness";
            EXPECT_LT(error, 1e-3);
        }
        previous = error;
    }
}

}  // namespace
}  // namespace flexbeam
