// A FlexibleBeam reduced with ReductionBasis::CantileverModes (docs/theory.md §12,
// docs/simbody.md §3.6): its coordinates are its modes alone, all Z state, so it has no tip
// body and its interface is its frame body's acceleration. The element's equations are
// Lagrange's as before, so an undamped beam conserves its energy with the coupling residual at
// round-off; it is the last beam of a series; at rest its linearization has the model's
// frequencies; its static equilibrium is the free-tip beam's where the subspaces agree (planar,
// inextensible); and asking for its tip body says why there is none.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <string>

#include "SimbodyTestSupport.h"
#include "flexbeam/FlexibleBeamSeries.h"
#include "flexbeam/Linearization.h"
#include "flexbeam/StaticEquilibrium.h"

namespace flexbeam {
namespace {

using namespace SimTK;

ReductionOptions cantilever(BeamVariant variant, AxialModel axial, int modes = 4) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 6, o.normalModes = modes, o.variant = variant, o.axial = axial;
    o.basis = ReductionBasis::CantileverModes;
    return o;
}

TEST(CantileverBeam, UndampedPendulumConservesEnergy) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar})
        for (AxialModel axial : {AxialModel::Inextensible, AxialModel::Dynamic}) {
            test::FlexiblePendulum p(test::softSection(1), cantilever(variant, axial));
            ASSERT_FALSE(p.beam->hasTipBody());
            test::expectPendulumConservesEnergy(p);
        }
}

/** With the field beyond second order (ReductionOptions::fieldOrder, docs/theory.md §14) the
element's equations are still Lagrange's, of that field: the pendulum's energy is conserved
(to 1e-7 over 1 s) and the coupling residual stays at round-off, while the beam deforms. */
TEST(CantileverBeam, HigherOrderFieldConservesEnergy) {
    for (int order : {3, 5}) {
        ReductionOptions o = cantilever(BeamVariant::Planar, AxialModel::Inextensible, 3);
        o.fieldOrder = order;
        test::FlexiblePendulum p(test::softSection(1), o);
        test::expectPendulumConservesEnergy(p);
    }
}

TEST(CantileverBeam, HasNoTipBodyAndSaysSo) {
    test::FlexiblePendulum modal(test::softSection(1),
                                 cantilever(BeamVariant::Spatial, AxialModel::Inextensible));
    ReductionOptions freeTip = cantilever(BeamVariant::Spatial, AxialModel::Inextensible, 2);
    freeTip.basis = ReductionBasis::FreeTipModes;
    test::FlexiblePendulum tipped(test::softSection(1), freeTip);
    // One body fewer (Ground, the frame body), and its state is the pin's and the modes'.
    EXPECT_EQ(modal.matter.getNumBodies(), tipped.matter.getNumBodies() - 1);
    EXPECT_EQ(modal.state.getNY(), 2 + 2 * 4);
    try {
        modal.beam->getTipBody();
        ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("CantileverModes"), std::string::npos) << e.what();
    }
    // Its tip is the deformed tip section, read from the modes.
    State& s = modal.state;
    const Eigen::VectorXd q = (Eigen::VectorXd(4) << 0.01, -0.02, 0.005, 0.003).finished();
    modal.beam->setElasticState(s, q, Eigen::VectorXd::Zero(4));
    modal.system.realize(s, Stage::Position);
    const SectionPose tip = modal.model.calcSectionPose(modal.model.getLength(), q);
    const Vec3 p = modal.beam->calcTipTransformInBeamFrame(s).p();
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], tip.position(i), 1e-15) << i;
    EXPECT_NEAR((modal.beam->calcElasticCoordinates(s) - q).norm(), 0, 0.0);
}

TEST(CantileverBeam, SectionVelocityIsTheRateOfItsPosition) {
    test::FlexiblePendulum p(test::softSection(1),
                             cantilever(BeamVariant::Spatial, AxialModel::Inextensible));
    const Eigen::VectorXd q = (Eigen::VectorXd(4) << 0.01, -0.02, 0.005, 0.003).finished();
    const Eigen::VectorXd qdot = (Eigen::VectorXd(4) << 0.3, 0.1, -0.2, 0.4).finished();
    p.beam->setElasticState(p.state, q, qdot);
    // Along the state's own motion to first order: q + h qdot, the pin's angle + h u.
    const double h = 1e-6, x = 0.7;
    const auto positionAt = [&](double dt) {
        State s = p.state;
        p.beam->setElasticState(s, q + dt * qdot, qdot);
        p.beam->getFrameBody().setOneQ(s, 0, p.beam->getFrameBody().getOneQ(p.state, 0) +
                                                 dt * p.beam->getFrameBody().getOneU(p.state, 0));
        p.system.realize(s, Stage::Position);
        return p.beam->calcSectionTransformInGround(s, x).p();
    };
    p.system.realize(p.state, Stage::Velocity);
    const Vec3 v = p.beam->calcSectionVelocityInGround(p.state, x);
    const Vec3 difference = (positionAt(h) - positionAt(-h)) / (2 * h);
    EXPECT_LT((v - difference).norm(), 1e-7 * v.norm()) << v << " vs " << difference;
}

TEST(CantileverBeam, SeriesEndingInItConservesEnergy) {
    // Two spatial beams on a swinging pin, the second in cantilever modes clamped to the first's
    // tip body: the coupling through that body is exact (residual at round-off), and the
    // undamped system keeps its energy.
    test::BeamTestSystem t;
    Force::Gravity(t.forces, t.matter, -YAxis, 9.81);
    const FlexibleBeamSeries series(
        t.beams, BeamDefinition::uniform(1.0, test::softSection(1)), 2,
        cantilever(BeamVariant::Spatial, AxialModel::Inextensible, 3), [&](const Body& body) {
            return MobilizedBody::Pin(t.matter.Ground(), Transform(Rotation(0.3, XAxis)), body,
                                      Transform());
        });
    State state = t.system.realizeTopology();
    series.getBeam(0).getFrameBody().setOneQ(state, 0, 0.4);
    series.getBeam(0).getFrameBody().setOneU(state, 0, -1.0);
    RungeKuttaMersonIntegrator integrator(t.system);
    integrator.setAccuracy(1e-10);
    integrator.initialize(state);
    t.system.realize(integrator.getState(), Stage::Dynamics);
    const double e0 = t.beams.calcEnergy(integrator.getState());
    for (double time = 0.1; time <= 0.5 + 1e-12; time += 0.1) {
        test::advanceTo(integrator, time);
        const State& s = integrator.getState();
        t.system.realize(s, Stage::Acceleration);
        EXPECT_LT(t.beams.getCouplingResidual(s), 1e-8) << "t=" << time;
        EXPECT_NEAR(t.beams.calcEnergy(s) / e0, 1, 1e-7) << "t=" << time;
    }
    EXPECT_GT(series.getBeam(1).calcStrainEnergy(integrator.getState()), 1e-5);  // it deforms
}

TEST(CantileverBeam, SeriesEndsInIt) {
    test::BeamTestSystem t;
    MobilizedBody::Pin hub(t.matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(1, Vec3(0), Inertia(1))), Transform());
    const FlexibleBeamSeries series(
        t.beams, hub, Transform(), BeamDefinition::uniform(1.0, test::softSection(1)), 3,
        cantilever(BeamVariant::Planar, AxialModel::Inextensible, 2));
    ASSERT_EQ(series.size(), 3);
    EXPECT_EQ(series.getBeam(0).getModel().getOptions().basis, ReductionBasis::CraigBampton);
    EXPECT_EQ(series.getBeam(1).getModel().getOptions().basis, ReductionBasis::CraigBampton);
    EXPECT_EQ(series.getBeam(2).getModel().getOptions().basis, ReductionBasis::CantileverModes);
    EXPECT_FALSE(series.getBeam(2).hasTipBody());
    EXPECT_THROW(series.getTipBody(), std::invalid_argument);
    State s = t.system.realizeTopology();
    t.system.realize(s, Stage::Position);
    const Vec3 tip = series.calcTipTransformInRootFrame(s).p();
    EXPECT_NEAR((tip - Vec3(1, 0, 0)).norm(), 0, 1e-14);  // undeformed
    // A field beyond second order is for one beam: the inner beams' tip maps are quadratic.
    ReductionOptions higher = cantilever(BeamVariant::Planar, AxialModel::Inextensible, 2);
    higher.fieldOrder = 4;
    try {
        FlexibleBeamSeries(t.beams, hub, Transform(),
                           BeamDefinition::uniform(1.0, test::softSection(1)), 2, higher);
        ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("fieldOrder"), std::string::npos) << e.what();
    }
    const FlexibleBeamSeries one(t.beams, hub, Transform(),
                                 BeamDefinition::uniform(1.0, test::softSection(1)), 1, higher);
    EXPECT_EQ(one.getBeam(0).getModel().getOptions().fieldOrder, 4);
}

TEST(CantileverBeam, ClampedAtRestHasTheModelsFrequencies) {
    for (AxialModel axial : {AxialModel::Inextensible, AxialModel::Dynamic}) {
        test::BeamTestSystem t;
        const ReducedBeam model(1.0, test::softSection(1),
                                cantilever(BeamVariant::Spatial, axial, 5));
        const FlexibleBeam beam(t.beams, t.matter.updGround(), Transform(), model);
        const State state = t.system.realizeTopology();
        const SystemLinearization linear(t.beams, state);
        EXPECT_EQ(linear.getNumStates(), 2 * 5);  // the modes and their rates, nothing else
        const std::vector<SystemMode> modes = linear.getVibrationModes();
        ASSERT_EQ(int(modes.size()), 5);
        for (int i = 0; i < 5; ++i)
            EXPECT_NEAR(modes[i].frequency / model.getNormalModeFrequencies()(i), 1, 1e-7) << i;
    }
}

TEST(CantileverBeam, StaticSagIsTheFreeTipBeamsWhereTheirSubspacesAgree) {
    // Planar and inextensible, 2 + k cantilever modes span the free-tip subspace of k normal
    // modes (theory §12.2): the same beam, so the same equilibrium under gravity, nonlinear
    // terms included.
    const auto sag = [](const ReductionOptions& o) {
        test::BeamTestSystem t;
        Force::Gravity(t.forces, t.matter, -YAxis, 9.81);
        const FlexibleBeam beam(t.beams, t.matter.updGround(), Transform(),
                                ReducedBeam(1.0, test::softSection(0.05), o));
        State s = t.system.realizeTopology();
        const StaticEquilibriumResult r = solveStaticEquilibrium(t.beams, s, {});
        EXPECT_TRUE(r.converged) << r.residual;
        t.system.realize(s, Stage::Position);
        return beam.calcTipTransformInBeamFrame(s).p();
    };
    ReductionOptions freeTip = cantilever(BeamVariant::Planar, AxialModel::Inextensible, 1);
    freeTip.basis = ReductionBasis::FreeTipModes;
    const Vec3 a = sag(freeTip), b = sag(cantilever(BeamVariant::Planar, AxialModel::Inextensible, 3));
    EXPECT_LT(a[1], -0.05);  // a large sag: the second-order terms matter
    EXPECT_NEAR(b[1] / a[1], 1, 1e-7);
    EXPECT_NEAR((1 - b[0]) / (1 - a[0]), 1, 1e-6);  // the foreshortening (L = 1)
}

}  // namespace
}  // namespace flexbeam
