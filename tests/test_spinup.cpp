// The planar spin-up benchmark (paper §3.2): one planar beam with two normal modes must give a
// maximum tip deflection within 1.5 % of the converged geometrically exact 0.534 m (a lag, near
// t = 6.8 s; the paper's own 1-beam 5-dof model gives 0.536 m), and the linear floating-frame
// model must diverge since Omega = 4 rad/s exceeds the first bending frequency 2.91 rad/s.

#include <gtest/gtest.h>

#include <cmath>

#include "SpinUp.h"
#include "StepPeak.h"

namespace flexbeam {
namespace {

TEST(SpinUp, HubAngleFollowsEquation36) {
    double theta, rate, accel;
    examples::spinUpAngle(0, 4, 15, theta, rate, accel);
    EXPECT_EQ(theta, 0);
    EXPECT_EQ(rate, 0);
    EXPECT_EQ(accel, 0);
    examples::spinUpAngle(15, 4, 15, theta, rate, accel);
    EXPECT_NEAR(theta, 4 * 7.5, 1e-12);
    EXPECT_NEAR(rate, 4, 1e-12);
    EXPECT_NEAR(accel, 0, 1e-12);
    examples::spinUpAngle(7.5, 4, 15, theta, rate, accel);  // peak acceleration 2 Omega / T
    EXPECT_NEAR(accel, 2 * 4.0 / 15, 1e-12);
    const double h = 1e-5;  // derivatives consistent
    double tp, tm, rp, rm, a;
    examples::spinUpAngle(4 + h, 4, 15, tp, rp, a);
    examples::spinUpAngle(4 - h, 4, 15, tm, rm, a);
    examples::spinUpAngle(4, 4, 15, theta, rate, accel);
    EXPECT_NEAR((tp - tm) / (2 * h), rate, 1e-8);
    EXPECT_NEAR((rp - rm) / (2 * h), accel, 1e-8);
}

TEST(SpinUp, OneBeamTwoModesMatchesTheConvergedSolution) {
    examples::SpinUpOptions options;
    options.run.duration = 9;  // the peak is near 6.8 s
    const examples::SpinUpResult r = examples::runSpinUp(options);
    EXPECT_FALSE(r.diverged);
    EXPECT_LT(r.maxDeflection, 0);  // a lag
    EXPECT_NEAR(r.maxDeflection / -0.534, 1, 0.015);
    EXPECT_NEAR(r.timeOfMax, 6.8, 0.3);
}

TEST(SpinUp, FreeTipModesAgreeWithCraigBamptonInFewerSteps) {
    // The example's default basis (free-tip modes) against the paper's (Craig-Bampton), 1 beam x
    // 2 modes and 2 beams x 0 modes (the first beam Craig-Bampton in both): both converge to the
    // same model, so their peaks agree far inside the 0.5 % the example is held to. One free-tip
    // beam's highest frequency is the beam's own, about half Craig-Bampton's, and RK Merson,
    // whose step it holds, takes fewer steps (docs/theory.md §11).
    for (int beams : {1, 2}) {
        examples::SpinUpOptions freeTip;
        freeTip.run.duration = 9;  // the peak is near 6.8 s
        freeTip.beams = beams, freeTip.modes = beams == 1 ? 2 : 0;
        freeTip.basis = ReductionBasis::FreeTipModes, freeTip.fieldOrder = 2;
        examples::SpinUpOptions craigBampton = freeTip;
        craigBampton.basis = ReductionBasis::CraigBampton;
        const examples::SpinUpResult f = examples::runSpinUp(freeTip);
        const examples::SpinUpResult c = examples::runSpinUp(craigBampton);
        ASSERT_FALSE(f.diverged || c.diverged);
        EXPECT_NEAR(f.maxDeflection / c.maxDeflection, 1, 1e-4) << beams << " beam(s)";
        if (beams == 1) {  // in series the first, Craig-Bampton beam is the stiffest in both
            EXPECT_LT(f.fastestBeamFrequency, 0.55 * c.fastestBeamFrequency);
            EXPECT_LT(f.steps, c.steps);
        }
    }
}

TEST(SpinUp, CantileverModesAreTheFreeTipBeamWithoutItsTipBody) {
    // Planar and inextensible, 2 + k cantilever modes span the free-tip subspace of k normal
    // modes (theory §12.2): the same Lagrangian in other coordinates, so the same spin-up, with
    // the same fastest vibration, and the tip is read from the modes instead of a tip body. The
    // integrator tolerance is tight so that the two integrations agree to their own accuracy;
    // also observed through the 100 Hz reports (SpinUpModel::sample).
    for (int k : {0, 2}) {
        for (bool reports : {false, true}) {
            examples::SpinUpOptions freeTip;
            freeTip.run.duration = 7.5;  // the peak is near 6.8 s
            freeTip.run.accuracy = 1e-9;
            freeTip.run.observeSteps = !reports;
            freeTip.modes = k;
            freeTip.basis = ReductionBasis::FreeTipModes, freeTip.fieldOrder = 2;
            examples::SpinUpOptions modes = freeTip;
            modes.basis = ReductionBasis::CantileverModes;
            modes.modes = 2 + k;
            const examples::SpinUpResult f = examples::runSpinUp(freeTip);
            const examples::SpinUpResult m = examples::runSpinUp(modes);
            ASSERT_FALSE(f.diverged || m.diverged);
            EXPECT_NEAR(m.maxDeflection / f.maxDeflection, 1, 1e-7) << "k=" << k;
            EXPECT_NEAR(m.timeOfMax, f.timeOfMax, reports ? 1e-9 : 1e-4) << "k=" << k;
            EXPECT_NEAR(m.fastestBeamFrequency / f.fastestBeamFrequency, 1, 1e-9) << "k=" << k;
            // The tip body's 3 mobilities (6 states) against 2 more modes (4 states).
            EXPECT_EQ(m.states, f.states - 2);
        }
    }
}

TEST(StepPeak, IsExactForACubicSignal) {
    // y = t - t^3 on [0, 1]: the Hermite cubic is the signal itself; its maximum 2/(3 sqrt 3) is
    // at 1/sqrt 3, between the two ends where y = 0.
    const double t = 1 / std::sqrt(3.0);
    const examples::SignalPeak up = examples::largestOnStep({0, 0, 1}, {1, 0, -2});
    EXPECT_NEAR(up.t, t, 1e-15);
    EXPECT_NEAR(up.y, 2 * t / 3, 1e-15);
    // The same shifted in time and negated: the largest |y| is the minimum.
    const examples::SignalPeak down = examples::largestOnStep({2, 0, -1}, {3, 0, 2});
    EXPECT_NEAR(down.t, 2 + t, 1e-15);
    EXPECT_NEAR(down.y, -2 * t / 3, 1e-15);
    // A monotone step: the larger end. A step of no length: its end.
    EXPECT_EQ(examples::largestOnStep({0, 1, 1}, {1, 2, 1}).y, 2);
    EXPECT_EQ(examples::largestOnStep({1, 5, 0}, {1, 3, 0}).y, 3);
}

TEST(StepPeak, FindsASinePeakBetweenStepsToFourthOrder) {
    // sin(3 t + phase) sampled every h on [0, 1]: the worst peak error over the phases (where
    // the peak falls between two samples) falls as h^4.
    double worst[2] = {0, 0};
    for (int refinement = 0; refinement < 2; ++refinement) {
        const double h = 0.1 / (1 << refinement);
        const auto point = [](double t, double phase) {
            return examples::SignalPoint{t, std::sin(3 * t + phase), 3 * std::cos(3 * t + phase)};
        };
        for (int p = 0; p < 64; ++p) {
            const double phase = 0.4 + 0.01 * p;  // the peak moves through [0.05, 0.39]
            double largest = 0;
            for (int i = 0; i < (10 << refinement); ++i)
                largest = std::max(largest,
                                   examples::largestOnStep(point(i * h, phase),
                                                           point((i + 1) * h, phase)).y);
            worst[refinement] = std::max(worst[refinement], 1 - largest);
        }
    }
    EXPECT_GT(worst[0], 0);
    EXPECT_LE(worst[0], std::pow(3 * 0.1, 4) / 384);  // the Hermite bound max|y(4)| h^4 / 384
    EXPECT_NEAR(worst[0] / worst[1], 16, 3);  // h^4
}

TEST(StepPeak, TrackerKeepsTheLargestPeakOfItsSteps) {
    examples::StepPeakTracker tracker;
    EXPECT_EQ(tracker.largest().y, 0);
    // The first point is its own step; then y = t - t^3 on [0, 1] and its mirror on [1, 2].
    EXPECT_EQ(tracker.add({0, 0, 1}).y, 0);
    const examples::SignalPeak first = tracker.add({1, 0, -2});
    const examples::SignalPeak second = tracker.add({2, 0, 1});
    EXPECT_NEAR(first.y, 2 / (3 * std::sqrt(3.0)), 1e-15);
    EXPECT_NEAR(second.y, -first.y, 1e-15);
    EXPECT_EQ(tracker.largest().t, first.t);  // the first of two equal magnitudes stays
}

TEST(SpinUp, ObservingTheStepsGivesThePeakOfTheReports) {
    // The same integration observed two ways: 100 Hz interpolated reports, and the integrator's
    // own steps with the peak interpolated between them. Both see the same trajectory, so they
    // must agree to the reports' sampling error.
    examples::SpinUpOptions options;
    options.modes = 1;
    options.run.duration = 9;
    const examples::SpinUpResult reported = examples::runSpinUp(options);
    options.run.observeSteps = true;
    const examples::SpinUpResult observed = examples::runSpinUp(options);
    EXPECT_TRUE(observed.samples.empty());
    EXPECT_FALSE(observed.diverged);
    EXPECT_NEAR(observed.maxDeflection / reported.maxDeflection, 1, 1e-5);
    EXPECT_NEAR(observed.timeOfMax, reported.timeOfMax, 0.01);
    EXPECT_NEAR(observed.steps, reported.steps, 0.02 * reported.steps);
    // Observing the steps needs the tip's motion.
    examples::SpinUpModel model(options);
    EXPECT_THROW(examples::integrateSpinUp(model.updSystem(), options.run,
                                           [&](const SimTK::State& s) { return model.sample(s); },
                                           nullptr),
                 std::invalid_argument);
}

TEST(SpinUp, LinearFloatingFrameModelDiverges) {
    examples::SpinUpOptions options;
    options.fieldOrder = 1;
    const examples::SpinUpResult r = examples::runSpinUp(options);
    EXPECT_TRUE(r.diverged);
    EXPECT_GT(std::abs(r.maxDeflection), 5.0);
}

}  // namespace
}  // namespace flexbeam
