// Beams in series (substructuring, paper §3.2), through Simbody and the static equilibrium
// solver: under a small tip force the chain's tip deflection equals the single beam's and the
// analytic PL^3/3EI; under a large tip moment (roll-up: the exact solution is a circular arc
// of curvature M/EI) the chain converges to the exact tip position as beams are added.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "SimbodyTestSupport.h"
#include "flexbeam/FlexibleBeamSeries.h"
#include "flexbeam/StaticEquilibrium.h"

namespace flexbeam {
namespace {

using namespace SimTK;

const double kLength = 1.2;

BeamSection planarSection() {
    BeamSection s;
    s.axialStiffness = 4.0e6, s.torsionalStiffness = 1.0;
    s.bendingStiffness2 = 1.0, s.bendingStiffness3 = 50.0;
    s.massPerLength = 1.5;
    return s;
}

struct Cantilever : test::BeamTestSystem {
    Cantilever(int count, BeamVariant variant) {
        ReductionOptions o = ReductionOptions::paper();
        o.elements = 6, o.normalModes = 1, o.variant = variant;
        BeamSection s = planarSection();
        s.rotaryInertia2 = s.rotaryInertia3 = 1e-4;  // the spatial beam needs twist inertia
        series.reset(new FlexibleBeamSeries(beams, matter.updGround(), Transform(),
                                            BeamDefinition::uniform(kLength, s), count, o));
        state = system.realizeTopology();
        system.realizeModel(state);
    }
    /** Tip centroid in Ground (= the root frame). */
    Vec3 tip() {
        system.realize(state, Stage::Position);
        return series->getTipBody().getBodyOriginLocation(state);
    }
    std::unique_ptr<FlexibleBeamSeries> series;
    State state;
};

TEST(BeamSeries, SmallTipForceGivesTheLinearCantileverDeflection) {
    const double EI = planarSection().bendingStiffness3;
    const double P = 1e-4 * 3 * EI / (kLength * kLength * kLength);  // deflection 1e-4 L
    const double analytic = P * std::pow(kLength, 3) / (3 * EI);
    for (BeamVariant variant : {BeamVariant::Planar, BeamVariant::Spatial})
        for (int count : {1, 2, 3}) {
            Cantilever c(count, variant);
            const StaticEquilibriumResult r = solveStaticEquilibrium(
                c.beams, c.state, {{c.series->getTipBody(), Vec3(0), Vec3(0, P, 0)}});
            ASSERT_TRUE(r.converged) << r.residual;
            EXPECT_NEAR(c.tip()[1] / analytic, 1, 1e-6) << count << " beams";
            // The first beam pushes its frame (Ground) with the load and its moment PL.
            const SpatialVec root = c.series->getBeam(0).calcRootSectionLoadsInGround(c.state);
            EXPECT_NEAR(root[1][1] / P, 1, 1e-6);
            EXPECT_NEAR(root[0][2] / (P * kLength), 1, 1e-6);
            // Along the span: the moment P (L - x) and the shear P of statics, at stations
            // inside each beam of the series (x measured along that beam).
            for (int b = 0; b < count; ++b) {
                const FlexibleBeam& beam = c.series->getBeam(b);
                const double length = beam.getModel().getLength();
                for (double fraction : {0.25, 0.6}) {
                    const double x = fraction * length, fromRoot = b * length + x;
                    const SpatialVec inGround = beam.calcSectionLoadsInGround(c.state, x);
                    EXPECT_NEAR(inGround[0][2] / (P * (kLength - fromRoot)), 1, 1e-5)
                        << count << " beams, beam " << b << ", x " << x;
                    EXPECT_NEAR(inGround[1][1] / P, 1, 1e-5) << count << " beams, beam " << b;
                    const SpatialVec inSection = beam.calcSectionLoads(c.state, x);
                    EXPECT_NEAR(inSection[0][2], inGround[0][2], 1e-9 * P * kLength);
                }
            }
        }
}

TEST(BeamSeries, RollUpConvergesToTheCircularArc) {
    const double EI = planarSection().bendingStiffness3;
    const double kappa = 3.14159265358979323846 / 2 / kLength;  // a quarter circle
    const Vec3 exact(std::sin(kappa * kLength) / kappa, (1 - std::cos(kappa * kLength)) / kappa, 0);
    double previous = 0;
    for (int count : {2, 4, 8}) {
        Cantilever c(count, BeamVariant::Planar);
        std::vector<CoordinateMoment> moments;  // a tip moment works through every beam's angle
        for (int i = 0; i < count; ++i)
            moments.push_back({c.series->getBeam(i).getTipBody(), 0, kappa * EI});
        // Finite-difference gradients of an energy ~ M theta carry round-off ~1e-16 M / 1e-6:
        // ask for generalized forces below 1e-8 of the moment.
        StaticEquilibriumOptions options;
        options.forceTolerance = 1e-8 * kappa * EI;
        const StaticEquilibriumResult r =
            solveStaticEquilibrium(c.beams, c.state, {}, moments, options);
        ASSERT_TRUE(r.converged) << r.residual;
        const double error = (c.tip() - exact).norm() / kLength;
        // Each beam turns by pi/(2 count): beyond the validity range for 2 beams, within it for 8.
        EXPECT_EQ(c.series->getBeam(0).isWithinValidityRange(c.state), count >= 8) << count;
        if (previous > 0) {
            EXPECT_LT(error, 0.5 * previous) << count << " beams";
        }
        previous = error;
    }
    EXPECT_LT(previous, 1e-3);
}

TEST(BeamSeries, DecorationsDrawTheDeformedAxis) {
    Cantilever c(2, BeamVariant::Planar);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(c.series->getBeam(1).getModel().getNumCoordinates());
    q(1) = 0.05;
    c.series->getBeam(1).setElasticState(c.state, q, 0 * q);
    c.system.realize(c.state, Stage::Position);
    Array_<DecorativeGeometry> geometry;
    c.system.calcDecorativeGeometryAndAppend(c.state, Stage::Position, geometry);
    ASSERT_GE(geometry.size(), 2u);
    // The last segment of the last beam ends at its tip body.
    ASSERT_TRUE(DecorativeLine::isInstanceOf(geometry.back()));
    const DecorativeLine& last = DecorativeLine::downcast(geometry.back());
    EXPECT_LT((last.getPoint2() - c.series->getTipBody().getBodyOriginLocation(c.state)).norm(),
              1e-12);
}

TEST(BeamSeries, WarnsOnceWhenLeavingTheValidityRange) {
    Cantilever c(1, BeamVariant::Planar);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(c.series->getBeam(0).getModel().getNumCoordinates());
    q(2) = 0.5;  // tip rotation 0.5 rad
    c.series->getBeam(0).setElasticState(c.state, q, 0 * q);
    testing::internal::CaptureStderr();
    c.system.realize(c.state, Stage::Dynamics);  // trial states (Acceleration or lower): silent
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    testing::internal::CaptureStderr();
    c.system.realize(c.state, Stage::Report);
    c.state.updTime() = 0.1;  // realize again: no second warning
    c.system.realize(c.state, Stage::Report);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("more beams in series"), std::string::npos) << err;
    EXPECT_EQ(err.find("FlexBeam warning"), err.rfind("FlexBeam warning"));
    EXPECT_FALSE(c.series->getBeam(0).isWithinValidityRange(c.state));
}

TEST(BeamSeries, TipPoseAndTwistInTheRootFrame) {
    // The accessors read the tip bodies. A tip body's orientation is the model's exp(vartheta(L))
    // to third order (docs/theory.md §4.4): halving the deformation divides the difference by 8.
    // The series' tip orientation is the product of its beams' (beam 1's frame is beam 0's tip
    // body frame), and its twist adds the beams' twists.
    double difference[2];
    for (int halving = 0; halving < 2; ++halving) {
        Cantilever c(2, BeamVariant::Spatial);
        const double scale = halving ? 0.5 : 1.0;
        Rotation R_total(0.0, XAxis);  // the identity
        for (int i = 0; i < 2; ++i) {
            const FlexibleBeam& beam = c.series->getBeam(i);
            Eigen::VectorXd q = Eigen::VectorXd::Zero(beam.getModel().getNumCoordinates());
            q(3) = 0.05 * (i + 1), q(4) = 0.02, q(5) = -0.03 * i, q(1) = 0.01;  // twist, bending
            beam.setElasticState(c.state, scale * q, 0 * q);
        }
        c.system.realize(c.state, Stage::Position);
        difference[halving] = 0;
        for (int i = 0; i < 2; ++i) {
            const FlexibleBeam& beam = c.series->getBeam(i);
            const Eigen::VectorXd pose =
                beam.getModel().calcTipPose(beam.calcElasticCoordinates(c.state));
            const Vec3 model(pose(3), pose(4), pose(5));
            difference[halving] =
                std::max(difference[halving], (beam.calcTipRotationVector(c.state) - model).norm());
            EXPECT_NEAR(beam.calcTipTwist(c.state), beam.calcTipRotationVector(c.state)[0], 0);
            R_total = R_total * beam.calcTipTransformInBeamFrame(c.state).R();
        }
        const Vec4 angleAxis = R_total.convertRotationToAngleAxis();
        const Vec3 composed = angleAxis[0] * Vec3(angleAxis[1], angleAxis[2], angleAxis[3]);
        EXPECT_LT((c.series->calcTipRotationVectorInRootFrame(c.state) - composed).norm(), 1e-12);
        EXPECT_NEAR(c.series->calcTipTwist(c.state), composed[0], 1e-15);
        EXPECT_NEAR(c.series->calcTipTwist(c.state), scale * 0.15, scale * 0.01);  // 0.05 + 0.10
        // The last tip body in the first beam's frame (clamped to Ground here).
        EXPECT_LT((c.series->calcTipTransformInRootFrame(c.state).p() -
                   c.series->getTipBody().getBodyOriginLocation(c.state)).norm(), 1e-14);
    }
    EXPECT_GT(difference[0], 1e-7);  // not identical: the mobilizer's angles are second order
    EXPECT_NEAR(difference[0] / difference[1], 8, 1);
}

}  // namespace
}  // namespace flexbeam
