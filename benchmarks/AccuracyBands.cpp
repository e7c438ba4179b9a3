#include "AccuracyBands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "Timing.h"

namespace flexbeam {
namespace benchmarks {

double relativeError(const Row& row, double reference) {
    if (row.errorGiven) return row.givenError;
    return std::abs(row.maxDeflection - reference) / std::abs(reference);
}

double worstError(const Row& row, double reference) {
    const double infinity = std::numeric_limits<double>::infinity();
    double worst = row.diverged ? infinity : relativeError(row, reference);
    for (const NearbyRun& run : row.nearby) {
        const double error =
            run.diverged ? infinity
            : row.errorGiven ? run.givenError
                             : std::abs(run.maxDeflection - reference) / std::abs(reference);
        // std::max would drop a NaN that comes second; keep it, so that no band passes it.
        if (std::isnan(error) || std::isnan(worst)) worst = std::nan("");
        else worst = std::max(worst, error);
    }
    return worst;
}

double worstRequiredError(const Row& row) {
    double worst = row.requiredError;
    for (const NearbyRun& run : row.nearby) {
        if (std::isnan(run.requiredError) || std::isnan(worst)) worst = std::nan("");
        else worst = std::max(worst, run.requiredError);
    }
    return worst;
}

bool meetsRequirement(const Row& row) {
    if (std::isinf(row.requiredTolerance) && row.requiredTolerance > 0) return true;
    return worstRequiredError(row) <= row.requiredTolerance;  // false for a NaN
}

namespace {

/** The row's runs as (seconds, accuracy factor), its own first. */
std::vector<std::pair<double, double>> timedRuns(const Row& row) {
    std::vector<std::pair<double, double>> runs = {{row.seconds, 1.0}};
    for (const NearbyRun& run : row.nearby) runs.push_back({run.seconds, run.accuracyFactor});
    return runs;
}

}  // namespace

double typicalSeconds(const Row& row) {
    std::vector<double> seconds;
    for (const auto& run : timedRuns(row)) seconds.push_back(run.first);
    return median(seconds);
}

double typicalAccuracyFactor(const Row& row) {
    // The run whose time is nearest the median (the median itself for an odd count).
    const double typical = typicalSeconds(row);
    double factor = 1, distance = std::numeric_limits<double>::infinity();
    for (const auto& run : timedRuns(row))
        if (std::abs(run.first - typical) < distance)
            distance = std::abs(run.first - typical), factor = run.second;
    return factor;
}

std::string describeNearbySteps(const Row& row) {
    if (row.nearby.empty()) return "-";
    std::string text;
    for (const NearbyRun& run : row.nearby)
        text += (text.empty() ? "" : ",") + std::to_string(run.steps);
    return text;
}

std::vector<const Row*> refinementsOf(const Row& r, const std::vector<Row>& rows,
                                      double reference) {
    // The worst measured row of a refinement decides: a diverged one or one whose error is NaN
    // (neither passes a band), else the largest worst error.
    const auto failsEveryBand = [&](const Row& c) {
        return c.diverged || std::isnan(worstError(c, reference));
    };
    const auto worst = [&](int beams, int modes, int segments, int fieldOrder, int elements) {
        const Row* found = nullptr;
        for (const Row& c : rows) {
            if (c.accuracy != 1e-6 || c.beams != beams || c.modes != modes ||
                c.segments != segments || c.fieldOrder != fieldOrder ||
                c.elements != elements || c.family != r.family)
                continue;
            if (!found || (!failsEveryBand(*found) &&
                           (failsEveryBand(c) ||
                            worstError(c, reference) > worstError(*found, reference))))
                found = &c;
        }
        return found;
    };
    const int p = r.fieldOrder, e = r.elements, b = r.beams, m = r.modes;
    std::vector<const Row*> refined;
    if (r.segments > 0) refined = {worst(0, 0, 2 * r.segments, p, e)};
    else if (p > 2)
        refined = {worst(b, m + 1, 0, p, e), worst(b, m, 0, p + 1, e), worst(b, m, 0, p, 2 * e)};
    else refined = {worst(b, m + 1, 0, p, e), worst(2 * b, m, 0, p, e)};
    if (r.accuracy != 1e-6) refined.push_back(worst(b, m, r.segments, p, e));
    return refined;
}

bool convergedWithin(const Row& r, const std::vector<Row>& rows, double reference,
                     double tolerance) {
    // !(error <= tolerance) also refuses a NaN error.
    if (r.diverged || !(worstError(r, reference) <= tolerance)) return false;
    if (r.beams == 0 && r.segments == 0) return false;  // not a discretization of the beam
    if (!meetsRequirement(r)) return false;
    for (const Row* refined : refinementsOf(r, rows, reference))
        if (!refined || refined->diverged || !(worstError(*refined, reference) <= tolerance))
            return false;
    return true;
}

const Row* cheapestConvergedWithin(const std::vector<Row>& candidates, const std::vector<Row>& all,
                                   double reference, double tolerance) {
    const Row* cheapest = nullptr;
    for (const Row& r : candidates)
        if (convergedWithin(r, all, reference, tolerance) &&
            (!cheapest || typicalSeconds(r) < typicalSeconds(*cheapest)))
            cheapest = &r;
    return cheapest;
}

std::string describeRefinements(const Row& r, const std::vector<Row>& rows, double reference) {
    std::string text;
    for (const Row* refined : refinementsOf(r, rows, reference)) {
        if (!refined) continue;
        char part[96];
        const char* accuracy = refined->accuracy != r.accuracy ? " at acc 1e-6" : "";
        if (refined->segments > 0)
            std::snprintf(part, sizeof part, "%d segments%s %.3f %%", refined->segments, accuracy,
                          100 * worstError(*refined, reference));
        else if (refined->fieldOrder != r.fieldOrder)
            std::snprintf(part, sizeof part, "%d x %d at field order %d%s %.3f %%", refined->beams,
                          refined->modes, refined->fieldOrder, accuracy,
                          100 * worstError(*refined, reference));
        else if (refined->elements != r.elements)
            std::snprintf(part, sizeof part, "%d x %d with %d elements%s %.3f %%", refined->beams,
                          refined->modes, refined->elements, accuracy,
                          100 * worstError(*refined, reference));
        else
            std::snprintf(part, sizeof part, "%d x %d%s %.3f %%", refined->beams, refined->modes,
                          accuracy, 100 * worstError(*refined, reference));
        text += (text.empty() ? "" : ", ") + std::string(part);
    }
    return text;
}

const Row* cheapestWithin(const std::vector<Row>& rows, double reference, double tolerance) {
    const Row* best = nullptr;
    for (const Row& r : rows)
        if (!r.diverged && worstError(r, reference) <= tolerance && meetsRequirement(r) &&
            (!best || typicalSeconds(r) < typicalSeconds(*best)))
            best = &r;
    return best;
}

}  // namespace benchmarks
}  // namespace flexbeam
