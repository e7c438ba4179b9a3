// Fuzz-style test of the Simbody element's public API (FlexibleBeam, FlexibleBeamSeries,
// FlexibleBeamSubsystem, solveStaticEquilibrium): adversarial numbers, wrong sizes, wrong
// stages and states or bodies of another system. Every call must throw a documented exception
// (std::invalid_argument or std::runtime_error from FlexBeam, or Simbody's own
// SimTK::Exception for a stage or state error) with a message, or return a finite result.
// A state of another system with the same layout is not detectable (Simbody's own calls accept
// it too, and its numbers are that system's beam): it is exercised for crashes only.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <climits>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "FuzzSupport.h"
#include "NumberText.h"
#include "SimbodyTestSupport.h"
#include "flexbeam/FlexibleBeamSeries.h"
#include "flexbeam/StaticEquilibrium.h"

namespace flexbeam {
namespace {

using namespace SimTK;

const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> adversarialNumbers() {
    return {0.0, -1.0, 1.0, 0.3, kNaN, kInf, -kInf, std::numeric_limits<double>::denorm_min(),
            1e-300, 1e300, -1e300, 1.0000001};
}

/** Simbody's own stage and index errors are documented too. */
void expectDocumentedOutcome(const std::string& what, const std::function<bool()>& call) {
    test::expectDocumentedOutcome(what, call, [](const std::exception& e) {
        return dynamic_cast<const SimTK::Exception::Base*>(&e) != nullptr;
    });
}

bool finite(const Transform& X) { return X.p().isFinite() && X.R().asMat33().isFinite(); }
bool finite(const SpatialVec& v) { return v[0].isFinite() && v[1].isFinite(); }

/** A built system is usable: its default state realizes and the beam's tip pose is finite. */
bool realizesToFiniteTip(MultibodySystem& system, const MobilizedBody& tip) {
    State s = system.realizeTopology();
    system.realize(s, Stage::Acceleration);
    return finite(tip.getBodyTransform(s)) && tip.getBodyAcceleration(s)[1].isFinite();
}

ReductionOptions planar() {
    ReductionOptions r = ReductionOptions::paper();
    r.elements = 4, r.normalModes = 2, r.variant = BeamVariant::Planar;
    return r;
}

TEST(ApiFuzzSimbody, ConstructionArguments) {
    const ReducedBeam model(1.0, test::softSection(1), planar());
    for (double value : adversarialNumbers()) {
        test::BeamTestSystem t;
        FlexibleBeamOptions options;
        options.bodyMassFraction = value;
        expectDocumentedOutcome("bodyMassFraction " + toText(value), [&] {
            FlexibleBeam beam(t.beams, t.matter.updGround(), Transform(), model, options);
            return realizesToFiniteTip(t.system, beam.getTipBody());
        });
        test::BeamTestSystem u;
        expectDocumentedOutcome("X_FB " + toText(value), [&] {
            FlexibleBeam beam(u.beams, u.matter.updGround(), Transform(Vec3(value, 0, 0)), model);
            return realizesToFiniteTip(u.system, beam.getTipBody());
        });
    }
    for (int count : {INT_MIN, -1, 0, 1, 3, 100000, INT_MAX}) {
        test::BeamTestSystem t;
        expectDocumentedOutcome("series count " + std::to_string(count), [&] {
            FlexibleBeamSeries series(t.beams, t.matter.updGround(), Transform(),
                                      BeamDefinition::uniform(1.0, test::softSection(1)), count,
                                      planar());
            return realizesToFiniteTip(t.system, series.getTipBody());
        });
    }
    // A frame body of another system.
    test::BeamTestSystem t, other;
    expectDocumentedOutcome("foreign frame body", [&] {
        FlexibleBeam(t.beams, other.matter.updGround(), Transform(), model);
        return true;
    });
    // Beams after the system's topology was realized.
    test::BeamTestSystem late;
    FlexibleBeam first(late.beams, late.matter.updGround(), Transform(), model);
    late.system.realizeTopology();
    expectDocumentedOutcome("beam added after realizeTopology", [&] {
        FlexibleBeam second(late.beams, first.updTipBody(), Transform(), model);
        return realizesToFiniteTip(late.system, second.getTipBody());
    });
}

ReductionOptions planar(ReductionBasis basis) {
    ReductionOptions r = planar();
    r.basis = basis;
    return r;
}

struct Cantilever : test::BeamTestSystem {
    explicit Cantilever(ReductionBasis basis)
        : model(1.0, test::softSection(1), planar(basis)),
          beam(beams, matter.updGround(), Transform(), model) {}
    ReducedBeam model;
    FlexibleBeam beam;
};

/** Every call of a beam reduced in `basis` on states at every stage, on a foreign one, and with
adversarial arguments. */
void fuzzCallsAtEveryStage(ReductionBasis basis) {
    Cantilever c(basis);
    Cantilever other(basis);  // its states are foreign to c
    const int n = c.model.getNumCoordinates();
    State topology = c.system.realizeTopology();
    State model = topology;
    c.system.realizeModel(model);
    State foreign = other.system.realizeTopology();
    other.system.realizeModel(foreign);
    other.system.realize(foreign, Stage::Acceleration);

    for (Stage stage : {Stage::Model, Stage::Instance, Stage::Time, Stage::Position,
                        Stage::Velocity, Stage::Dynamics, Stage::Acceleration}) {
        State s = model;
        c.system.realize(s, stage);
        for (const State* state : {&topology, &s, &foreign}) {
            const std::string at =
                (state == &foreign ? std::string("foreign state") : state == &topology
                                                                        ? std::string("topology")
                                                                        : stage.getName());
            expectDocumentedOutcome("calcElasticCoordinates " + at,
                                    [&] { return c.beam.calcElasticCoordinates(*state).allFinite(); });
            expectDocumentedOutcome("calcElasticRates " + at,
                                    [&] { return c.beam.calcElasticRates(*state).allFinite(); });
            expectDocumentedOutcome("calcTipTransformInBeamFrame " + at,
                                    [&] { return finite(c.beam.calcTipTransformInBeamFrame(*state)); });
            expectDocumentedOutcome("calcStrainEnergy " + at,
                                    [&] { return std::isfinite(c.beam.calcStrainEnergy(*state)); });
            expectDocumentedOutcome("calcRootSectionLoadsInGround " + at,
                                    [&] { return finite(c.beam.calcRootSectionLoadsInGround(*state)); });
            expectDocumentedOutcome("calcTipRotation " + at,
                                    [&] { return std::isfinite(c.beam.calcTipRotation(*state)); });
            expectDocumentedOutcome("isWithinValidityRange " + at,
                                    [&] { return c.beam.isWithinValidityRange(*state) || true; });
            expectDocumentedOutcome("calcMomentumInGround " + at,
                                    [&] { return finite(c.beam.calcMomentumInGround(*state)); });
            expectDocumentedOutcome("calcKineticEnergy " + at,
                                    [&] { return std::isfinite(c.beams.calcKineticEnergy(*state)); });
            expectDocumentedOutcome("calcEnergy " + at,
                                    [&] { return std::isfinite(c.beams.calcEnergy(*state)); });
            expectDocumentedOutcome("getCouplingResidual " + at,
                                    [&] { return std::isfinite(c.beams.getCouplingResidual(*state)); });
            expectDocumentedOutcome("calcBeamFrameInGround " + at,
                                    [&] { return finite(c.beam.calcBeamFrameInGround(*state)); });
            expectDocumentedOutcome("calcTipRotationVector " + at,
                                    [&] { return c.beam.calcTipRotationVector(*state).isFinite(); });
            expectDocumentedOutcome("calcTipTwist " + at,
                                    [&] { return std::isfinite(c.beam.calcTipTwist(*state)); });
            for (double x : adversarialNumbers()) {
                expectDocumentedOutcome("calcSectionTransformInGround " + at + " x " + toText(x),
                                        [&] { return finite(c.beam.calcSectionTransformInGround(*state, x)); });
                expectDocumentedOutcome("calcSectionLoads " + at + " x " + toText(x),
                                        [&] { return finite(c.beam.calcSectionLoads(*state, x)); });
                expectDocumentedOutcome("calcSectionLoadsInGround " + at + " x " + toText(x),
                                        [&] { return finite(c.beam.calcSectionLoadsInGround(*state, x)); });
            }
        }
        State copy = s;
        expectDocumentedOutcome(std::string("projectConstraints ") + stage.getName(), [&] {
            c.beams.projectConstraints(copy);
            return true;
        });
    }

    for (double value : adversarialNumbers()) {
        State s = model;
        Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 1e-3);
        q(n - 1) = value;
        expectDocumentedOutcome("setElasticState " + toText(value), [&] {
            c.beam.setElasticState(s, q, Eigen::VectorXd::Zero(n));
            c.system.realize(s, Stage::Acceleration);
            return std::isfinite(c.beams.calcEnergy(s));
        });
        expectDocumentedOutcome("setUniformLoad " + toText(value), [&] {
            c.beam.setUniformLoad(Vec3(0, value, 0));
            return true;
        });
        c.beam.setUniformLoad(Vec3(0));
        expectDocumentedOutcome("setDistributedLoad " + toText(value), [&] {
            c.beam.setDistributedLoad([value](double x, double) { return Vec3(0, x * value, 0); });
            State loaded = model;
            c.system.realize(loaded, Stage::Acceleration);
            return std::isfinite(c.beams.calcEnergy(loaded));
        });
        c.beam.setDistributedLoad(nullptr);
    }
    State s = model;
    for (int size : {0, n - 1, n + 1})
        expectDocumentedOutcome("setElasticState size " + std::to_string(size), [&] {
            c.beam.setElasticState(s, Eigen::VectorXd::Zero(size), Eigen::VectorXd::Zero(size));
            return true;
        });
    expectDocumentedOutcome("setElasticState on a foreign state", [&] {
        c.beam.setElasticState(foreign, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
        return true;
    });
}

TEST(ApiFuzzSimbody, CallsAtEveryStageAndWithAdversarialArguments) {
    fuzzCallsAtEveryStage(ReductionBasis::CraigBampton);
}

TEST(ApiFuzzSimbody, CallsOnABeamWithoutTipBody) {
    fuzzCallsAtEveryStage(ReductionBasis::CantileverModes);
}

TEST(ApiFuzzSimbody, SeriesAccessorsAtEveryStage) {
    test::BeamTestSystem t;
    ReductionOptions spatial = ReductionOptions::paper();
    spatial.elements = 4;
    const FlexibleBeamSeries series(t.beams, t.matter.updGround(), Transform(),
                                    BeamDefinition::uniform(1.0, test::softSection(1)), 2, spatial);
    State state = t.system.realizeTopology();
    for (Stage stage : {Stage::Model, Stage::Time, Stage::Position, Stage::Acceleration}) {
        t.system.realize(state, stage);
        const std::string at = stage.getName();
        expectDocumentedOutcome("calcTipTransformInRootFrame " + at,
                                [&] { return finite(series.calcTipTransformInRootFrame(state)); });
        expectDocumentedOutcome("calcTipRotationVectorInRootFrame " + at,
                                [&] { return series.calcTipRotationVectorInRootFrame(state).isFinite(); });
        expectDocumentedOutcome("series calcTipTwist " + at,
                                [&] { return std::isfinite(series.calcTipTwist(state)); });
    }
    for (int i : {-1, 2, 1000})
        expectDocumentedOutcome("getBeam " + std::to_string(i), [&] {
            series.getBeam(i);
            return true;
        });
}

TEST(ApiFuzzSimbody, StaticEquilibriumArguments) {
    Cantilever c(ReductionBasis::CraigBampton), other(ReductionBasis::CraigBampton);
    State state = c.system.realizeTopology();
    c.system.realizeModel(state);
    State foreign = other.system.realizeTopology();
    other.system.realizeModel(foreign);
    for (double value : adversarialNumbers()) {
        State s = state;
        expectDocumentedOutcome("DeadForce " + toText(value), [&] {
            return std::isfinite(solveStaticEquilibrium(
                c.beams, s, {{c.beam.getTipBody(), Vec3(0), Vec3(0, value, 0)}}).energy);
        });
        s = state;
        expectDocumentedOutcome("DeadForce station " + toText(value), [&] {
            return std::isfinite(solveStaticEquilibrium(
                c.beams, s, {{c.beam.getTipBody(), Vec3(value, 0, 0), Vec3(0, 1, 0)}}).energy);
        });
        s = state;
        expectDocumentedOutcome("CoordinateMoment " + toText(value), [&] {
            return std::isfinite(
                solveStaticEquilibrium(c.beams, s, {}, {{c.beam.getTipBody(), 0, value}}).energy);
        });
        s = state;
        StaticEquilibriumOptions options;
        options.forceTolerance = value;
        expectDocumentedOutcome("forceTolerance " + toText(value), [&] {
            return std::isfinite(solveStaticEquilibrium(c.beams, s, {}, {}, options).energy);
        });
    }
    for (int index : {INT_MIN, -1, 3, INT_MAX}) {
        State s = state;
        expectDocumentedOutcome("CoordinateMoment index " + std::to_string(index), [&] {
            return std::isfinite(
                solveStaticEquilibrium(c.beams, s, {}, {{c.beam.getTipBody(), index, 1.0}}).energy);
        });
        s = state;
        StaticEquilibriumOptions options;
        options.maxIterations = index;
        expectDocumentedOutcome("maxIterations " + std::to_string(index), [&] {
            return std::isfinite(solveStaticEquilibrium(c.beams, s, {}, {}, options).energy);
        });
    }
    expectDocumentedOutcome("foreign state", [&] {
        return std::isfinite(solveStaticEquilibrium(c.beams, foreign, {}).energy);
    });
    State s = state;
    expectDocumentedOutcome("foreign body", [&] {
        return std::isfinite(solveStaticEquilibrium(
            c.beams, s, {{other.beam.getTipBody(), Vec3(0), Vec3(0, 1, 0)}}).energy);
    });
}

// Values, not only "an exception or a finite result": a clamped uniform beam under a tip force
// has Euler-Bernoulli's answer, which the Craig-Bampton basis reproduces exactly (its static
// constraint modes are the cubic of a tip load). Random lengths, stiffnesses and loads small
// enough to be linear (tip deflection 1e-5 ... 1e-4 of the length, so the second-order terms
// stay below 1e-8 relative): the static tip deflection P L^3 / 3 EI, its rotation P L^2 / 2 EI,
// and the section moment P (L - x) from calcSectionLoads.
TEST(ApiFuzzSimbody, ClampedBeamUnderATipForceHasTheEulerBernoulliAnswer) {
    std::mt19937 random(29);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int trial = 0; trial < 12; ++trial) {
        const double length = 0.5 + 1.5 * unit(random), scale = 0.5 + 20 * unit(random);
        const BeamSection section = test::softSection(scale);
        const double EI = section.bendingStiffness3;  // deflection along b2
        const double ratio = 1e-5 * std::pow(10.0, unit(random)) * (unit(random) < 0.5 ? -1 : 1);
        const double force = ratio * 3 * EI / (length * length);  // tip deflection ratio * L
        test::BeamTestSystem t;
        ReductionOptions o = planar();
        o.elements = 2 + trial % 5;
        const ReducedBeam model(length, section, o);
        FlexibleBeam beam(t.beams, t.matter.updGround(), Transform(), model);
        State s = t.system.realizeTopology();
        StaticEquilibriumOptions options;
        options.forceTolerance = 1e-12 * std::abs(force);
        const std::string what = "L " + toText(length) + ", EI " + toText(EI) + ", P " +
                                 toText(force) + ", " + std::to_string(o.elements) + " elements";
        ASSERT_TRUE(solveStaticEquilibrium(t.beams, s,
                                           {{beam.getTipBody(), Vec3(0), Vec3(0, force, 0)}}, {},
                                           options).converged) << what;
        t.system.realize(s, Stage::Position);
        const Transform tip = beam.calcTipTransformInBeamFrame(s);
        const double deflection = force * std::pow(length, 3) / (3 * EI);
        EXPECT_NEAR(tip.p()[1] / deflection, 1, 1e-6) << what;
        EXPECT_NEAR(beam.calcTipRotationVector(s)[2] / (force * length * length / (2 * EI)), 1,
                    1e-6) << what;
        for (double at : {0.0, 0.3, 0.5}) {
            const SpatialVec loads = beam.calcSectionLoads(s, at * length);
            EXPECT_NEAR(std::abs(loads[0][2]) / std::abs(force * (1 - at) * length), 1, 1e-6)
                << what << ", x " << at * length;
        }
    }
}

}  // namespace
}  // namespace flexbeam
