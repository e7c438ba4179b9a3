#include "AccuracyBands.h"

#include <cmath>
#include <cstdio>

namespace flexbeam {
namespace benchmarks {

double relativeError(const Row& row, double reference) {
    if (row.errorGiven) return row.givenError;
    return std::abs(row.maxDeflection - reference) / std::abs(reference);
}

std::vector<const Row*> refinementsOf(const Row& r, const std::vector<Row>& rows,
                                      double reference) {
    // The worst measured row of a refinement decides: a diverged one, else the largest error.
    const auto worst = [&](int beams, int modes, int segments) {
        const Row* found = nullptr;
        for (const Row& c : rows) {
            if (c.accuracy != 1e-6 || c.beams != beams || c.modes != modes ||
                c.segments != segments || c.family != r.family)
                continue;
            if (!found || (!found->diverged &&
                           (c.diverged || !(relativeError(c, reference) <=
                                            relativeError(*found, reference)))))
                found = &c;
        }
        return found;
    };
    std::vector<const Row*> refined;
    if (r.segments > 0) refined = {worst(0, 0, 2 * r.segments)};
    else refined = {worst(r.beams, r.modes + 1, 0), worst(2 * r.beams, r.modes, 0)};
    if (r.accuracy != 1e-6) refined.push_back(worst(r.beams, r.modes, r.segments));
    return refined;
}

bool convergedWithin(const Row& r, const std::vector<Row>& rows, double reference,
                     double tolerance) {
    // !(error <= tolerance) also refuses a NaN error.
    if (r.diverged || !(relativeError(r, reference) <= tolerance)) return false;
    if (r.beams == 0 && r.segments == 0) return false;  // not a discretization of the beam
    for (const Row* refined : refinementsOf(r, rows, reference))
        if (!refined || refined->diverged || !(relativeError(*refined, reference) <= tolerance))
            return false;
    return true;
}

const Row* cheapestConvergedWithin(const std::vector<Row>& candidates, const std::vector<Row>& all,
                                   double reference, double tolerance) {
    const Row* cheapest = nullptr;
    for (const Row& r : candidates)
        if (convergedWithin(r, all, reference, tolerance) &&
            (!cheapest || r.seconds < cheapest->seconds))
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
                          100 * relativeError(*refined, reference));
        else
            std::snprintf(part, sizeof part, "%d x %d%s %.3f %%", refined->beams, refined->modes,
                          accuracy, 100 * relativeError(*refined, reference));
        text += (text.empty() ? "" : ", ") + std::string(part);
    }
    return text;
}

const Row* cheapestWithin(const std::vector<Row>& rows, double reference, double tolerance) {
    const Row* best = nullptr;
    for (const Row& r : rows)
        if (!r.diverged && relativeError(r, reference) <= tolerance &&
            (!best || r.seconds < best->seconds))
            best = &r;
    return best;
}

}  // namespace benchmarks
}  // namespace flexbeam
