// The spatial benchmark (benchmarks/SpatialBladeSpinUp.h) checked before it is trusted: the
// native Gimbal chain converges as 1/N^2 (the assumption behind its Richardson reference), and
// one FlexBeam agrees with the extrapolated chain, an independent discretization of the same
// pitched, spinning, gravity-loaded blade built from Simbody's own bodies and springs.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "SpatialBladeSpinUp.h"
#include "TimeHistory.h"

namespace flexbeam {
namespace {

using benchmarks::SpatialBladeOptions;
using benchmarks::SpatialBladeResult;

SpatialBladeResult run(int segments, int beams = 1) {
    SpatialBladeOptions o;
    o.segments = segments, o.beams = beams, o.modes = 2;
    o.run.duration = 0.3;  // the first swing, which holds the run's largest excursions
    return benchmarks::runSpatialBladeSpinUp(o);
}

TEST(SpatialBlade, ChainConvergesAsOneOverNSquaredAndFlexBeamMatchesItsLimit) {
    const SpatialBladeResult c4 = run(4), c8 = run(8), c16 = run(16);
    const double flapRatio = (c4.maxFlap - c8.maxFlap) / (c8.maxFlap - c16.maxFlap);
    const double lagRatio = (c4.maxLag - c8.maxLag) / (c8.maxLag - c16.maxLag);
    EXPECT_NEAR(flapRatio, 4, 1) << "flap";
    EXPECT_NEAR(lagRatio, 4, 1) << "lag";
    const double flap = (16 * 16 * c16.maxFlap - 8 * 8 * c8.maxFlap) / (16 * 16 - 8 * 8);
    const double lag = (16 * 16 * c16.maxLag - 8 * 8 * c8.maxLag) / (16 * 16 - 8 * 8);
    const SpatialBladeResult beam = run(0);
    EXPECT_NEAR(beam.maxFlap / flap, 1, 3e-3);
    EXPECT_NEAR(beam.maxLag / lag, 1, 3e-3);
    // The 16-segment chain itself is much further off than the beam (it is what is replaced).
    EXPECT_GT(std::abs(c16.maxFlap / flap - 1), 2 * std::abs(beam.maxFlap / flap - 1));
}

TEST(SpatialBlade, ObservingTheStepsFindsThePeaksOfTheReports) {
    // The same integration observed at 5 ms reports and at the integrator's steps (the peaks
    // interpolated between them): the step observer sees at least the sampled peaks and differs
    // from them by no more than the reports' sampling error, (omega dt / 2)^2 / 2 ~ 2e-3 for the
    // 26 rad/s first flap mode.
    SpatialBladeOptions o;
    o.run.duration = 0.3;
    const SpatialBladeResult reported = benchmarks::runSpatialBladeSpinUp(o);
    o.run.observeSteps = true;
    const SpatialBladeResult observed = benchmarks::runSpatialBladeSpinUp(o);
    for (const auto& peaks : {std::make_pair(observed.maxFlap, reported.maxFlap),
                              std::make_pair(observed.maxLag, reported.maxLag)}) {
        EXPECT_GE(std::abs(peaks.first), std::abs(peaks.second) * (1 - 1e-6));
        EXPECT_NEAR(peaks.first / peaks.second, 1, 2e-3);
    }
    EXPECT_NEAR(observed.timeOfMaxFlap, reported.timeOfMaxFlap, 0.005);
}

TEST(SpatialBlade, CantileverModesPerFamilyKeepTheTorsionModeTheLowestLeaveOut) {
    // The benchmark's 'cantilever+torsion' rows: the lowest three cantilever modes (two flap,
    // one lag) hold no torsion; with 1 lag, 2 flap and 1 torsion mode chosen per family, the
    // fastest is the blade's first torsion mode ((pi / 2L) sqrt(GJ / rho I_p) = 939 rad/s with
    // the section's Saint-Venant J; the Lowest selection's fourth is the third flap mode, 454),
    // and the peaks stay with the three-mode beam's (the twist moves them little).
    SpatialBladeOptions o;
    o.basis = ReductionBasis::CantileverModes, o.run.duration = 0.3, o.modes = 3;
    const SpatialBladeResult lowest = benchmarks::runSpatialBladeSpinUp(o);
    o.modes = 4;
    const SpatialBladeResult lowestFour = benchmarks::runSpatialBladeSpinUp(o);
    o.modeSelection = ModeSelection::PerFamily, o.modesPerFamily = {0, 1, 2, 1};
    const SpatialBladeResult twisting = benchmarks::runSpatialBladeSpinUp(o);
    EXPECT_NEAR(lowest.fastestBeamFrequency, 258, 5);
    EXPECT_NEAR(lowestFour.fastestBeamFrequency, 454, 10);
    EXPECT_NEAR(twisting.fastestBeamFrequency, 939, 10);
    EXPECT_EQ(twisting.states, lowestFour.states);
    EXPECT_NEAR(twisting.maxFlap / lowest.maxFlap, 1, 2e-3);
    EXPECT_NEAR(twisting.maxLag / lowest.maxLag, 1, 2e-3);
    EXPECT_NE(twisting.maxLag, lowest.maxLag);
}

TEST(SpatialBlade, TheTipTwistIsTheSameQuantityInBothModels) {
    // The benchmark's twist score compares FlexBeam's calcTipTwist with the chain's last
    // segment's rotation about the pitched root axis: both start at 0, and over the first swing
    // one beam follows the 16-segment chain (a sign, frame or axis mix-up would not), its
    // history at the 5 ms reports, whether reported or observed at the steps and interpolated.
    SpatialBladeOptions o;
    o.run.duration = 0.3;
    const SpatialBladeResult reported = benchmarks::runSpatialBladeSpinUp(o);
    o.run.observeSteps = true;
    const SpatialBladeResult observed = benchmarks::runSpatialBladeSpinUp(o);
    o.segments = 16;
    const SpatialBladeResult chain = benchmarks::runSpatialBladeSpinUp(o);
    ASSERT_EQ(reported.tipTwist.size(), 61u);
    ASSERT_EQ(observed.tipTwist.size(), 61u);
    ASSERT_EQ(chain.tipTwist.size(), 61u);
    EXPECT_EQ(reported.tipTwist[0], 0);
    EXPECT_EQ(chain.tipTwist[0], 0);
    double largest = 0;
    for (double x : chain.tipTwist) largest = std::max(largest, std::abs(x));
    EXPECT_GT(largest, 1e-4);  // about 0.3 mrad in the first swing
    // The step ends interpolated by cubics agree with the integrator's own reports (4e-6 when
    // measured) far inside the twist's errors below.
    EXPECT_LT(benchmarks::relativeRms(observed.tipTwist, reported.tipTwist), 1e-4);
    // The beam against the 16-segment chain (about 10 % when measured: the chain's own error
    // is part of it), and against the chain's twist negated, three times further at least.
    const double error = benchmarks::relativeRms(reported.tipTwist, chain.tipTwist);
    EXPECT_LT(error, 0.2);
    std::vector<double> negated;
    for (double x : chain.tipTwist) negated.push_back(-x);
    EXPECT_GT(benchmarks::relativeRms(reported.tipTwist, negated), 3 * error);
}

TEST(SpatialBlade, TheLibraryDefaultsRowReadsNoReductionOption) {
    // The benchmark's 'library defaults' row: a default-constructed ReductionOptions, whatever
    // modes, selection and basis the options carry.
    SpatialBladeOptions o;
    o.libraryDefaults = true, o.run.duration = 0.05;
    const SpatialBladeResult defaults = benchmarks::runSpatialBladeSpinUp(o);
    o.modes = 5, o.basis = ReductionBasis::CantileverModes;
    o.modeSelection = ModeSelection::PerFamily, o.modesPerFamily = {0, 1, 2, 2};
    const SpatialBladeResult ignored = benchmarks::runSpatialBladeSpinUp(o);
    EXPECT_EQ(ignored.states, defaults.states);
    EXPECT_EQ(ignored.maxFlap, defaults.maxFlap);
    EXPECT_EQ(ignored.tipTwist, defaults.tipTwist);
    o.libraryDefaults = false;  // and the same options read give another beam
    EXPECT_NE(benchmarks::runSpatialBladeSpinUp(o).states, defaults.states);
}

TEST(SpatialBlade, RejectsBadOptions) {
    SpatialBladeOptions o;
    o.segments = -1;
    EXPECT_THROW(benchmarks::runSpatialBladeSpinUp(o), std::invalid_argument);
    o = SpatialBladeOptions();
    o.run.accuracy = 0;
    EXPECT_THROW(benchmarks::runSpatialBladeSpinUp(o), std::invalid_argument);
    o = SpatialBladeOptions();
    o.modeSelection = ModeSelection::PerFamily, o.modesPerFamily = {0, 1, -1, 0};
    EXPECT_THROW(benchmarks::runSpatialBladeSpinUp(o), std::invalid_argument);
}

}  // namespace
}  // namespace flexbeam
