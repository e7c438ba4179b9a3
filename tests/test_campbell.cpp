// The Campbell example (examples/campbell) on the library's linearization of the spinning
// Simbody system: one spatial beam whose flap, lag and torsion families are told apart by
// their mode shapes. Cantilever frequencies at rest, Southwell coefficients, the exact lag-flap
// identity of the uniform inextensible beam with zero hub radius, a published value, the
// propeller moment on torsion, beams in series, and the parallel sweep.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "Campbell.h"

namespace {

using flexbeam::examples::calcCampbellDiagram;
using flexbeam::examples::calcCampbellPoint;
using flexbeam::examples::campbellSection;
using flexbeam::examples::CampbellOptions;
using flexbeam::examples::CampbellPoint;

// (beta_i L)^2 of the clamped-free Euler-Bernoulli beam.
const double kLambda1 = 3.5160, kLambda2 = 22.0345;

TEST(Campbell, AtRestBothBendingFamiliesAreTheCantileverFrequencies) {
    const CampbellPoint p = calcCampbellPoint(0, CampbellOptions());
    for (const std::vector<double>& f : {p.flap, p.lag}) {
        ASSERT_GE(f.size(), 2u);
        // Rotary inertia (rho I3 = 1e-5 for lag) lowers lambda_1 by about 1e-5.
        EXPECT_NEAR(f[0] / kLambda1, 1, 3e-5);
        EXPECT_NEAR(f[1] / kLambda2, 1, 3e-4);  // Craig-Bampton, 4 modes, 16 elements
    }
    // Torsion of the clamped-free shaft: (pi / 2) sqrt(GJ / (rho Ip)), 4 torsion modes kept.
    const flexbeam::BeamSection s = campbellSection();
    ASSERT_GE(p.torsion.size(), 1u);
    EXPECT_NEAR(p.torsion[0] / (2 * std::atan(1.0) *
                                std::sqrt(s.torsionalStiffness / s.getPolarRotaryInertia())),
                1, 1e-3);
    EXPECT_TRUE(p.axial.empty());  // inextensible
}

TEST(Campbell, SouthwellCoefficientsAtSmallSpin) {
    // omega^2 = omega_0^2 + S Omega^2 + O(Omega^4): S = 1.193 flap, 1.193 - 1 lag.
    const double delta = 0.25;
    const CampbellPoint rest = calcCampbellPoint(0, CampbellOptions());
    const CampbellPoint spun = calcCampbellPoint(delta, CampbellOptions());
    EXPECT_NEAR((std::pow(spun.flap[0], 2) - std::pow(rest.flap[0], 2)) / (delta * delta), 1.193,
                2e-3);
    EXPECT_NEAR((std::pow(spun.lag[0], 2) - std::pow(rest.lag[0], 2)) / (delta * delta), 0.193,
                2e-3);
}

TEST(Campbell, LagSquaredIsFlapSquaredMinusSpinSquared) {
    // For the uniform inextensible beam on a zero-radius hub the in-plane operator is the
    // out-of-plane one minus Omega^2 (the centrifugal softening of in-plane motion), exactly
    // with equal bending stiffnesses; the rotary inertias differ by 1e-5 rho A L^2.
    for (double delta : {3.0, 12.0}) {
        const CampbellPoint p = calcCampbellPoint(delta, CampbellOptions());
        const double f = p.flap[0], l = p.lag[0];
        EXPECT_NEAR(l * l / (f * f - delta * delta), 1, 2e-4) << "delta " << delta;
    }
}

TEST(Campbell, FlapMatchesWrightEtAlAtHighSpin) {
    // Wright, Smith, Thresher, Wang (1982): lambda_1 = 13.1702 at delta = 12.
    EXPECT_NEAR(calcCampbellPoint(12, CampbellOptions()).flap[0] / 13.1702, 1, 1e-3);
}

TEST(Campbell, TorsionStiffensByThePropellerMoment) {
    // A section twisted by phi in a frame spinning at Omega about b3 feels the moment
    // -Omega^2 (rho I3 - rho I2) phi about its axis: omega_t^2 = omega_t0^2
    // + Omega^2 (I3 - I2) / (I2 + I3), exactly for the uniform beam (the moment has the
    // torsional inertia's distribution, so every discretization keeps it exact).
    const flexbeam::BeamSection s = campbellSection();
    const double ratio = (s.rotaryInertia3 - s.rotaryInertia2) / s.getPolarRotaryInertia();
    const double rest = calcCampbellPoint(0, CampbellOptions()).torsion[0];
    for (double delta : {6.0, 12.0}) {
        const double spun = calcCampbellPoint(delta, CampbellOptions()).torsion[0];
        EXPECT_NEAR((spun * spun - rest * rest) / (delta * delta * ratio), 1, 1e-4)
            << "delta " << delta;
    }
}

TEST(Campbell, TwoBeamsInSeriesAgreeWithOne) {
    CampbellOptions two;
    two.beams = 2, two.bendingModes = 2, two.torsionModes = 1, two.elements = 8;
    for (double delta : {0.0, 6.0}) {
        const CampbellPoint p1 = calcCampbellPoint(delta, CampbellOptions());
        const CampbellPoint p2 = calcCampbellPoint(delta, two);
        for (int mode = 0; mode < 2; ++mode) {
            EXPECT_NEAR(p2.flap[mode] / p1.flap[mode], 1, 1e-3) << "flap " << mode << " delta " << delta;
            EXPECT_NEAR(p2.lag[mode] / p1.lag[mode], 1, 1e-3) << "lag " << mode << " delta " << delta;
        }
        EXPECT_NEAR(p2.torsion[0] / p1.torsion[0], 1, 1e-3) << "torsion delta " << delta;
    }
}

TEST(Campbell, ParallelSweepGivesBitwiseTheSequentialDiagram) {
    CampbellOptions o;
    o.bendingModes = 2, o.torsionModes = 1, o.elements = 8;
    const std::vector<double> spins = {0, 3, 6, 9, 12};
    o.threads = 1;
    const std::vector<CampbellPoint> sequential = calcCampbellDiagram(spins, o);
    o.threads = 3;
    const std::vector<CampbellPoint> parallel = calcCampbellDiagram(spins, o);
    ASSERT_EQ(parallel.size(), spins.size());
    for (std::size_t i = 0; i < spins.size(); ++i) {
        EXPECT_EQ(parallel[i].spin, spins[i]);
        EXPECT_EQ(parallel[i].flap, sequential[i].flap) << "delta " << spins[i];
        EXPECT_EQ(parallel[i].lag, sequential[i].lag) << "delta " << spins[i];
        EXPECT_EQ(parallel[i].torsion, sequential[i].torsion) << "delta " << spins[i];
    }
}

TEST(Campbell, DynamicAxisFindsTheAxialFamilyAndSoftensLag) {
    CampbellOptions dynamic;
    dynamic.axial = flexbeam::AxialModel::Dynamic;
    const CampbellPoint d = calcCampbellPoint(12, dynamic);
    const CampbellPoint i = calcCampbellPoint(12, CampbellOptions());
    ASSERT_FALSE(d.axial.empty());
    // The axial frequency of the clamped-free bar, (pi / 2) sqrt(EA / rho A) = 497, stiffened
    // slightly by the spin.
    EXPECT_NEAR(d.axial[0] / (2 * std::atan(1.0) * std::sqrt(1e5)), 1, 2e-2);
    // The centrifugal stretch, of relative order rho A Omega^2 L^2 / EA = 1.44e-3, moves both
    // families by about that much; lag, in the plane, also couples to the axial motion by
    // Coriolis, so it moves more. Both are lowered.
    const double stretch = 144 / 1e5;
    EXPECT_LT(d.flap[0], i.flap[0]);
    EXPECT_LT(1 - d.flap[0] / i.flap[0], stretch);
    EXPECT_LT(d.lag[0], i.lag[0]);
    EXPECT_GT(1 - d.lag[0] / i.lag[0], 1 - d.flap[0] / i.flap[0]);
    EXPECT_LT(1 - d.lag[0] / i.lag[0], 10 * stretch);
}

TEST(Campbell, RejectsBadOptions) {
    CampbellOptions o;
    o.beams = 0;
    EXPECT_THROW(calcCampbellPoint(1, o), std::invalid_argument);
    o = CampbellOptions();
    o.bendingModes = 1;
    EXPECT_THROW(calcCampbellPoint(1, o), std::invalid_argument);
    o = CampbellOptions();
    o.threads = -1;
    EXPECT_THROW(calcCampbellDiagram({1.0}, o), std::invalid_argument);
}

}  // namespace
