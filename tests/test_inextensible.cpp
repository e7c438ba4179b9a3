// The inextensible axis (AxialModel::Inextensible, docs/theory.md §9): the paper's model on the
// subspace ubar = 0, held by a constraint that the pre-solve solves with Simbody's accelerations.
//  - no normal mode has axial content (a soft-axial beam's Dynamic reduction does have some);
//  - undamped, the constrained model conserves its energy and keeps ubar_b at zero;
//  - it is the limit of the Dynamic model as EA grows: the difference falls as 1/EA;
//  - statics: an axial tip load does not stretch it, a transverse one bends it as the
//    cantilever formula says, alone and with two beams in series;
//  - states set by hand are made consistent by projectConstraints, and setElasticState refuses
//    an axial coordinate; statics refuses loads on foreign bodies and missing coordinates.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "TestBeams.h"
#include "SimbodyTestSupport.h"
#include "flexbeam/FlexibleBeamSeries.h"
#include "flexbeam/StaticEquilibrium.h"

namespace flexbeam {
namespace {

using namespace SimTK;
using test::advanceTo;

const double kLength = 1.0;

ReductionOptions options(BeamVariant variant, AxialModel axial, int modes = 2) {
    ReductionOptions o = test::paperOptions(6, modes, variant);
    o.axial = axial;
    return o;
}

TEST(Inextensible, NormalModesHaveNoAxialContent) {
    // Axial stiffness low enough that the Dynamic reduction's lowest modes include an axial one.
    BeamSection s = test::softSection(1);
    s.axialStiffness = 20;
    const auto axialForce = [&](const ReducedBeam& beam, int mode) {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(beam.getNumCoordinates());
        q(beam.getNumBoundaryCoordinates() + mode) = 1;
        double largest = 0;
        for (double x : {0.1, 0.45, 0.8}) largest = std::max(largest, std::abs(beam.calcSectionLoads(x, q)(3)));
        return largest;
    };
    const ReducedBeam dynamic(kLength, s, options(BeamVariant::Spatial, AxialModel::Dynamic, 4));
    const ReducedBeam inextensible(kLength, s,
                                   options(BeamVariant::Spatial, AxialModel::Inextensible, 4));
    double dynamicAxial = 0;
    for (int i = 0; i < 4; ++i) {
        dynamicAxial = std::max(dynamicAxial, axialForce(dynamic, i));
        EXPECT_EQ(axialForce(inextensible, i), 0) << "mode " << i;
    }
    EXPECT_GT(dynamicAxial, 1) << "the soft beam's Dynamic modes should include an axial one";
}

using Pendulum = test::FlexiblePendulum;

TEST(Inextensible, UndampedPendulumConservesEnergyAndStaysInextensible) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        Pendulum p(test::softSection(1), options(variant, AxialModel::Inextensible));
        RungeKuttaMersonIntegrator integrator(p.system);
        integrator.setAccuracy(1e-10);
        integrator.initialize(p.state);
        p.system.realize(integrator.getState(), Stage::Dynamics);
        const double e0 = p.beams.calcEnergy(integrator.getState());
        double largestStretch = 0;
        for (double t = 0.1; t <= 1.0 + 1e-12; t += 0.1) {
            advanceTo(integrator, t);
            const State& s = integrator.getState();
            p.system.realize(s, Stage::Acceleration);
            largestStretch = std::max(largestStretch, std::abs(p.beam->calcElasticCoordinates(s)(0)));
            EXPECT_LT(p.beams.getCouplingResidual(s), 1e-8) << "t=" << t;
            EXPECT_NEAR(p.beams.calcEnergy(s) / e0, 1, 1e-7) << "t=" << t;
        }
        const State& s = integrator.getState();
        EXPECT_GT(p.beam->calcStrainEnergy(s), 1e-4);  // it does deform
        // The tip does move along the axis: by the foreshortening of the deflection.
        EXPECT_LT(p.beam->calcTipTransformInBeamFrame(s).p()[0] - kLength, -1e-5);
        EXPECT_LT(largestStretch, 1e-9 * kLength);
    }
}

double swingAngleAt(const BeamSection& section, AxialModel axial, double t) {
    Pendulum p(section, options(BeamVariant::Spatial, axial));
    RungeKuttaMersonIntegrator integrator(p.system);
    integrator.setAccuracy(1e-10);
    integrator.initialize(p.state);
    advanceTo(integrator, t);
    return p.beam->getFrameBody().getOneQ(integrator.getState(), 0);
}

TEST(Inextensible, IsTheStiffAxialLimitOfTheDynamicModel) {
    const double t = 0.4;
    const double inextensible = swingAngleAt(test::softSection(1), AxialModel::Inextensible, t);
    double previous = 0;
    for (double axialScale : {10.0, 100.0}) {
        BeamSection s = test::softSection(1);
        s.axialStiffness *= axialScale;
        const double error = std::abs(swingAngleAt(s, AxialModel::Dynamic, t) - inextensible);
        if (previous > 0) {
            EXPECT_NEAR(previous / error, 10, 2) << "difference must fall as 1/EA";
        }
        previous = error;
    }
    EXPECT_LT(previous, 1e-3);  // rad, of a swing of about 0.4 rad, at EA = 3e5 N
}

/** A cantilever clamped to Ground: `count` inextensible beams in series. */
struct Cantilever : test::BeamTestSystem {
    Cantilever(int count, AxialModel axial) {
        MobilizedBody ground = matter.updGround();
        series.reset(new FlexibleBeamSeries(beams, ground, Transform(),
                                            BeamDefinition::uniform(kLength, test::softSection(1)),
                                            count, options(BeamVariant::Spatial, axial)));
        state = system.realizeTopology();
    }
    Vec3 solveTipDisplacement(const Vec3& force) {
        const StaticEquilibriumResult r =
            solveStaticEquilibrium(beams, state, {{series->updTipBody(), Vec3(0), force}});
        EXPECT_TRUE(r.converged) << r.residual;
        return series->getTipBody().getBodyOriginLocation(state) - Vec3(kLength, 0, 0);
    }
    std::unique_ptr<FlexibleBeamSeries> series;
    State state;
};

TEST(Inextensible, AxialTipLoadDoesNotStretchIt) {
    Cantilever inextensible(1, AxialModel::Inextensible), dynamic(1, AxialModel::Dynamic);
    const double P = 30;
    EXPECT_NEAR(dynamic.solveTipDisplacement(Vec3(P, 0, 0))[0],
                P * kLength / test::softSection(1).axialStiffness, 1e-9);
    EXPECT_NEAR(inextensible.solveTipDisplacement(Vec3(P, 0, 0))[0], 0, 1e-12);
}

TEST(Inextensible, SmallTipForceBendsItAsTheCantileverFormulaSays) {
    const double P = 1e-3, EI = test::softSection(1).bendingStiffness3;
    const double expected = P * std::pow(kLength, 3) / (3 * EI);
    for (int count : {1, 2}) {
        Cantilever c(count, AxialModel::Inextensible);
        const Vec3 d = c.solveTipDisplacement(Vec3(0, P, 0));
        EXPECT_NEAR(d[1] / expected, 1, 1e-6) << count << " beam(s)";
        // Foreshortening of the deflected cantilever, -(6/5) d^2 / (2 L) to first order.
        EXPECT_NEAR(d[0] / (-0.6 * d[1] * d[1] / kLength), 1, 1e-3) << count << " beam(s)";
    }
}

TEST(Inextensible, ProjectConstraintsPlacesTheTipOnTheAxis) {
    Pendulum p(test::softSection(1), options(BeamVariant::Spatial, AxialModel::Inextensible));
    const MobilizedBody& tip = p.beam->getTipBody();
    tip.setOneQ(p.state, 1, 0.02);   // rotations (Bushing X-Y-Z angles) and a transverse
    tip.setOneQ(p.state, 5, -0.03);  // offset, with the axial mobility left at zero
    tip.setOneU(p.state, 4, 0.5);
    tip.setOneU(p.state, 3, 0.0);
    p.beams.projectConstraints(p.state);
    p.system.realize(p.state, Stage::Velocity);
    EXPECT_LT(std::abs(p.beam->calcElasticCoordinates(p.state)(0)), 1e-14);
    EXPECT_LT(std::abs(p.beam->calcElasticRates(p.state)(0)), 1e-13);
    EXPECT_LT(tip.getOneQ(p.state, 3), -1e-5);  // foreshortened
}

TEST(Inextensible, SetElasticStateRefusesAnAxialCoordinate) {
    Pendulum p(test::softSection(1), options(BeamVariant::Planar, AxialModel::Inextensible));
    const int n = p.model.getNumCoordinates();
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n), qdot = Eigen::VectorXd::Zero(n);
    q(1) = 0.01;
    EXPECT_NO_THROW(p.beam->setElasticState(p.state, q, qdot));
    q(0) = 1e-6;
    EXPECT_THROW(p.beam->setElasticState(p.state, q, qdot), std::invalid_argument);
}

TEST(StaticEquilibriumInput, ForeignBodiesAndBadCoordinatesAreRefused) {
    Cantilever c(1, AxialModel::Inextensible), other(1, AxialModel::Inextensible);
    // A load on a body of another system (same index) must not be applied to this one's.
    EXPECT_THROW(solveStaticEquilibrium(c.beams, c.state,
                                        {{other.series->updTipBody(), Vec3(0), Vec3(0, 1, 0)}}),
                 std::invalid_argument);
    // A moment on a coordinate the mobilizer does not have (the tip Bushing has 6).
    EXPECT_THROW(solveStaticEquilibrium(c.beams, c.state, {},
                                        {{c.series->updTipBody(), 6, 1.0}}),
                 std::invalid_argument);
    EXPECT_THROW(solveStaticEquilibrium(c.beams, c.state, {},
                                        {{c.series->updTipBody(), -1, 1.0}}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace flexbeam
