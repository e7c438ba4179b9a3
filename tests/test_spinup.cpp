// The planar spin-up benchmark (paper §3.2): one planar beam with two normal modes must give a
// maximum tip deflection within 1.5 % of the converged geometrically exact 0.534 m (a lag, near
// t = 6.8 s; the paper's own 1-beam 5-dof model gives 0.536 m), and the linear floating-frame
// model must diverge since Omega = 4 rad/s exceeds the first bending frequency 2.91 rad/s.

#include <gtest/gtest.h>

#include <cmath>

#include "SpinUp.h"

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

TEST(SpinUp, LinearFloatingFrameModelDiverges) {
    examples::SpinUpOptions options;
    options.linear = true;
    const examples::SpinUpResult r = examples::runSpinUp(options);
    EXPECT_TRUE(r.diverged);
    EXPECT_GT(std::abs(r.maxDeflection), 5.0);
}

}  // namespace
}  // namespace flexbeam
