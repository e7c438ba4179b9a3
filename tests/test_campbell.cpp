// The Campbell example's linearization of the spinning Simbody system (examples/campbell):
// cantilever frequencies at rest, Southwell coefficients, the exact lag-flap identity of the
// uniform inextensible beam with zero hub radius, a published value, and beams in series.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "Campbell.h"

namespace {

using flexbeam::examples::calcCampbellFrequencies;
using flexbeam::examples::CampbellDirection;
using flexbeam::examples::CampbellOptions;

std::vector<double> flap(double delta, const CampbellOptions& o = CampbellOptions()) {
    return calcCampbellFrequencies(CampbellDirection::Flap, delta, o);
}
std::vector<double> lag(double delta, const CampbellOptions& o = CampbellOptions()) {
    return calcCampbellFrequencies(CampbellDirection::Lag, delta, o);
}

// (beta_i L)^2 of the clamped-free Euler-Bernoulli beam.
const double kLambda1 = 3.5160, kLambda2 = 22.0345;

TEST(Campbell, AtRestBothFamiliesAreTheCantileverFrequencies) {
    for (const std::vector<double>& f : {flap(0), lag(0)}) {
        EXPECT_NEAR(f[0] / kLambda1, 1, 2e-5);
        EXPECT_NEAR(f[1] / kLambda2, 1, 3e-4);  // Craig-Bampton, 4 modes, 16 elements
    }
}

TEST(Campbell, SouthwellCoefficientsAtSmallSpin) {
    // omega^2 = omega_0^2 + S Omega^2 + O(Omega^4): S = 1.193 flap, 1.193 - 1 lag.
    const double delta = 0.25;
    const double flap0 = flap(0)[0], lag0 = lag(0)[0];
    EXPECT_NEAR((std::pow(flap(delta)[0], 2) - flap0 * flap0) / (delta * delta), 1.193, 2e-3);
    EXPECT_NEAR((std::pow(lag(delta)[0], 2) - lag0 * lag0) / (delta * delta), 0.193, 2e-3);
}

TEST(Campbell, LagSquaredIsFlapSquaredMinusSpinSquared) {
    // For the uniform inextensible beam on a zero-radius hub the in-plane operator is the
    // out-of-plane one minus Omega^2 (the centrifugal softening of in-plane motion), exactly.
    for (double delta : {3.0, 12.0}) {
        const double f = flap(delta)[0], l = lag(delta)[0];
        EXPECT_NEAR(l * l / (f * f - delta * delta), 1, 2e-4) << "delta " << delta;
    }
}

TEST(Campbell, FlapMatchesWrightEtAlAtHighSpin) {
    // Wright, Smith, Thresher, Wang (1982): lambda_1 = 13.1702 at delta = 12.
    EXPECT_NEAR(flap(12)[0] / 13.1702, 1, 1e-3);
}

TEST(Campbell, TwoBeamsInSeriesAgreeWithOne) {
    CampbellOptions two;
    two.beams = 2, two.modes = 2, two.elements = 8;
    for (double delta : {0.0, 6.0}) {
        const std::vector<double> f1 = flap(delta), f2 = flap(delta, two);
        const std::vector<double> l1 = lag(delta), l2 = lag(delta, two);
        for (int mode = 0; mode < 2; ++mode) {
            EXPECT_NEAR(f2[mode] / f1[mode], 1, 1e-3) << "flap " << mode << " delta " << delta;
            EXPECT_NEAR(l2[mode] / l1[mode], 1, 1e-3) << "lag " << mode << " delta " << delta;
        }
    }
}

TEST(Campbell, RejectsBadOptions) {
    CampbellOptions o;
    o.beams = 0;
    EXPECT_THROW(flap(1, o), std::invalid_argument);
    o = CampbellOptions();
    o.modes = 1;
    EXPECT_THROW(lag(1, o), std::invalid_argument);
}

}  // namespace
