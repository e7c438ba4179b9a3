// Defects of the steady-state, statics and linearization solvers (issue #29):
//  - solveSteadyState converges quadratically on a rigid pendulum under Force::Gravity and on
//    one carrying a beam (Force::Gravity's forces and a beam's elastic coordinates went stale
//    in the solver's copies of states), it does not take a copied state with a moved tip for
//    steady, and a failed solve leaves the state at its best iterate, not far away;
//  - statics says (result and stderr) when the equilibrium it reached is unstable (a beam held
//    straight past buckling) or beyond the model's validity range;
//  - SystemLinearization refuses difference steps that give wrong frequencies, and warns when
//    differences with the step and twice it disagree.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "SimbodyTestSupport.h"
#include "TestBeams.h"
#include "flexbeam/FlexibleBeam.h"
#include "flexbeam/Linearization.h"
#include "flexbeam/StaticEquilibrium.h"
#include "TestBeams.h"

namespace flexbeam {
namespace {

using namespace SimTK;

/** A point-like bob of 1 kg at (0, -1, 0) of a Pin from Ground, under Force::Gravity. */
struct RigidPendulum : test::BeamTestSystem {
    RigidPendulum()
        : pin(matter.Ground(), Transform(),
              Body::Rigid(MassProperties(1, Vec3(0, -1, 0), Inertia(Vec3(0, -1, 0), 1) +
                                                                Inertia(1e-3))),
              Transform()) {
        Force::Gravity(forces, matter, -YAxis, 9.81);
        state = system.realizeTopology();
    }
    MobilizedBody::Pin pin;
    State state;
};

/** The residual after each number of iterations 0, 1, ... up to convergence (each a fresh
solve from `start` limited to that many). */
std::vector<double> residualHistory(const FlexibleBeamSubsystem& beams, const State& start,
                                    int most) {
    std::vector<double> residuals;
    for (int k = 0; k <= most; ++k) {
        State s = start;
        SteadyStateOptions o;
        o.maxIterations = std::max(k, 1);
        if (k == 0) o.tolerance = 1e300;  // only the start's residual
        const SteadyStateResult r = solveSteadyState(beams, s, o);
        residuals.push_back(r.residual);
        if (r.converged && k > 0) break;
    }
    return residuals;
}

/** Once the residual is below `scale`, each iteration at least squares it relative to
`scale`, down to the round-off floor (1e-12 above it). */
void expectQuadratic(const std::vector<double>& residuals, double scale) {
    for (std::size_t k = 0; k + 1 < residuals.size(); ++k) {
        const double r = residuals[k] / scale;
        if (r < 1) {
            EXPECT_LE(residuals[k + 1] / scale, r * r + 1e-12) << "iteration " << k;
        }
    }
}

TEST(SteadyStateDefects, RigidPendulumUnderGravityConvergesQuadratically) {
    for (const auto& start : {std::pair<double, double>(0.1, 0), {1.0, 3.0}}) {
        RigidPendulum p;
        p.pin.setOneQ(p.state, 0, start.first);
        p.pin.setOneU(p.state, 0, start.second);
        const SteadyStateResult r = solveSteadyState(p.beams, p.state);
        EXPECT_TRUE(r.converged) << "from q = " << start.first << ": residual " << r.residual;
        EXPECT_LE(r.iterations, 8);
        EXPECT_NEAR(p.pin.getOneQ(p.state, 0), 0, 1e-9);
        EXPECT_NEAR(p.pin.getOneU(p.state, 0), 0, 1e-9);
        // Newton's rate (rad/s^2 here).
        RigidPendulum fresh;
        fresh.pin.setOneQ(fresh.state, 0, start.first);
        fresh.pin.setOneU(fresh.state, 0, start.second);
        expectQuadratic(residualHistory(fresh.beams, fresh.state, 12), 1);
    }
}

TEST(SteadyStateDefects, PendulumCarryingABeamConvergesQuadratically) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 6, o.normalModes = 2;
    test::FlexiblePendulum p(test::softSection(1), o);
    p.beam->getFrameBody().setOneU(p.state, 0, 0.0);  // from rest at 0.4 rad
    const std::vector<double> h = residualHistory(p.beams, p.state, 12);
    EXPECT_LE(h.size(), 8u);
    EXPECT_LE(h.back(), 1e-10);
    expectQuadratic(h, 1);
}

/** A soft 1 m beam (the paper's reduction, 6 elements, 2 modes) clamped to Ground with a tip
body, and its state at rest realized to Acceleration. */
struct ClampedTippedBeam : test::BeamTestSystem {
    ClampedTippedBeam()
        : model(1.0, test::softSection(1), test::paperOptions(6, 2, BeamVariant::Spatial)),
          beam(beams, matter.updGround(), Transform(), model) {
        rest = system.realizeTopology();
        system.realize(rest, Stage::Acceleration);
    }
    ReducedBeam model;
    FlexibleBeam beam;
    State rest;
};

TEST(SteadyStateDefects, ACopiedStateWithAMovedTipIsNotTakenForSteady) {
    // Simbody 3.7 copies a State's lazy cache entries as current when the source's q changed
    // since it was last realized: the copy the solver makes kept the beam's elastic
    // coordinates of the undeformed beam, a zero derivative, and "converged" at once.
    ClampedTippedBeam s;
    FlexibleBeam& beam = s.beam;
    State rest = s.rest;
    State moved = rest;  // a copy, then its tip moved 1 cm along b3 (the modes unchanged)
    const int tipQ = beam.getTipBody().getFirstQIndex(moved);
    moved.updQ()[tipQ + 5] = 0.01;
    const SteadyStateResult r = solveSteadyState(s.beams, moved);
    EXPECT_TRUE(r.converged);
    EXPECT_GE(r.iterations, 1);
    EXPECT_NEAR(moved.getQ()[tipQ + 5], 0, 1e-9);  // back to the undeformed beam
}

TEST(ElasticCacheDefects, ACopyOfAStateWhoseTipMovedSeesTheNewTip) {
    // A user's copy of a copy: the realized state copied, its tip moved, copied again and
    // realized. Simbody 3.7 carries the first copy's cache versions over, so the beam's elastic
    // coordinates, cached by stage validity and z alone, were the undeformed beam's; the entry
    // now records the tip mobilities it was computed from.
    ClampedTippedBeam s;
    FlexibleBeam& beam = s.beam;
    State rest = s.rest;
    State moved = rest;
    const int tipQ = beam.getTipBody().getFirstQIndex(moved);
    moved.updQ()[tipQ + 5] = 0.01;  // the tip 1 cm along b3
    State copy = moved;
    s.system.realize(copy, Stage::Acceleration);
    State fresh = s.system.realizeTopology();
    fresh.updQ() = moved.getQ();
    s.system.realize(fresh, Stage::Acceleration);
    const Eigen::VectorXd expected = beam.calcElasticCoordinates(fresh);
    EXPECT_GT(expected.norm(), 1e-3);
    EXPECT_LT((beam.calcElasticCoordinates(copy) - expected).norm(), 1e-12);
    EXPECT_LT((copy.getUDot() - fresh.getUDot()).norm(), 1e-9 * (1 + fresh.getUDot().norm()));
}

/** The largest |dx/dt| of the pendulum's two states. */
double pendulumResidual(const RigidPendulum& p, const State& state) {
    State s = state;
    p.system.realize(s, Stage::Acceleration);
    return std::max(std::abs(s.getQDot()[0]), std::abs(s.getUDot()[0]));
}

TEST(SteadyStateDefects, FailedSolveLeavesTheStateAtItsBestIterate) {
    // A constant 20 N m on the pin beats the largest gravity moment, 9.81 N m: no steady state.
    // The residual is least at q = pi/2; the state must not be sent far away.
    RigidPendulum p;
    Force::MobilityConstantForce(p.forces, p.pin, 0, 20);
    p.state = p.system.realizeTopology();
    p.pin.setOneQ(p.state, 0, 0.1);
    const double start = pendulumResidual(p, p.state);
    const SteadyStateResult r = solveSteadyState(p.beams, p.state);
    EXPECT_FALSE(r.converged);
    EXPECT_LE(r.residual, start);
    EXPECT_NEAR(r.residual, pendulumResidual(p, p.state), 1e-12 * start);
    EXPECT_GT(p.pin.getOneQ(p.state, 0), 0.1 - 1e-12);  // went towards pi/2, not past pi
    EXPECT_LT(p.pin.getOneQ(p.state, 0), 3.15);
}

/** A 1 m spatial beam of test::distinctSection() clamped to Ground along x, a dead force at
its tip; its Euler buckling load is pi^2 EI2 / (4 L^2) = 3.7 kN. */
struct TipLoadedBeam : test::BeamTestSystem {
    TipLoadedBeam()
        : model(1.0, test::distinctSection(), reduction()),
          beam(beams, matter.updGround(), Transform(), model) {
        state = system.realizeTopology();
        system.realizeModel(state);
    }
    static ReductionOptions reduction() {
        ReductionOptions o = ReductionOptions::paper();
        o.elements = 6, o.normalModes = 2;
        return o;
    }
    /** Solves under `force` at the tip, capturing stderr into `said`. */
    StaticEquilibriumResult solve(const Vec3& force, std::string& said) {
        testing::internal::CaptureStderr();
        const StaticEquilibriumResult r =
            solveStaticEquilibrium(beams, state, {{beam.getTipBody(), Vec3(0), force}});
        said = testing::internal::GetCapturedStderr();
        return r;
    }
    ReducedBeam model;
    FlexibleBeam beam;
    State state;
};

TEST(StaticsDefects, AnUnstableEquilibriumIsSaidSo) {
    // 1e5 N along the axis, 27 times the buckling load: the straight beam is an equilibrium,
    // and Newton from it stays there, but bending lowers the energy.
    TipLoadedBeam t;
    std::string said;
    const StaticEquilibriumResult r = t.solve(Vec3(-1e5, 0, 0), said);
    EXPECT_TRUE(r.converged) << r.residual;
    EXPECT_FALSE(r.stable);
    EXPECT_LT(r.lowestStiffness, 0);
    EXPECT_TRUE(r.withinValidityRange);  // straight
    EXPECT_NE(said.find("FlexBeam warning: solveStaticEquilibrium: the equilibrium reached is "
                        "unstable"), std::string::npos) << said;
}

TEST(StaticsDefects, AStableEquilibriumWithinTheRangeSaysNothing) {
    // Tension and a small lateral load: about 0.02 rad at the tip.
    TipLoadedBeam t;
    std::string said;
    const StaticEquilibriumResult r = t.solve(Vec3(1e3, 0, 50), said);
    ASSERT_TRUE(r.converged) << r.residual;
    EXPECT_TRUE(r.stable);
    EXPECT_GT(r.lowestStiffness, 0);
    EXPECT_TRUE(r.withinValidityRange);
    EXPECT_GT(r.largestTipRotation, 1e-3);
    EXPECT_LT(r.largestTipRotation, FlexibleBeam::kMaxTipRotation);
    t.system.realize(t.state, Stage::Position);
    EXPECT_DOUBLE_EQ(r.largestTipRotation, t.beam.calcTipRotation(t.state));
    EXPECT_EQ(said, "");
}

TEST(StaticsDefects, AnEquilibriumBeyondTheValidityRangeIsSaidSo) {
    // 1.2 kN across the tip bends it by about P L^2 / (2 EI2) = 0.4 rad, past the 0.3 rad range.
    TipLoadedBeam t;
    std::string said;
    const StaticEquilibriumResult r = t.solve(Vec3(0, 0, 1.2e3), said);
    ASSERT_TRUE(r.converged) << r.residual;
    EXPECT_TRUE(r.stable);
    EXPECT_FALSE(r.withinValidityRange);
    EXPECT_GT(r.largestTipRotation, FlexibleBeam::kMaxTipRotation);
    EXPECT_NE(said.find("beyond the second-order model's validity range"), std::string::npos)
        << said;
}

TEST(StaticsDefects, ARunawayPastBucklingIsSaidSo) {
    // 1e4 N along the axis (2.7 times the buckling load) and 10 N across: the second-order
    // model's energy falls without bound as the beam bends, so there is no equilibrium to find,
    // and the solver ends where it stops, the tip rotated by orders of magnitude more than the
    // model can represent. (Issue #29's 5e4 N case reported such an end converged, the tip at
    // x = -82 m rotated 18.6 rad, saying nothing.)
    TipLoadedBeam t;
    std::string said;
    const StaticEquilibriumResult r = t.solve(Vec3(-1e4, 0, 10), said);
    EXPECT_FALSE(r.withinValidityRange);
    EXPECT_GT(r.largestTipRotation, 1);
    EXPECT_NE(said.find("beyond the second-order model's validity range"), std::string::npos)
        << said;
}

/** The vibration frequencies of a clamped spatial beam on a hub spinning steadily (the
centrifugal prestress makes the derivative's terms much larger than its differences). */
std::vector<double> spinningBeamFrequencies(double stateStep, double* disagreement = nullptr) {
    test::BeamTestSystem s;
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 6, o.normalModes = 3;
    const ReducedBeam model(1.0, test::softSection(1), o);
    MobilizedBody::Pin hub(s.matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(1, Vec3(0), Inertia(1))), Transform());
    Motion::Steady(hub, 8);
    FlexibleBeam beam(s.beams, hub, Transform(), model);
    State state = s.system.realizeTopology();
    EXPECT_TRUE(solveSteadyState(s.beams, state).converged);
    LinearizationOptions options;
    options.stateStep = stateStep;
    const SystemLinearization linear(s.beams, state, options);
    if (disagreement) *disagreement = linear.getStepDisagreement();
    std::vector<double> frequencies;
    for (const SystemMode& m : linear.getVibrationModes()) frequencies.push_back(m.frequency);
    return frequencies;
}

std::string stepError(double stateStep) {
    LinearizationOptions options;
    options.stateStep = stateStep;
    try {
        options.validate();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "no exception";
}

TEST(LinearizationStepDefects, StepsThatGiveWrongFrequenciesAreRefused) {
    // 1e-2 gave 6 % and 20 % low frequencies, 5e-324 4 % high ones (issue #29).
    for (double step : {1e-2, 1e-4, 5e-324, 1e-9}) {
        const std::string message = stepError(step);
        EXPECT_NE(message.find("stateStep must be in [1e-08, 1e-05]"), std::string::npos)
            << step << ": " << message;
        EXPECT_NE(message.find("; got "), std::string::npos) << message;
    }
    EXPECT_EQ(stepError(1e-8), "no exception");
    EXPECT_EQ(stepError(1e-5), "no exception");
}

TEST(LinearizationStepDefects, TheRangesEndsGiveTheDefaultsFrequencies) {
    double disagreement = 1;
    const std::vector<double> reference = spinningBeamFrequencies(1e-6, &disagreement);
    EXPECT_LT(disagreement, SystemLinearization::kStepDisagreementLimit);
    ASSERT_GE(reference.size(), 4u);
    for (double step : {LinearizationOptions::kMinStateStep, LinearizationOptions::kMaxStateStep}) {
        const std::vector<double> f = spinningBeamFrequencies(step, &disagreement);
        EXPECT_LT(disagreement, SystemLinearization::kStepDisagreementLimit) << step;
        ASSERT_EQ(f.size(), reference.size()) << step;
        for (std::size_t i = 0; i < f.size(); ++i)
            EXPECT_NEAR(f[i] / reference[i], 1, 1e-7) << "step " << step << " mode " << i;
    }
}

/** A slider on a spring whose force, -k l sin(q / l), turns on the scale l = 2e-5 m: central
differences of step 1e-6 (and 2e-6) see its curvature, (h / l)^2 / 2 = 1.25e-3. */
class WigglySpring : public Force::Custom::Implementation {
public:
    explicit WigglySpring(const MobilizedBody& body) : body_(body) {}
    void calcForce(const State& state, Vector_<SpatialVec>&, Vector_<Vec3>&,
                   Vector& mobilityForces) const override {
        body_.applyOneMobilityForce(state, 0, -kK * kL * std::sin(body_.getOneQ(state, 0) / kL),
                                    mobilityForces);
    }
    Real calcPotentialEnergy(const State& state) const override {
        return kK * kL * kL * (1 - std::cos(body_.getOneQ(state, 0) / kL));
    }
    static constexpr double kK = 100, kL = 2e-5;

private:
    MobilizedBody body_;
};

TEST(LinearizationStepDefects, DisagreeingStepsAreSaidOnStderr) {
    test::BeamTestSystem s;
    MobilizedBody::Slider slider(s.matter.Ground(), Transform(),
                                 Body::Rigid(MassProperties(1, Vec3(0), Inertia(1))), Transform());
    Force::Custom(s.forces, new WigglySpring(slider));
    State state = s.system.realizeTopology();
    testing::internal::CaptureStderr();
    const SystemLinearization linear(s.beams, state);
    const std::string said = testing::internal::GetCapturedStderr();
    EXPECT_NEAR(linear.getStepDisagreement(), 1.25e-3, 1e-4);
    EXPECT_NE(said.find("FlexBeam warning: SystemLinearization"), std::string::npos) << said;
    EXPECT_NE(said.find("stateStep"), std::string::npos) << said;
    // With a step well below the spring's scale the two agree, and nothing is said.
    LinearizationOptions fine;
    fine.stateStep = 1e-8;
    testing::internal::CaptureStderr();
    const SystemLinearization good(s.beams, state, fine);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    EXPECT_LT(good.getStepDisagreement(), SystemLinearization::kStepDisagreementLimit);
    ASSERT_EQ(good.getVibrationModes().size(), 1u);
    EXPECT_NEAR(good.getVibrationModes()[0].frequency, 10, 1e-6);  // sqrt(k / m)
}

}  // namespace
}  // namespace flexbeam
