// The benchmark's choice of a band's cheapest row (benchmarks/AccuracyBands.h): a row counts
// only if its refinements are in the band too, so that the spin-up's one beam without normal
// modes, accurate by a cancellation of errors, cannot win the finer bands; and with runs at
// nearby accuracies, at its typical cost and its worst error, so that one lucky step count
// cannot win a band either.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "AccuracyBands.h"
#include "TimeHistory.h"
#include "Timing.h"

namespace flexbeam {
namespace {

using benchmarks::Row;

const double kReference = -1.0;

Row beam(int beams, int modes, double error, double seconds, double accuracy = 1e-6) {
    Row r;
    r.model = "FlexBeam", r.beams = beams, r.modes = modes, r.accuracy = accuracy;
    r.family = "FlexBeam";
    r.maxDeflection = kReference * (1 + error), r.seconds = seconds;
    return r;
}

/** `r` with runs at 0.95 and 1.05 times its accuracy, of these errors and times. */
Row withNearby(Row r, double error1, double seconds1, double error2, double seconds2) {
    r.nearby.push_back({0.95, 0, seconds1, kReference * (1 + error1), false});
    r.nearby.push_back({1.05, 0, seconds2, kReference * (1 + error2), false});
    return r;
}

Row chain(int segments, double error, double seconds) {
    Row r;
    r.model = "rigid chain", r.segments = segments, r.family = "rigid chain";
    r.maxDeflection = kReference * (1 + error), r.seconds = seconds;
    return r;
}

TEST(AccuracyBands, ACancellationWinsOnlyTheBandItsRefinementsStayIn) {
    // The spin-up's pattern: 1 x 0 is close by luck; its refinements are not.
    const std::vector<Row> rows = {beam(1, 0, 0.0002, 0.05), beam(1, 1, 0.0049, 0.2),
                                   beam(2, 0, 0.0012, 0.5),  beam(2, 1, 0.0015, 1.6),
                                   beam(4, 0, 0.0002, 3.7)};
    EXPECT_EQ(benchmarks::cheapestWithin(rows, kReference, 0.0005), &rows[0]);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), &rows[0]);
    // At 0.2 % its refinement 1 x 1 is out: the cheapest converged row is 2 x 0 (refined by
    // 2 x 1 and 4 x 0, both in).
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.002), &rows[2]);
    // At 0.05 % none has its refinements measured inside the band.
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.0005), nullptr);
}

TEST(AccuracyBands, AFieldBeyondSecondOrderIsRefinedByItsNextOrderAndMesh) {
    // One beam whose field is of order 3 or 4 has no two-beam row; its field's next order and
    // twice its elements stand for twice the beams, beside one more mode.
    const auto higher = [](int modes, int order, double error, double seconds, int elements = 12) {
        Row r = beam(1, modes, error, seconds);
        r.fieldOrder = order, r.elements = elements;
        return r;
    };
    const std::vector<Row> rows = {higher(3, 3, 0.00025, 0.03), higher(4, 3, 0.0004, 0.08),
                                   higher(3, 4, 0.0001, 0.04),  higher(4, 4, 0.00005, 0.09),
                                   higher(3, 5, 0.0001, 0.05),  higher(3, 3, 0.00025, 0.03, 24),
                                   higher(3, 4, 0.0001, 0.04, 24)};
    const std::vector<const Row*> refined = benchmarks::refinementsOf(rows[0], rows, kReference);
    ASSERT_EQ(refined.size(), 3u);
    EXPECT_EQ(refined[0], &rows[1]);  // one more mode, same order
    EXPECT_EQ(refined[1], &rows[2]);  // same modes, the next order
    EXPECT_EQ(refined[2], &rows[5]);  // twice the elements
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.0005), &rows[0]);
    // Order 3's refinement by 4 modes is 0.04 %: out of a 0.03 % band, where order 4 with 3
    // modes (refined by 4 modes, order 5 and 24 elements) wins.
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.0003), &rows[2]);
    // Without its mesh refinement measured, a row cannot win; nor can the highest order.
    std::vector<Row> unrefined(rows.begin(), rows.begin() + 5);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(unrefined, unrefined, kReference, 0.0005),
              nullptr);
    const std::vector<Row> highest = {higher(3, 5, 0.0001, 0.01), higher(4, 5, 0.0001, 0.02),
                                      higher(3, 5, 0.0001, 0.02, 24)};
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(highest, highest, kReference, 0.0005), nullptr);
    // A second-order row is still refined by twice the beams, which is missing here.
    std::vector<Row> withSecond = rows;
    withSecond.push_back(beam(1, 3, 0.0001, 0.01));
    withSecond.push_back(beam(1, 4, 0.0001, 0.02));
    const std::vector<const Row*> second =
        benchmarks::refinementsOf(withSecond[7], withSecond, kReference);
    ASSERT_EQ(second.size(), 2u);
    EXPECT_EQ(second[0], &withSecond[8]);
    EXPECT_EQ(second[1], nullptr);
}

TEST(AccuracyBands, ALooseAccuracyNeedsItsModelAtTheDefaultAccuracy) {
    std::vector<Row> rows = {beam(1, 0, 0.001, 0.01, 1e-4), beam(1, 1, 0.001, 0.2),
                             beam(2, 0, 0.001, 0.5)};
    // Without the same model at 1e-6 the loose row does not count.
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), nullptr);
    rows.push_back(beam(1, 0, 0.001, 0.05));
    const Row* best = benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005);
    ASSERT_NE(best, nullptr);
    EXPECT_EQ(best->accuracy, 1e-4);
    EXPECT_EQ(benchmarks::refinementsOf(*best, rows, kReference).size(), 3u);
}

TEST(AccuracyBands, TheWorstMeasuredRefinementDecides) {
    // Two 2 x 0 rows on either side of the reference: the one farther from the row (-0.1 %) is
    // in the band, the other (+0.3 %) is not, and it decides. A diverged one decides too.
    std::vector<Row> rows = {beam(1, 0, 0.001, 0.05), beam(1, 1, 0.001, 0.2),
                             beam(2, 0, -0.001, 0.5), beam(2, 0, 0.003, 0.4)};
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.002), nullptr);
    rows[3] = beam(2, 0, 0.0, 0.4);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.002), &rows[0]);
    rows[3].diverged = true;
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.002), nullptr);
    // Rows of another family (a linear model, say) refine nothing.
    rows[3] = beam(2, 0, 0.0, 0.4);
    rows[2].family = rows[3].family = "linear";
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.002), nullptr);
}

TEST(AccuracyBands, TheStrictestRefinementIsUsedAndAChainNeedsTwiceItsSegments) {
    // Two measured 2 x 0 rows (two integrators): the worse one decides.
    const std::vector<Row> rows = {beam(1, 0, 0.0, 0.05), beam(1, 1, 0.0, 0.2),
                                   beam(2, 0, 0.001, 0.5), beam(2, 0, 0.004, 0.4),
                                   chain(16, 0.004, 0.5), chain(32, 0.0009, 0.7)};
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.002), nullptr);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), &rows[0]);
    const std::vector<Row> chains = {rows[4], rows[5]};
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(chains, chains, kReference, 0.005), &chains[0]);
    // The finest chain has no refinement measured, so it counts for no band.
    EXPECT_EQ(benchmarks::cheapestConvergedWithin({chains[1]}, chains, kReference, 0.005),
              nullptr);
}

TEST(AccuracyBands, AGivenErrorStandsForTheDeflectionError) {
    // The spatial blade's rows carry their own error (flap and lag against their references).
    std::vector<Row> rows = {chain(16, 0.0, 3.0), chain(32, 0.0, 4.0)};
    rows[0].errorGiven = true, rows[0].givenError = 0.0011;
    rows[1].errorGiven = true, rows[1].givenError = 0.0034;
    EXPECT_DOUBLE_EQ(benchmarks::relativeError(rows[0], kReference), 0.0011);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), &rows[0]);
    // Its refinement's given error (0.34 %), not its deflection (exact), keeps it out at 0.2 %.
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.002), nullptr);
}

TEST(AccuracyBands, ALuckyStepCountDoesNotWinABand) {
    // The spin-up's pattern: two beams in CPodes at 1e-4 take 205 steps, at 0.95e-4 and
    // 1.05e-4 about seven times as many; one beam's setting costs the same at all three.
    const Row lucky = withNearby(beam(2, 0, 0.003, 0.016, 1e-4), 0.001, 0.112, 0.001, 0.097);
    const Row steady = withNearby(beam(1, 0, 0.0002, 0.021), 0.0002, 0.019, 0.0002, 0.021);
    EXPECT_DOUBLE_EQ(benchmarks::typicalSeconds(lucky), 0.097);
    EXPECT_DOUBLE_EQ(benchmarks::typicalAccuracyFactor(lucky), 1.05);
    EXPECT_DOUBLE_EQ(benchmarks::typicalSeconds(steady), 0.021);
    EXPECT_EQ(benchmarks::describeNearbySteps(beam(1, 0, 0, 1)), "-");
    const std::vector<Row> rows = {lucky, steady, beam(2, 0, 0.001, 0.2), beam(2, 1, 0.001, 0.3),
                                   beam(4, 0, 0.0, 0.5), beam(1, 1, 0.001, 0.05)};
    EXPECT_EQ(benchmarks::cheapestWithin(rows, kReference, 0.005), &rows[1]);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), &rows[1]);
    // Without its nearby runs the lucky row is the cheapest, by its own run.
    std::vector<Row> alone = rows;
    alone[0].nearby.clear();
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(alone, alone, kReference, 0.005), &alone[0]);
}

TEST(AccuracyBands, ASettingCountsForABandOnlyIfEveryNearbyRunIsInIt) {
    const Row r = withNearby(beam(1, 0, 0.004, 0.02), 0.003, 0.02, -0.006, 0.02);
    EXPECT_DOUBLE_EQ(benchmarks::relativeError(r, kReference), 0.004);
    EXPECT_NEAR(benchmarks::worstError(r, kReference), 0.006, 1e-15);
    const std::vector<Row> rows = {r, beam(1, 1, 0.001, 0.2), beam(2, 0, 0.001, 0.5)};
    EXPECT_EQ(benchmarks::cheapestWithin(rows, kReference, 0.005), &rows[1]);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), nullptr);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.007), &rows[0]);
    // A refinement's nearby runs count too: its worst error keeps the row out.
    std::vector<Row> refined = {beam(1, 0, 0.001, 0.02), beam(1, 1, 0.001, 0.2),
                                withNearby(beam(2, 0, 0.001, 0.5), 0.001, 0.5, 0.008, 0.5)};
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(refined, refined, kReference, 0.005), nullptr);
    // A diverged nearby run, or one whose error is NaN, passes no band.
    Row diverged = r;
    diverged.nearby[1].diverged = true;
    EXPECT_TRUE(std::isinf(benchmarks::worstError(diverged, kReference)));
    Row nan = r;
    nan.nearby[0].maxDeflection = std::nan("");
    EXPECT_TRUE(std::isnan(benchmarks::worstError(nan, kReference)));
    EXPECT_EQ(benchmarks::cheapestWithin({nan}, kReference, 1.0), nullptr);
}

TEST(AccuracyBands, TheTypicalRunIsTheOneOfMedianTime) {
    Row r = withNearby(beam(1, 0, 0, 0.05), 0, 0.04, 0, 0.09);  // own run in the middle
    r.nearby[0].steps = 1485, r.nearby[1].steps = 1312;
    EXPECT_DOUBLE_EQ(benchmarks::typicalSeconds(r), 0.05);
    EXPECT_DOUBLE_EQ(benchmarks::typicalAccuracyFactor(r), 1.0);
    EXPECT_EQ(benchmarks::describeNearbySteps(r), "1485,1312");
    r.nearby[0].seconds = 0.07;  // now the 0.95 run is the middle one
    EXPECT_DOUBLE_EQ(benchmarks::typicalSeconds(r), 0.07);
    EXPECT_DOUBLE_EQ(benchmarks::typicalAccuracyFactor(r), 0.95);
    // Without nearby runs the row's own run is its typical one.
    EXPECT_DOUBLE_EQ(benchmarks::typicalAccuracyFactor(beam(1, 0, 0, 0.05)), 1.0);
}

TEST(AccuracyBands, AGivenErrorCountsForNearbyRunsToo) {
    // The spatial blade's path: its rows and their nearby runs carry given errors, and their
    // deflections (left at 0 here, against a reference of 0) must not be used.
    std::vector<Row> rows = {chain(16, 0.0, 1.0), chain(32, 0.0, 2.0)};
    for (Row& r : rows) {
        r.maxDeflection = 0, r.errorGiven = true, r.givenError = 0.001;
        r.nearby.push_back({0.95, 0, r.seconds, 0.0, false, 0.004});
        r.nearby.push_back({1.05, 0, r.seconds, 0.0, false, 0.002});
    }
    EXPECT_DOUBLE_EQ(benchmarks::worstError(rows[0], 0.0), 0.004);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, 0.0, 0.005), &rows[0]);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, 0.0, 0.003), nullptr);
    EXPECT_EQ(benchmarks::cheapestWithin(rows, 0.0, 0.003), nullptr);
}

TEST(AccuracyBands, ARefinementWhoseErrorIsNaNIsTheStrictest) {
    // Two measured 2 x 0 rows: one with a NaN peak, one in the band. The NaN one decides,
    // whichever comes first.
    Row nan = beam(2, 0, 0.0, 0.5);
    nan.maxDeflection = std::nan("");
    std::vector<Row> rows = {beam(1, 0, 0.001, 0.05), beam(1, 1, 0.001, 0.2), nan,
                             beam(2, 0, 0.001, 0.4)};
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), nullptr);
    std::swap(rows[2], rows[3]);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), nullptr);
    rows[3] = beam(2, 0, 0.002, 0.5);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), &rows[0]);
}

// The per-evaluation ratios pair the times of one round, so a drift between rounds cancels:
// system 1 is twice system 0 in every round below although its median is not twice the other's
// median taken over different rounds. Fails if the times are reordered before they are paired.
TEST(Timing, RatiosPairTheTimesOfOneRound) {
    const std::vector<std::vector<double>> seconds = {{3, 1, 2}, {6, 2, 4}, {3, 3, 1}};
    const std::vector<double> ratios = benchmarks::medianRatiosToFirst(seconds);
    ASSERT_EQ(ratios.size(), 3u);
    EXPECT_DOUBLE_EQ(ratios[0], 1);
    EXPECT_DOUBLE_EQ(ratios[1], 2);
    EXPECT_DOUBLE_EQ(ratios[2], 1);  // per round 1, 3, 0.5
}

TEST(AccuracyBands, ARequiredErrorOutsideItsToleranceLosesEveryBand) {
    // The spatial blade's rule: the deflection in the band AND the slow twist within 3 %, the
    // worst of the row's runs; the refinements are held to the deflection band only.
    std::vector<Row> rows = {beam(1, 1, 0.001, 0.1), beam(1, 2, 0.001, 0.2),
                             beam(2, 1, 0.001, 0.3), beam(2, 2, 0.001, 0.4),
                             beam(1, 3, 0.001, 0.5), beam(4, 1, 0.001, 0.6)};
    for (Row& r : rows) r.requiredTolerance = 0.03;
    rows[0].requiredError = 0.25, rows[1].requiredError = 0.01, rows[2].requiredError = 0.5;
    EXPECT_FALSE(benchmarks::meetsRequirement(rows[0]));
    EXPECT_TRUE(benchmarks::meetsRequirement(rows[1]));
    // 1 x 1 is the cheapest by its deflection but misses the twist; 1 x 2 (refined by 1 x 3
    // and 2 x 2, both in the band) wins.
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), &rows[1]);
    EXPECT_EQ(benchmarks::cheapestWithin(rows, kReference, 0.005), &rows[1]);
    // A refinement that misses the twist does not stop a row that meets it.
    rows[3].requiredError = 0.9;
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), &rows[1]);
    // A nearby run that misses it does, and so does a NaN.
    Row lucky = withNearby(rows[1], 0.001, 0.2, 0.001, 0.2);
    lucky.nearby[1].requiredError = 0.031;
    EXPECT_NEAR(benchmarks::worstRequiredError(lucky), 0.031, 1e-15);
    EXPECT_FALSE(benchmarks::meetsRequirement(lucky));
    lucky.nearby[1].requiredError = std::nan("");
    EXPECT_TRUE(std::isnan(benchmarks::worstRequiredError(lucky)));
    EXPECT_FALSE(benchmarks::meetsRequirement(lucky));
    rows[1] = lucky;
    rows[3].requiredError = 0.02;
    // 1 x 2 is out now, and so is 2 x 1 (0.5); the next, 2 x 2, has no refinement measured,
    // but by its own errors it is the cheapest.
    EXPECT_EQ(benchmarks::cheapestWithin(rows, kReference, 0.005), &rows[3]);
    EXPECT_EQ(benchmarks::cheapestConvergedWithin(rows, rows, kReference, 0.005), nullptr);
    // Without a tolerance (the planar rows) nothing is required.
    Row planar = beam(1, 1, 0.001, 0.1);
    planar.requiredError = 1e9;
    EXPECT_TRUE(benchmarks::meetsRequirement(planar));
}

TEST(TimeHistory, RichardsonRemovesASecondOrderErrorPointwiseAndTheRatioIsFour) {
    // y_N(t) = g(t) + e(t) / N^2, g a sine plus a slow ramp: the chains' error model.
    const auto g = [](double t) { return 0.02 * std::sin(939 * t) + 0.01 * t; };
    const auto e = [](double t) { return 0.3 * std::cos(26 * t) + 0.1; };
    std::vector<double> y8, y16, y32, exact;
    for (int i = 0; i <= 600; ++i) {
        const double t = 0.005 * i;
        y8.push_back(g(t) + e(t) / 64), y16.push_back(g(t) + e(t) / 256);
        y32.push_back(g(t) + e(t) / 1024), exact.push_back(g(t));
    }
    const std::vector<double> extrapolated = benchmarks::richardsonSecondOrder(y8, y16, 8, 16);
    ASSERT_EQ(extrapolated.size(), exact.size());
    for (std::size_t i = 0; i < exact.size(); ++i) EXPECT_NEAR(extrapolated[i], exact[i], 1e-15);
    EXPECT_NEAR(benchmarks::richardsonSecondOrder(1 + 1.0 / 16, 1 + 1.0 / 64, 4, 8), 1, 1e-15);
    EXPECT_NEAR(benchmarks::convergenceRatio(y8[100], y16[100], y32[100]), 4, 1e-9);
    // A first-order error: ratio 2, and the second-order extrapolation leaves some of it.
    EXPECT_NEAR(benchmarks::convergenceRatio(1 + 1.0 / 8, 1 + 1.0 / 16, 1 + 1.0 / 32), 2, 1e-12);
    EXPECT_GT(std::abs(benchmarks::richardsonSecondOrder(1 + 1.0 / 8, 1 + 1.0 / 16, 8, 16) - 1),
              1e-3);
    EXPECT_THROW(benchmarks::richardsonSecondOrder(y8, std::vector<double>(3), 8, 16),
                 std::invalid_argument);
}

TEST(TimeHistory, ThreeResolutionsRemoveAFirstAndASecondOrderErrorTogether) {
    // y_N = g + e1 / N + e2 / N^2 (the chain's twist): the two-level second-order
    // extrapolation keeps part of e1, the three-level one none, and the ratio is near 2.
    const auto g = [](double t) { return 0.02 * std::sin(939 * t) + 0.01 * t; };
    const auto e1 = [](double t) { return 0.05 * std::cos(26 * t) + 0.02; };
    const auto e2 = [](double t) { return 0.3 * std::sin(5 * t); };
    std::vector<double> y[3], exact;
    for (int i = 0; i <= 600; ++i) {
        const double t = 0.005 * i;
        for (int k = 0; k < 3; ++k) {
            const double n = 8 << k;
            y[k].push_back(g(t) + e1(t) / n + e2(t) / (n * n));
        }
        exact.push_back(g(t));
    }
    const std::vector<double> three = benchmarks::richardsonFirstAndSecondOrder(y[0], y[1], y[2]);
    const std::vector<double> two = benchmarks::richardsonSecondOrder(y[1], y[2], 16, 32);
    ASSERT_EQ(three.size(), exact.size());
    for (std::size_t i = 0; i < exact.size(); ++i) EXPECT_NEAR(three[i], exact[i], 1e-15);
    // (4 y32 - y16) / 3 leaves e1 / 48 of the first-order part: 1.5e-3 at t = 0, where e2 = 0
    // and the ratio is the first order's 2.
    EXPECT_NEAR(two[0] - exact[0], e1(0) / 48, 1e-15);
    EXPECT_NEAR(benchmarks::convergenceRatio(y[0][0], y[1][0], y[2][0]), 2, 1e-9);
    EXPECT_THROW(benchmarks::richardsonFirstAndSecondOrder(y[0], y[1], std::vector<double>(2)),
                 std::invalid_argument);
}

TEST(TimeHistory, ResamplingIsExactForACubicAndCloseForAResolvedSine) {
    // Irregular step ends, as an error-controlled integrator takes them.
    std::vector<double> t = {0};
    for (int i = 1; t.back() < 1; ++i) t.push_back(t.back() + 0.001 * (1 + 0.7 * std::sin(i)));
    const auto cubic = [](double x) { return 2 - x + 3 * x * x - 0.5 * x * x * x; };
    std::vector<double> yc, ys;
    for (double x : t) yc.push_back(cubic(x)), ys.push_back(std::sin(300 * x));
    std::vector<double> times;
    for (int i = 0; i <= 200; ++i) times.push_back(0.005 * i);
    const std::vector<double> c = benchmarks::resampleCubic(t, yc, times);
    const std::vector<double> s = benchmarks::resampleCubic(t, ys, times);
    ASSERT_EQ(c.size(), times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
        EXPECT_NEAR(c[i], cubic(times[i]), 1e-12) << times[i];
        // The samples are at most 1.7 ms apart, omega h <= 0.51: the cubic's error is at most
        // (omega h)^4 / 24 = 2.8e-3 even in an end interval (a straight line's, up to 0.03).
        EXPECT_NEAR(s[i], std::sin(300 * times[i]), 3e-3) << times[i];
    }
    EXPECT_THROW(benchmarks::resampleCubic({0, 1, 1}, {0, 1, 2}, times), std::invalid_argument);
    EXPECT_THROW(benchmarks::resampleCubic({0, 1}, {0}, times), std::invalid_argument);
    // Fewer than four samples: the polynomial through them.
    EXPECT_NEAR(benchmarks::resampleCubic({0, 1}, {1, 3}, {0.25})[0], 1.5, 1e-15);
}

TEST(TimeHistory, TheMovingAverageRemovesAVibrationOfItsWindowAndKeepsASlowRamp) {
    // The benchmark's window: 0.11 s at 5 ms reports, 23 samples.
    EXPECT_EQ(benchmarks::centredWindowSamples(0.11, 0.005), 23);
    EXPECT_EQ(benchmarks::centredWindowSamples(0.001, 0.005), 1);
    EXPECT_THROW(benchmarks::centredWindowSamples(0, 0.005), std::invalid_argument);
    const int window = 23, n = 23 * 26;  // a whole number of the vibration's periods
    const double pi = std::acos(-1.0);
    std::vector<double> ramp, signal;
    for (int k = 0; k < n; ++k) {
        ramp.push_back(0.001 * k);  // the slow part, up to 0.597
        signal.push_back(ramp.back() + 0.1 * std::sin(2 * pi * k / window + 0.3));
    }
    const std::vector<double> smooth = benchmarks::centredMovingAverage(signal, window);
    ASSERT_EQ(smooth.size(), std::size_t(n - window + 1));  // only where the window fits
    for (std::size_t i = 0; i < smooth.size(); ++i)
        EXPECT_NEAR(smooth[i], ramp[i + window / 2], 1e-12) << i;  // centred on i + 11
    EXPECT_TRUE(benchmarks::centredMovingAverage(std::vector<double>(22, 1.0), window).empty());
    EXPECT_THROW(benchmarks::centredMovingAverage(signal, 22), std::invalid_argument);
    EXPECT_THROW(benchmarks::centredMovingAverage(signal, 0), std::invalid_argument);

    // The scores of the ramp plus the vibration against the ramp: the full RMS is the sine's,
    // 0.1 / sqrt(2) of the largest |reference| 0.001 (n - 1); the slow part is exact.
    const benchmarks::HistoryScore score = benchmarks::scoreHistory(signal, ramp, window);
    EXPECT_NEAR(score.full, 0.1 / std::sqrt(2.0) / (0.001 * (n - 1)), 1e-12);
    EXPECT_NEAR(score.slow, 0, 1e-12);
    // Ten per cent too much of the slow part: the slow score is 10 % of the RMS of the
    // smoothed ramp over its largest value, the ramp at the centres 11 .. n - 12.
    std::vector<double> scaled;
    for (int k = 0; k < n; ++k) scaled.push_back(1.1 * ramp[k] + 0.1 * std::sin(2 * pi * k / window));
    double sum = 0;
    for (int k = window / 2; k < n - window / 2; ++k) sum += double(k) * k;
    const double expectedSlow = 0.1 * std::sqrt(sum / (n - window + 1)) / (n - 1 - window / 2);
    EXPECT_NEAR(benchmarks::scoreHistory(scaled, ramp, window).slow, expectedSlow, 1e-12);
    EXPECT_NEAR(expectedSlow, 0.1 / std::sqrt(3.0), 0.003);  // a ramp's RMS over its largest
    EXPECT_THROW(benchmarks::scoreHistory(signal, ramp, n + 1), std::invalid_argument);
    EXPECT_THROW(benchmarks::scoreHistory(signal, std::vector<double>(3), window),
                 std::invalid_argument);
}

TEST(TimeHistory, RelativeRmsHandlesAZeroReferenceAndNaN) {
    EXPECT_NEAR(benchmarks::relativeRms({1, 2, 3}, {1, -4, 3}), std::sqrt(12.0) / 4, 1e-15);
    EXPECT_EQ(benchmarks::relativeRms({0, 0}, {0, 0}), 0);
    EXPECT_TRUE(std::isinf(benchmarks::relativeRms({0, 1e-9}, {0, 0})));
    EXPECT_TRUE(std::isnan(benchmarks::relativeRms({0, std::nan("")}, {1, 1})));
    EXPECT_THROW(benchmarks::relativeRms({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace flexbeam
