// The exact coupling of FlexibleBeamSubsystem, tested with the simplest element (a point mass
// on a spring and damper sliding inside a body, tests/SliderElement.h) against the same
// mechanics built natively in Simbody (a Slider body with a spring and damper). Both systems
// are integrated with the same integrator and tolerance and must agree to integrator accuracy,
// with the body floating, on a pin under gravity, driven by a prescribed Motion, and inside a
// closed loop. A lagged or partial coupling is off by O(1) here: the slider carries a quarter
// of the mass.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <memory>

#include "FlexibleBeamSubsystemGuts.h"
#include "SimbodyTestSupport.h"
#include "SliderElement.h"
#include "SubsystemAccess.h"
#include "flexbeam/FlexibleBeamSubsystem.h"

namespace flexbeam {
namespace {

using namespace SimTK;

enum class Topology { Floating, PinUnderGravity, PrescribedMotion, ClosedLoop };

const Vec3 kR0(0.5, 0.1, -0.2);
const UnitVec3 kAxis(1, 1, 0.5);
const double kSliderMass = 0.7, kStiffness = 40, kS0 = 0.1, kSdot0 = -0.2;

/** One of the two builds of the same mechanics. */
class Model {
public:
    Model(Topology topology, bool native, double damping)
        : matter(system), forces(system) {
        const Body::Rigid bodyInfo(MassProperties(2.0, Vec3(0.1, 0.2, 0), Inertia(0.3, 0.4, 0.5)));
        if (topology != Topology::Floating) Force::Gravity(forces, matter, -YAxis, 9.81);
        if (topology == Topology::Floating) {
            body = MobilizedBody::Free(matter.Ground(), Transform(), bodyInfo, Transform());
        } else {
            body = MobilizedBody::Pin(matter.Ground(), Transform(), bodyInfo,
                                      Transform(Vec3(-0.3, 0.4, 0)));
        }
        if (topology == Topology::PrescribedMotion)
            Motion::Sinusoid(body, Motion::Position, 0.8, 3.0, 0.2);
        if (topology == Topology::ClosedLoop) {
            const Body::Rigid linkInfo(MassProperties(0.8, Vec3(0.5, 0, 0), Inertia(0.02, 0.3, 0.3)));
            link = MobilizedBody::Pin(body, Transform(Vec3(1, 0, 0)), linkInfo, Transform());
            Constraint::Rod(link, Vec3(1, 0, 0), matter.Ground(), Vec3(1.5, -0.6, 0),
                            rodLength());
        }
        if (native) {
            // Slider frame on B: origin r0, x axis along the slide direction.
            slider = MobilizedBody::Slider(
                body, Transform(Rotation(kAxis, XAxis), kR0),
                Body::Rigid(MassProperties(kSliderMass, Vec3(0), Inertia(0))), Transform());
            Force::MobilityLinearSpring(forces, slider, 0, kStiffness, 0);
            Force::MobilityLinearDamper(forces, slider, 0, damping);
        } else {
            beams.reset(new FlexibleBeamSubsystem(system));
            internal::SubsystemAccess::updGuts(*beams).adoptElement(std::make_shared<test::SliderElement>(
                body, kR0, kAxis, kSliderMass, kStiffness, damping, kS0, kSdot0));
        }
        state = system.realizeTopology();
        if (native) slider.setOneQ(state, 0, kS0), slider.setOneU(state, 0, kSdot0);
        if (topology == Topology::Floating) {
            body.setUToFitAngularVelocity(state, Vec3(0.5, 1.0, -0.7));
            body.setUToFitLinearVelocity(state, Vec3(0.2, 0, 0.1));
        } else if (topology != Topology::PrescribedMotion) {
            body.setOneU(state, 0, 1.5);
        }
        system.realizeModel(state);
        system.realize(state, Stage::Velocity);
        system.project(state, 1e-12);
    }

    double slideCoordinate(const State& s) const {
        return beams ? s.getZ(beams->getMySubsystemIndex())[0] : slider.getOneQ(s, 0);
    }
    double energy(const State& s) const {
        system.realize(s, Stage::Dynamics);
        return beams ? beams->calcEnergy(s) : system.calcEnergy(s);
    }
    static double rodLength() {  // the closing rod fits the reference configuration (q = 0)
        return (Vec3(-0.3, 0.4, 0) * -1 + Vec3(1, 0, 0) + Vec3(1, 0, 0) - Vec3(1.5, -0.6, 0)).norm();
    }

    MultibodySystem system;
    SimbodyMatterSubsystem matter;
    GeneralForceSubsystem forces;
    MobilizedBody body, link;
    MobilizedBody::Slider slider;
    std::unique_ptr<FlexibleBeamSubsystem> beams;
    State state;
};

using test::advanceTo;

void expectSameTrajectory(Topology topology, double damping) {
    Model native(topology, true, damping), element(topology, false, damping);
    RungeKuttaMersonIntegrator nativeIntegrator(native.system), elementIntegrator(element.system);
    for (Integrator* integrator : {&nativeIntegrator, &elementIntegrator}) {
        integrator->setAccuracy(1e-10);
        integrator->setConstraintTolerance(1e-12);
    }
    nativeIntegrator.initialize(native.state);
    elementIntegrator.initialize(element.state);
    double maxCoupling = 0;
    for (double t : {0.25, 0.5, 1.0, 1.5, 2.0}) {
        advanceTo(nativeIntegrator, t);
        advanceTo(elementIntegrator, t);
        ASSERT_DOUBLE_EQ(elementIntegrator.getTime(), t);
        const State& a = nativeIntegrator.getState();
        const State& b = elementIntegrator.getState();
        const Vector qa = native.body.getQAsVector(a), qb = element.body.getQAsVector(b);
        for (int i = 0; i < qa.size(); ++i) EXPECT_NEAR(qa[i], qb[i], 1e-7) << "t=" << t;
        const Vector ua = native.body.getUAsVector(a), ub = element.body.getUAsVector(b);
        for (int i = 0; i < ua.size(); ++i) EXPECT_NEAR(ua[i], ub[i], 1e-6) << "t=" << t;
        EXPECT_NEAR(native.slideCoordinate(a), element.slideCoordinate(b), 1e-7) << "t=" << t;
        EXPECT_NEAR(native.energy(a), element.energy(b), 1e-6) << "t=" << t;
        element.system.realize(b, Stage::Acceleration);
        maxCoupling = std::max(maxCoupling, element.beams->getCouplingResidual(b));
        if (topology == Topology::PrescribedMotion) {  // the torque the Motion needs
            native.system.realize(a, Stage::Acceleration);
            EXPECT_NEAR(native.matter.getMotionMultipliers(a)[0],
                        element.matter.getMotionMultipliers(b)[0], 1e-5) << "t=" << t;
        }
    }
    EXPECT_LT(maxCoupling, 1e-9);  // Dynamics-stage prediction = Simbody's own accelerations
}

TEST(CouplingEquivalence, FloatingBody) { expectSameTrajectory(Topology::Floating, 0.3); }
TEST(CouplingEquivalence, PinUnderGravity) { expectSameTrajectory(Topology::PinUnderGravity, 0.3); }
TEST(CouplingEquivalence, PrescribedMotion) { expectSameTrajectory(Topology::PrescribedMotion, 0.3); }
TEST(CouplingEquivalence, ClosedLoop) { expectSameTrajectory(Topology::ClosedLoop, 0.3); }

TEST(CouplingEquivalence, UndampedEnergyIsConserved) {
    Model element(Topology::ClosedLoop, false, 0.0);
    RungeKuttaMersonIntegrator integrator(element.system);
    integrator.setAccuracy(1e-10);
    integrator.setConstraintTolerance(1e-12);
    integrator.initialize(element.state);
    const double e0 = element.energy(integrator.getState());
    advanceTo(integrator, 2.0);
    ASSERT_NEAR(integrator.getTime(), 2.0, 1e-12);
    const double swing = std::abs(element.body.getOneQ(integrator.getState(), 0) -
                                  element.body.getOneQ(element.state, 0));
    EXPECT_GT(swing, 0.1);  // it did move
    EXPECT_NEAR(element.energy(integrator.getState()) / e0, 1, 1e-8) << e0;
}

TEST(CouplingEquivalence, MustBeTheLastForceSubsystem) {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    FlexibleBeamSubsystem beams(system);
    GeneralForceSubsystem forces(system);  // wrong: added after the beams
    try {
        system.realizeTopology();
        FAIL() << "no exception";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("last force subsystem"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace flexbeam
