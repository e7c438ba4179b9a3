// The exact gradient of the statics energy (internal::StaticsProblem, docs/simbody.md §5)
// against central differences of the energy itself, and the Hessian Newton's method takes (a
// central difference of that gradient) against the one before it (a difference of differences).
// The systems are chosen so that every term of the gradient is exercised away from equilibrium:
//  - a spatial beam clamped, rotated, to a hub on a Gimbal (N != I, so the N^-T of the
//    generalized forces matters), its own weight, a uniform load along it, a rigid pendulum on
//    a Pin at its tip with a dead force and a moment on the Pin's coordinate;
//  - two planar inextensible beams in series under gravity and a tip force: the dependent axial
//    mobilities enter through their constraints;
//  - one spatial inextensible beam from Ground with a tip force along and across its axis.
// An element that does not state its static forces (the test slider) is differenced instead;
// statics on it finds the analytic spring equilibrium.

#include <gtest/gtest.h>
#include <Simbody.h>

#include <memory>

#include "SliderElement.h"
#include "StaticsProblem.h"
#include "SubsystemAccess.h"
#include "SimbodyTestSupport.h"
#include "TestBeams.h"
#include "flexbeam/FlexibleBeamSeries.h"
#include "flexbeam/StaticEquilibrium.h"

namespace flexbeam {
namespace {

using namespace SimTK;

struct Problem {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    Force::Gravity gravity{forces, matter, Vec3(0.3, -9.81, 0.5)};
    std::unique_ptr<FlexibleBeamSubsystem> beams;
    std::vector<DeadForce> deadForces;
    std::vector<CoordinateMoment> moments;
    State state;
    Problem() { beams = std::make_unique<FlexibleBeamSubsystem>(system); }
};

ReductionOptions options(BeamVariant variant, AxialModel axial) {
    ReductionOptions o = test::paperOptions(6, 2, variant);
    o.axial = axial;
    return o;
}

/** x moved off its initial (undeformed) value so that no generalized force vanishes. */
Eigen::VectorXd perturbed(internal::StaticsProblem& problem, unsigned seed) {
    Eigen::VectorXd x = problem.get();
    return x + test::randomVector(int(x.size()), 0.02, seed);
}

void expectGradientMatchesEnergy(Problem& p, const char* name) {
    p.state = p.system.realizeTopology();
    p.system.realizeModel(p.state);
    internal::StaticsProblem problem(*p.beams, p.state, p.deadForces, p.moments);
    for (unsigned seed : {3u, 17u}) {
        const Eigen::VectorXd x = perturbed(problem, seed);
        const Eigen::VectorXd exact = problem.gradient(x);
        const Eigen::VectorXd differenced = problem.differenceGradient(x, 1e-6);
        ASSERT_TRUE(exact.allFinite()) << name;
        const double scale = exact.lpNorm<Eigen::Infinity>();
        ASSERT_GT(scale, 1e-3) << name << ": the configuration should be far from equilibrium";
        for (int i = 0; i < x.size(); ++i)
            EXPECT_NEAR(exact(i), differenced(i), 1e-6 * scale) << name << " seed " << seed
                                                                << " coordinate " << i;

        // The Hessian Newton's method takes (difference of the exact gradient, step 1e-5)
        // against the one it replaced (difference of differences, steps 1e-4 and 1e-6).
        const Eigen::MatrixXd H = problem.hessian(x, 1e-5);
        Eigen::MatrixXd reference(x.size(), x.size());
        for (int i = 0; i < x.size(); ++i) {
            Eigen::VectorXd a = x, b = x;
            a(i) += 1e-4, b(i) -= 1e-4;
            reference.col(i) =
                (problem.differenceGradient(a, 1e-6) - problem.differenceGradient(b, 1e-6)) / 2e-4;
        }
        reference = 0.5 * (reference + reference.transpose()).eval();
        const double hessianScale = reference.lpNorm<Eigen::Infinity>();
        EXPECT_LT((H - reference).lpNorm<Eigen::Infinity>(), 1e-4 * hessianScale)
            << name << " seed " << seed;
    }
}

TEST(StaticsGradient, SpatialBeamOnGimbalHubWithPendulumAndLoads) {
    Problem p;
    // Inertias about the body origin: the central one plus the shift to the mass centre.
    const Vec3 hubCentre(0.05, 0, 0), bobCentre(0, -0.2, 0);
    Body::Rigid hubBody(
        MassProperties(2.0, hubCentre, Inertia(hubCentre, 2.0) + Inertia(0.3, 0.2, 0.25)));
    MobilizedBody::Gimbal hub(p.matter.Ground(), Transform(Vec3(0, 0.5, 0)), hubBody, Transform());
    const ReducedBeam model(1.2, test::softSection(1), options(BeamVariant::Spatial, AxialModel::Dynamic));
    FlexibleBeam beam(*p.beams, hub, Transform(Rotation(0.4, XAxis) * Rotation(-0.3, ZAxis),
                                               Vec3(0.1, 0, 0.02)),
                      model);
    beam.setUniformLoad(Vec3(0.2, -0.5, 0.3));
    Body::Rigid bobBody(
        MassProperties(0.7, bobCentre, Inertia(bobCentre, 0.7) + Inertia(0.01, 0.004, 0.01)));
    MobilizedBody::Pin bob(beam.updTipBody(), Transform(Vec3(0.05, 0, 0)), bobBody, Transform());
    p.deadForces.push_back({bob, Vec3(0.01, -0.3, 0.02), Vec3(1.5, -0.4, 2.0)});
    p.moments.push_back({bob, 0, 0.35});
    p.moments.push_back({hub, 1, -0.2});
    expectGradientMatchesEnergy(p, "spatial beam on a Gimbal hub");
}

TEST(StaticsGradient, PlanarInextensibleSeriesUnderGravityAndTipForce) {
    Problem p;
    FlexibleBeamSeries series(*p.beams, p.matter.updGround(), Transform(Vec3(0, 1, 0)),
                              BeamDefinition::uniform(1.0, test::softSection(1)), 2,
                              options(BeamVariant::Planar, AxialModel::Inextensible));
    p.deadForces.push_back({series.getBeam(1).getTipBody(), Vec3(0), Vec3(-0.8, -2.5, 0)});
    expectGradientMatchesEnergy(p, "planar inextensible series");
}

TEST(StaticsGradient, SpatialInextensibleBeamWithTipForce) {
    Problem p;
    const ReducedBeam model(1.0, test::softSection(1),
                            options(BeamVariant::Spatial, AxialModel::Inextensible));
    FlexibleBeam beam(*p.beams, p.matter.updGround(), Transform(Rotation(0.2, YAxis)), model);
    p.deadForces.push_back({beam.getTipBody(), Vec3(0, 0.01, 0), Vec3(3.0, 1.2, -2.0)});
    expectGradientMatchesEnergy(p, "spatial inextensible beam");
}

TEST(StaticsGradient, ElementWithoutStaticForcesIsDifferenced) {
    // A point mass m on a spring k sliding along d in a body on a Pin: at equilibrium the pin
    // hangs (its weight and the mass's below the axis) and k s = m g . d_G.
    Problem p;
    const double m = 0.4, k = 30;
    Body::Rigid linkBody(MassProperties(1.0, Vec3(0, -0.5, 0), Inertia(Vec3(0, -0.5, 0), 1.0) +
                                                                Inertia(0.02, 0.01, 0.02)));
    MobilizedBody::Pin link(p.matter.Ground(), Transform(), linkBody, Transform());
    internal::SubsystemAccess::updGuts(*p.beams).adoptElement(std::make_shared<test::SliderElement>(
        link, Vec3(0, -0.5, 0), UnitVec3(0, -1, 0), m, k, 0.0, 0.0, 0.0));
    p.state = p.system.realizeTopology();
    p.system.realizeModel(p.state);
    link.setOneQ(p.state, 0, 0.3);
    const StaticEquilibriumResult r = solveStaticEquilibrium(*p.beams, p.state, {});
    ASSERT_TRUE(r.converged) << r.residual;
    p.system.realize(p.state, Stage::Position);
    const UnitVec3 dG = link.getBodyRotation(p.state) * UnitVec3(0, -1, 0);
    const double s = p.state.getZ(p.beams->getMySubsystemIndex())[0];
    EXPECT_NEAR(s, m * ~p.gravity.getDefaultGravityVector() * dG / k, 1e-8);
    EXPECT_GT(s, 0.1);  // it does stretch
}

}  // namespace
}  // namespace flexbeam
