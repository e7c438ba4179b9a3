#ifndef FLEXBEAM_TESTS_SIMBODY_TEST_SUPPORT_H_
#define FLEXBEAM_TESTS_SIMBODY_TEST_SUPPORT_H_

// Helpers shared by the tests of the Simbody element.

#include <gtest/gtest.h>
#include <Simbody.h>

#include <memory>

#include "flexbeam/BeamSection.h"
#include "flexbeam/FlexibleBeam.h"
#include "flexbeam/FlexibleBeamSubsystem.h"

namespace flexbeam {
namespace test {

/** Integrator::stepTo() may return early (e.g. at the start of a continuous interval). */
inline void advanceTo(SimTK::Integrator& integrator, double t) {
    while (integrator.getTime() < t) integrator.stepTo(t);
}

/** The subsystems every test system with beams has, in the order the beams need (the
FlexibleBeamSubsystem after every other force subsystem). Fixtures derive from it. */
struct BeamTestSystem {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    FlexibleBeamSubsystem beams{system};
};

/** A flexible pendulum under gravity: a 1 m beam whose frame body it creates on a pin from
Ground, tilted 0.3 rad about x so that a spatial beam bends in both planes and twists; released
at 0.4 rad with -1 rad/s. */
struct FlexiblePendulum : BeamTestSystem {
    FlexiblePendulum(const BeamSection& section, const ReductionOptions& reduction,
                     double massFraction = 0.05)
        : model(1.0, section, reduction) {
        SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, 9.81);
        FlexibleBeamOptions options;
        options.bodyMassFraction = massFraction;
        beam.reset(new FlexibleBeam(beams, model, [&](const SimTK::Body& body) {
            return SimTK::MobilizedBody::Pin(matter.Ground(), SimTK::Transform(kTilt), body,
                                             SimTK::Transform());
        }, options));
        state = system.realizeTopology();
        beam->getFrameBody().setOneQ(state, 0, 0.4);
        beam->getFrameBody().setOneU(state, 0, -1.0);
    }
    static inline const SimTK::Rotation kTilt{0.3, SimTK::XAxis};
    ReducedBeam model;
    std::unique_ptr<FlexibleBeam> beam;
    SimTK::State state;
};

/** Integrates the undamped pendulum for 1 s at accuracy 1e-10, expecting its energy kept to
1e-7 and the coupling residual below 1e-8 every 0.1 s, and that the beam does deform. */
inline void expectPendulumConservesEnergy(FlexiblePendulum& p) {
    SimTK::RungeKuttaMersonIntegrator integrator(p.system);
    integrator.setAccuracy(1e-10);
    integrator.initialize(p.state);
    p.system.realize(integrator.getState(), SimTK::Stage::Dynamics);
    const double e0 = p.beams.calcEnergy(integrator.getState());
    for (double t = 0.1; t <= 1.0 + 1e-12; t += 0.1) {
        advanceTo(integrator, t);
        const SimTK::State& s = integrator.getState();
        p.system.realize(s, SimTK::Stage::Acceleration);
        EXPECT_LT(p.beams.getCouplingResidual(s), 1e-8) << "t=" << t;
        EXPECT_NEAR(p.beams.calcEnergy(s) / e0, 1, 1e-7) << "t=" << t;
    }
    EXPECT_GT(p.beam->calcStrainEnergy(integrator.getState()), 1e-4);  // it does deform
}

/** A soft, heavy-sectioned beam (scaled stiffness): every mode stays below a few hundred rad/s
so that explicit integration is quick; scale up for the stiff (rigid) limit. */
inline BeamSection softSection(double stiffnessScale) {
    BeamSection s;
    s.axialStiffness = 3.0e3 * stiffnessScale, s.torsionalStiffness = 2.0 * stiffnessScale;
    s.bendingStiffness2 = 15.0 * stiffnessScale, s.bendingStiffness3 = 40.0 * stiffnessScale;
    s.massPerLength = 2.5, s.rotaryInertia2 = 2.0e-3, s.rotaryInertia3 = 5.0e-3;
    return s;
}

}  // namespace test
}  // namespace flexbeam

#endif  // FLEXBEAM_TESTS_SIMBODY_TEST_SUPPORT_H_
