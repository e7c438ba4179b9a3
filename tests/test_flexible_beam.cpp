// The reduced beam as a Simbody element: frame body on a pin (a flexible pendulum), against the
// rigid body with the same mass properties in the stiff limit; conservation of the model's
// energy; independence of the mass share the Simbody bodies carry; tip body pose equal to the
// beam's own tip section.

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
const Rotation kFrameTilt = test::FlexiblePendulum::kTilt;  // the flexible pendulum's tilt

BeamSection section(double scale) { return test::softSection(scale); }

using test::advanceTo;

struct Pendulum : test::FlexiblePendulum {
    Pendulum(double stiffnessScale, double massFraction, BeamVariant variant = BeamVariant::Spatial)
        : FlexiblePendulum(section(stiffnessScale), test::paperOptions(6, 2, variant),
                           massFraction) {}
};

struct RigidPendulum {
    explicit RigidPendulum(const BeamSection& s) : matter(system), forces(system) {
        Force::Gravity(forces, matter, -YAxis, 9.81);
        const double m = s.massPerLength * kLength, L = kLength;
        const Inertia aboutOrigin(s.getPolarRotaryInertia() * L,
                                  m * L * L / 3 + s.rotaryInertia2 * L,
                                  m * L * L / 3 + s.rotaryInertia3 * L);
        body = MobilizedBody::Pin(matter.Ground(), Transform(kFrameTilt),
                                  Body::Rigid(MassProperties(m, Vec3(L / 2, 0, 0), aboutOrigin)),
                                  Transform());
        state = system.realizeTopology();
        body.setOneQ(state, 0, 0.4);
        body.setOneU(state, 0, -1.0);
    }
    MultibodySystem system;
    SimbodyMatterSubsystem matter;
    GeneralForceSubsystem forces;
    MobilizedBody::Pin body;
    State state;
};

double swingAngle(MultibodySystem& system, const State& initial, const MobilizedBody& body,
                  double t) {
    RungeKuttaMersonIntegrator integrator(system);
    integrator.setAccuracy(1e-9);
    integrator.initialize(initial);
    advanceTo(integrator, t);
    return body.getOneQ(integrator.getState(), 0);
}

TEST(FlexibleBeam, StiffPendulumConvergesToTheRigidOne) {
    RigidPendulum rigid(section(1));
    const double reference = swingAngle(rigid.system, rigid.state, rigid.body, 0.8);
    double previous = 0;
    for (double scale : {30.0, 300.0}) {
        Pendulum flexible(scale, 0.05);
        const double angle =
            swingAngle(flexible.system, flexible.state, flexible.beam->getFrameBody(), 0.8);
        const double error = std::abs(angle - reference);
        if (previous > 0) {
            EXPECT_NEAR(previous / error, 10, 3) << "error must fall as 1/stiffness";
            EXPECT_LT(error, 1e-4);
        }
        previous = error;
    }
}

TEST(FlexibleBeam, UndampedPendulumConservesEnergy) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        Pendulum p(1, 0.05, variant);
        RungeKuttaMersonIntegrator integrator(p.system);
        integrator.setAccuracy(1e-10);
        integrator.initialize(p.state);
        p.system.realize(integrator.getState(), Stage::Dynamics);
        const double e0 = p.beams.calcEnergy(integrator.getState());
        advanceTo(integrator, 1.0);
        const State& s = integrator.getState();
        p.system.realize(s, Stage::Acceleration);
        EXPECT_GT(p.beam->calcStrainEnergy(s), 1e-4);  // it does deform
        EXPECT_NEAR(p.beams.calcEnergy(s) / e0, 1, 1e-7);
        EXPECT_LT(p.beams.getCouplingResidual(s), 1e-8);
    }
}

TEST(FlexibleBeam, TwistedOffsetTaperedBladePendulumConservesEnergy) {
    // A blade from stations (docs/theory.md §10): pretwisted 0 -> 0.8 rad, tapered, its mass
    // centroid off the axis, swinging on the tilted pin under gravity. The offset centroid and
    // the product of inertia enter every inertial term; the energy stays a conserved Lagrangian
    // one and the coupling exact.
    BeamSection root = test::softSection(1), tip = test::softSection(0.5);
    root.twist = 0, tip.twist = 0.8;
    root.centroidOffset2 = 0.03, root.centroidOffset3 = -0.01;
    tip.centroidOffset2 = -0.01, tip.centroidOffset3 = 0.02;
    tip.massPerLength *= 0.6, tip.rotaryInertia2 *= 0.5, tip.rotaryInertia3 *= 0.5;
    const ReducedBeam model(BeamDefinition::fromStations({{0.0, root}, {kLength, tip}}),
                            test::paperOptions(6, 2, BeamVariant::Spatial));
    test::BeamTestSystem s;
    Force::Gravity(s.forces, s.matter, -YAxis, 9.81);
    FlexibleBeam beam(s.beams, model, [&](const Body& body) {
        return MobilizedBody::Pin(s.matter.Ground(), Transform(kFrameTilt), body, Transform());
    });
    State state = s.system.realizeTopology();
    beam.getFrameBody().setOneQ(state, 0, 0.4);
    beam.getFrameBody().setOneU(state, 0, -1.0);
    RungeKuttaMersonIntegrator integrator(s.system);
    integrator.setAccuracy(1e-10);
    integrator.initialize(state);
    s.system.realize(integrator.getState(), Stage::Dynamics);
    const double e0 = s.beams.calcEnergy(integrator.getState());
    advanceTo(integrator, 1.0);
    const State& end = integrator.getState();
    s.system.realize(end, Stage::Acceleration);
    EXPECT_GT(beam.calcStrainEnergy(end), 1e-4);
    EXPECT_NEAR(s.beams.calcEnergy(end) / e0, 1, 1e-7);
    EXPECT_LT(s.beams.getCouplingResidual(end), 1e-8);
    // The offsets move the beam's mass centre off the axis: m c = integral of mu e.
    const Eigen::Vector3d c = model.calcFirstMassMoment(Eigen::VectorXd::Zero(model.getNumCoordinates()));
    EXPECT_GT(std::abs(c(1)) + std::abs(c(2)), 1e-4);
}

/** The flexible pendulum under Force::UniformGravity instead of Force::Gravity. */
double swingUnderUniformGravity(double massFraction) {
    test::BeamTestSystem s;
    Force::UniformGravity(s.forces, s.matter, Vec3(0, -9.81, 0));
    const ReducedBeam model(kLength, section(1), test::paperOptions(6, 2, BeamVariant::Spatial));
    FlexibleBeamOptions options;
    options.bodyMassFraction = massFraction;
    FlexibleBeam beam(s.beams, model, [&](const Body& body) {
        return MobilizedBody::Pin(s.matter.Ground(), Transform(kFrameTilt), body, Transform());
    }, options);
    State state = s.system.realizeTopology();
    beam.getFrameBody().setOneQ(state, 0, 0.4);
    beam.getFrameBody().setOneU(state, 0, -1.0);
    return swingAngle(s.system, state, beam.getFrameBody(), 0.5);
}

TEST(FlexibleBeam, UniformGravityActsOnTheBeamLikeGravity) {
    // Every gravity a Simbody user can add must weigh the beam's own mass: the same motion as
    // under Force::Gravity, whatever share of the mass the Simbody bodies carry.
    Pendulum p(1, 0.05);
    const double reference = swingAngle(p.system, p.state, p.beam->getFrameBody(), 0.5);
    EXPECT_NEAR(swingUnderUniformGravity(0.05), reference, 1e-8);
    EXPECT_NEAR(swingUnderUniformGravity(0.5), reference, 1e-8);
}

TEST(FlexibleBeam, ResultsDoNotDependOnTheSimbodyMassShare) {
    Pendulum light(1, 0.02), heavy(1, 0.5);
    RungeKuttaMersonIntegrator a(light.system), b(heavy.system);
    for (Integrator* i : {&a, &b}) i->setAccuracy(1e-10);
    a.initialize(light.state), b.initialize(heavy.state);
    advanceTo(a, 1.0), advanceTo(b, 1.0);
    EXPECT_NEAR(light.beam->getFrameBody().getOneQ(a.getState(), 0),
                heavy.beam->getFrameBody().getOneQ(b.getState(), 0), 1e-7);
    const Eigen::VectorXd qa = light.beam->calcElasticCoordinates(a.getState());
    const Eigen::VectorXd qb = heavy.beam->calcElasticCoordinates(b.getState());
    EXPECT_LT((qa - qb).norm(), 1e-7 * (1 + qa.norm()));
}

TEST(FlexibleBeam, TipBodyIsTheDeformedTipSection) {
    // The tip body's origin is the deformed tip centroid to round-off; its orientation (the
    // Bushing's X-Y-Z angles from the second-order map) agrees with exp(vartheta~) of the
    // section to second order: the gap falls by 8 when the deformation halves.
    Pendulum p(1, 0.05);
    const int n = p.model.getNumCoordinates();
    Eigen::VectorXd direction(n);
    for (int i = 0; i < n; ++i) direction(i) = 0.5 + 0.1 * i * (i % 2 ? -1 : 1);
    double previousGap = 0;
    for (double amplitude : {0.08, 0.04, 0.02}) {
        p.beam->setElasticState(p.state, amplitude * direction, Eigen::VectorXd::Zero(n));
        p.system.realize(p.state, Stage::Position);
        const Eigen::VectorXd q = p.beam->calcElasticCoordinates(p.state);
        EXPECT_LT((q - amplitude * direction).norm(), 1e-12);  // the state round-trips
        const Transform section = p.beam->calcSectionTransformInGround(p.state, kLength);
        const Transform& tip = p.beam->getTipBody().getBodyTransform(p.state);
        EXPECT_LT((section.p() - tip.p()).norm(), 1e-13);
        const double gap = (~section.R() * tip.R()).convertRotationToAngleAxis()[0];
        if (previousGap > 0) {
            EXPECT_NEAR(previousGap / gap, 8, 1.0) << amplitude;
        }
        previousGap = gap;
    }
}

}  // namespace
}  // namespace flexbeam

namespace flexbeam {
namespace {

using namespace SimTK;

/** A free-floating beam: its frame body on a Free mobilizer from Ground, no gravity. */
struct FloatingBeam : test::BeamTestSystem {
    explicit FloatingBeam(double massFraction)
        : model(kLength, section(1), test::paperOptions(6, 2, BeamVariant::Spatial)) {
        FlexibleBeamOptions options;
        options.bodyMassFraction = massFraction;
        beam.reset(new FlexibleBeam(beams, model, [&](const Body& body) {
            // Bushing (Euler angles): a floating frame without quaternion constraints.
            return MobilizedBody::Bushing(matter.Ground(), Transform(), body, Transform());
        }, options));
        state = system.realizeTopology();
        system.realizeModel(state);
        const int n = model.getNumCoordinates();
        Eigen::VectorXd q(n), qdot(n);
        for (int i = 0; i < n; ++i) q(i) = 0.02 * (i % 3 - 1), qdot(i) = 0.1 * ((i + 1) % 3 - 1);
        beam->setElasticState(state, q, qdot);
        const Vector u = Vector(Vec6(0.3, -0.5, 1.2, 0.1, 0.2, -0.1));
        beam->getFrameBody().setUFromVector(state, u);
    }
    ReducedBeam model;
    std::unique_ptr<FlexibleBeam> beam;
    State state;
};

TEST(FlexibleBeam, FreeFloatingBeamConservesEnergyAndMomentum) {
    FloatingBeam f(0.05);
    RungeKuttaMersonIntegrator integrator(f.system);
    integrator.setAccuracy(1e-9);
    integrator.initialize(f.state);
    const State& s0 = integrator.getState();
    f.system.realize(s0, Stage::Dynamics);
    const double e0 = f.beams.calcEnergy(s0);
    const SpatialVec h0 = f.beam->calcMomentumInGround(s0);
    double energyDrift = 0, linearDrift = 0, angularDrift = 0;
    for (double t = 1; t <= 10; t += 1) {
        advanceTo(integrator, t);
        const State& s = integrator.getState();
        f.system.realize(s, Stage::Dynamics);
        const SpatialVec h = f.beam->calcMomentumInGround(s);
        energyDrift = std::max(energyDrift, std::abs(f.beams.calcEnergy(s) / e0 - 1));
        linearDrift = std::max(linearDrift, (h[1] - h0[1]).norm() / h0[1].norm());
        angularDrift = std::max(angularDrift, (h[0] - h0[0]).norm() / h0[0].norm());
    }
    EXPECT_LT(energyDrift, 1e-6);
    EXPECT_LT(linearDrift, 1e-6);
    EXPECT_LT(angularDrift, 1e-6);
}

TEST(FlexibleBeam, FreeFloatingBeamDoesNotDependOnTheMassShare) {
    FloatingBeam light(0.02), heavy(0.6);
    RungeKuttaMersonIntegrator a(light.system), b(heavy.system);
    for (Integrator* i : {&a, &b}) i->setAccuracy(1e-10);
    a.initialize(light.state), b.initialize(heavy.state);
    advanceTo(a, 1.0), advanceTo(b, 1.0);
    const Vector qa = light.beam->getFrameBody().getQAsVector(a.getState());
    const Vector qb = heavy.beam->getFrameBody().getQAsVector(b.getState());
    for (int i = 0; i < qa.size(); ++i) EXPECT_NEAR(qa[i], qb[i], 1e-7);
    const Eigen::VectorXd ea = light.beam->calcElasticCoordinates(a.getState());
    const Eigen::VectorXd eb = heavy.beam->calcElasticCoordinates(b.getState());
    EXPECT_LT((ea - eb).norm(), 1e-7);
}

TEST(FlexibleBeam, StiffFloatingBeamMovesAsTheRigidBody) {
    // The rigid twin: the beam's mass properties on the same Bushing from Ground.
    const BeamSection s = section(1);
    const double m = s.massPerLength * kLength, L = kLength;
    MultibodySystem rigidSystem;
    SimbodyMatterSubsystem matter(rigidSystem);
    GeneralForceSubsystem forces(rigidSystem);
    MobilizedBody::Bushing rigid(matter.Ground(), Transform(),
                                 Body::Rigid(MassProperties(
                                     m, Vec3(L / 2, 0, 0),
                                     Inertia(s.getPolarRotaryInertia() * L,
                                             m * L * L / 3 + s.rotaryInertia2 * L,
                                             m * L * L / 3 + s.rotaryInertia3 * L))),
                                 Transform());
    State rigidState = rigidSystem.realizeTopology();
    const Vector u = Vector(Vec6(0.3, -0.5, 1.2, 0.1, 0.2, -0.1));
    rigid.setUFromVector(rigidState, u);
    RungeKuttaMersonIntegrator ri(rigidSystem);
    ri.setAccuracy(1e-10);
    ri.initialize(rigidState);
    advanceTo(ri, 0.5);
    const Vector reference = rigid.getQAsVector(ri.getState());

    double previous = 0;
    for (double scale : {30.0, 300.0}) {
        MultibodySystem system;
        SimbodyMatterSubsystem m2(system);
        GeneralForceSubsystem f2(system);
        FlexibleBeamSubsystem beams(system);
        const ReducedBeam model(kLength, section(scale), test::paperOptions(6, 2, BeamVariant::Spatial));
        FlexibleBeam beam(beams, model, [&](const Body& body) {
            return MobilizedBody::Bushing(m2.Ground(), Transform(), body, Transform());
        });
        State state = system.realizeTopology();
        beam.getFrameBody().setUFromVector(state, u);
        RungeKuttaMersonIntegrator integrator(system);
        integrator.setAccuracy(1e-9);
        integrator.initialize(state);
        advanceTo(integrator, 0.5);
        const Vector q = beam.getFrameBody().getQAsVector(integrator.getState());
        double error = 0;
        for (int i = 0; i < 6; ++i) error = std::max(error, std::abs(q[i] - reference[i]));
        if (previous > 0) {
            EXPECT_NEAR(previous / error, 10, 3) << "error must fall as 1/stiffness";
            EXPECT_LT(error, 1e-5);
        }
        previous = error;
    }
}

TEST(FlexibleBeam, ModalDampingDissipatesEnergy) {
    // Damping from the beam data: the energy only decreases, at the rate qdot^T D qdot.
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    FlexibleBeamSubsystem beams(system);
    BeamDamping damping;
    damping.modalDampingRatio = 0.05;
    damping.stiffnessProportional = 1e-4;
    const ReducedBeam model(kLength, section(1), test::paperOptions(6, 2, BeamVariant::Planar),
                            damping);
    FlexibleBeam beam(beams, matter.updGround(), Transform(), model);
    State state = system.realizeTopology();
    const int n = model.getNumCoordinates();
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    q(1) = 0.02;
    beam.setElasticState(state, q, Eigen::VectorXd::Zero(n));
    RungeKuttaMersonIntegrator integrator(system);
    integrator.setAccuracy(1e-10);
    integrator.initialize(state);
    const auto dissipation = [&](const State& s) {
        const Eigen::VectorXd qdot = beam.calcElasticRates(s);
        return qdot.dot(model.getDampingMatrix() * qdot);
    };
    system.realize(integrator.getState(), Stage::Dynamics);
    const double e0 = beams.calcEnergy(integrator.getState());
    double previous = e0, dissipated = 0, lastRate = dissipation(integrator.getState());
    const double dt = 0.001;
    for (int i = 1; i <= 1000; ++i) {
        advanceTo(integrator, i * dt);
        const State& s = integrator.getState();
        system.realize(s, Stage::Dynamics);
        const double e = beams.calcEnergy(s), rate = dissipation(s);
        EXPECT_LE(e, previous + 1e-12);
        dissipated += 0.5 * dt * (rate + lastRate);  // trapezoid of qdot^T D qdot
        previous = e, lastRate = rate;
    }
    // dE/dt = -qdot^T D qdot: the energy lost is the dissipation integral (sampled every ms:
    // the stiffness-proportional part damps fast modes, which coarser sampling misses).
    EXPECT_NEAR((e0 - previous) / dissipated, 1, 0.01);
    EXPECT_LT(previous, 0.9 * e0);  // it does dissipate
}

TEST(FlexibleBeam, ClearErrors) {
    // A spatial beam without torsional inertia.
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    FlexibleBeamSubsystem beams(system);
    BeamSection noTwistInertia = section(1);
    noTwistInertia.rotaryInertia2 = noTwistInertia.rotaryInertia3 = 0;
    const ReducedBeam spatial(kLength, noTwistInertia, ReductionOptions::paper());
    try {
        FlexibleBeam(beams, matter.updGround(), Transform(), spatial);
        ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("rotaryInertia"), std::string::npos) << e.what();
    }
    // A frame body of another system.
    MultibodySystem other;
    SimbodyMatterSubsystem otherMatter(other);
    const ReducedBeam good(kLength, section(1), ReductionOptions::paper());
    try {
        FlexibleBeam(beams, otherMatter.updGround(), Transform(), good);
        ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("another MultibodySystem"), std::string::npos)
            << e.what();
    }
    FlexibleBeamOptions badShare;
    badShare.bodyMassFraction = 0;
    EXPECT_THROW(FlexibleBeam(beams, matter.updGround(), Transform(), good, badShare),
                 std::invalid_argument);
}

}  // namespace
}  // namespace flexbeam
