// Distributed loads on the beam axis: a small uniform load gives the cantilever's wL^4/8EI
// (to the accuracy of the modes kept: the Craig-Bampton basis is exact for tip loads only, so
// the error must fall as modes are added), and the general f(x, t) path agrees with the exact
// uniform-load invariant when given a constant.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "SimbodyTestSupport.h"
#include "TestBeams.h"
#include "flexbeam/FlexibleBeam.h"
#include "flexbeam/StaticEquilibrium.h"

namespace flexbeam {
namespace {

using namespace SimTK;

const double kLength = 1.2, kEI = 50.0;

struct LoadedCantilever : test::BeamTestSystem {
    explicit LoadedCantilever(int modes) {
        BeamSection s;
        s.axialStiffness = 4.0e6, s.torsionalStiffness = 1.0;
        s.bendingStiffness2 = 1.0, s.bendingStiffness3 = kEI;
        s.massPerLength = 1.5;
        ReductionOptions o = ReductionOptions::paper();
        o.elements = 12, o.normalModes = modes, o.variant = BeamVariant::Planar;
        beam.reset(new FlexibleBeam(beams, matter.updGround(), Transform(),
                                    ReducedBeam(kLength, s, o)));
    }
    std::unique_ptr<FlexibleBeam> beam;
};

TEST(DistributedLoad, UniformLoadGivesTheCantileverDeflection) {
    // Tip: exact with the constraint modes alone (Maxwell-Betti: the static tip modes are the
    // tip's influence functions). Midspan, 17 w L^4 / 384 EI: converges as modes are added;
    // what the constraint modes miss is a clamped-clamped beam under the symmetric load, so
    // only the symmetric fixed-interface modes (1st, 3rd, ...) improve it.
    const double w = 1e-4 * 8 * kEI / std::pow(kLength, 4);  // tip deflection 1e-4 L
    const double tipExact = w * std::pow(kLength, 4) / (8 * kEI);
    const double midExact = 17 * w * std::pow(kLength, 4) / (384 * kEI);
    double previous = 1;
    for (int modes : {0, 1, 3}) {
        LoadedCantilever c(modes);
        c.beam->setUniformLoad(Vec3(0, w, 0));
        State state = c.system.realizeTopology();
        c.system.realizeModel(state);
        const StaticEquilibriumResult r = solveStaticEquilibrium(c.beams, state, {});
        ASSERT_TRUE(r.converged) << r.residual;
        c.system.realize(state, Stage::Position);
        const double tip = c.beam->getTipBody().getBodyOriginLocation(state)[1];
        EXPECT_NEAR(tip / tipExact, 1, 1e-6) << modes << " modes";
        const double mid = c.beam->calcSectionTransformInGround(state, kLength / 2).p()[1];
        const double error = std::abs(mid / midExact - 1);
        EXPECT_LT(error, previous) << modes << " modes";
        previous = error;
    }
    EXPECT_LT(previous, 1e-4);
}

TEST(DistributedLoad, GeneralLoadPathAgreesWithTheUniformInvariant) {
    LoadedCantilever uniform(2), general(2);
    const Vec3 w(0.5, 3.0, 0);
    uniform.beam->setUniformLoad(w);
    general.beam->setDistributedLoad([&](double, double) { return w; });
    State a = uniform.system.realizeTopology(), b = general.system.realizeTopology();
    RungeKuttaMersonIntegrator ia(uniform.system), ib(general.system);
    for (Integrator* i : {&ia, &ib}) i->setAccuracy(1e-10);
    ia.initialize(a), ib.initialize(b);
    while (ia.getTime() < 0.2) ia.stepTo(0.2);
    while (ib.getTime() < 0.2) ib.stepTo(0.2);
    const Vector qa = uniform.beam->getTipBody().getQAsVector(ia.getState());
    const Vector qb = general.beam->getTipBody().getQAsVector(ib.getState());
    EXPECT_GT(std::abs(qa[2]), 1e-4);  // it moved
    for (int i = 0; i < qa.size(); ++i) EXPECT_NEAR(qa[i], qb[i], 1e-9);
    // The beam is clamped to Ground here, so the frame's share of the load (its resultant and
    // moment) never acts: compare the generalized forces themselves, all of them, at a
    // deformed configuration.
    const ReducedBeam& model = uniform.beam->getModel();
    const Eigen::Vector3d load(0.5, 3.0, -0.7);
    const Eigen::VectorXd q = test::randomVector(model.getNumCoordinates(), 0.05, 9);
    const Eigen::VectorXd invariant = model.calcUniformLoadForces(q, load);
    const Eigen::VectorXd sampled = model.calcDistributedLoadForces(q, [&](double) { return load; });
    EXPECT_LT((invariant - sampled).lpNorm<Eigen::Infinity>(), 1e-12 * sampled.lpNorm<Eigen::Infinity>());
    EXPECT_LT((invariant.segment<3>(3) - kLength * load).norm(), 1e-12);  // the resultant, L f
}

}  // namespace
}  // namespace flexbeam
