#ifndef FLEXBEAM_EXAMPLES_STEP_PEAK_H_
#define FLEXBEAM_EXAMPLES_STEP_PEAK_H_

/** @file
The peak of a smooth signal known only at the ends of integrator steps, by value and rate: on
each step [t0, t1] the cubic Hermite interpolant through (y0, y0') and (y1, y1') is the signal to
O(h^4) (h = t1 - t0), and its largest |y| is found in closed form (the roots of its derivative,
a quadratic). The spin-up benchmark observes the tip this way instead of through interpolated
reports (SpinUpRun::observeSteps): in Simbody each interpolated report copies the State, which
costs as much as several derivative evaluations whatever the model. */

#include <cmath>

namespace flexbeam {
namespace examples {

/** A signal's value and rate at time t. */
struct SignalPoint {
    double t, y, rate;
};

/** Where a signal's |y| is largest, and its signed value there. */
struct SignalPeak {
    double t, y;
};

/** The point of largest |y| of the cubic Hermite interpolant through `a` and `b` on
[a.t, b.t] (b.t > a.t; for b.t <= a.t, `b` itself). Exact for a cubic signal. */
inline SignalPeak largestOnStep(const SignalPoint& a, const SignalPoint& b) {
    SignalPeak best{a.t, a.y};
    const auto consider = [&best](double t, double y) {
        if (std::abs(y) > std::abs(best.y)) best = SignalPeak{t, y};
    };
    consider(b.t, b.y);
    const double h = b.t - a.t;
    if (!(h > 0)) return SignalPeak{b.t, b.y};
    // H(s) = y0 + h y0' s + c2 s^2 + c3 s^3 on s = (t - t0) / h in [0, 1].
    const double c1 = h * a.rate;
    const double c2 = 3 * (b.y - a.y) - h * (2 * a.rate + b.rate);
    const double c3 = 2 * (a.y - b.y) + h * (a.rate + b.rate);
    const auto value = [&](double s) { return a.y + s * (c1 + s * (c2 + s * c3)); };
    const auto interior = [&](double s) {
        if (s > 0 && s < 1) consider(a.t + s * h, value(s));
    };
    // H'(s) = c1 + 2 c2 s + 3 c3 s^2 = 0, solved without cancellation.
    const double qa = 3 * c3, qb = 2 * c2, qc = c1;
    if (qa == 0) {
        if (qb != 0) interior(-qc / qb);
        return best;
    }
    const double discriminant = qb * qb - 4 * qa * qc;
    if (discriminant < 0) return best;
    const double q = -0.5 * (qb + std::copysign(std::sqrt(discriminant), qb));
    interior(q / qa);
    if (q != 0) interior(qc / q);
    return best;
}

/** The running peak of a signal observed at step ends (integrateObservingSteps). */
class StepPeakTracker {
public:
    /** Adds the next step end; returns the point of largest |y| on the step it closes (for the
    first point, the point itself). */
    SignalPeak add(const SignalPoint& p) {
        const SignalPeak onStep = started_ ? largestOnStep(last_, p) : SignalPeak{p.t, p.y};
        if (!started_ || std::abs(onStep.y) > std::abs(largest_.y)) largest_ = onStep;
        last_ = p, started_ = true;
        return onStep;
    }
    /** The largest |y| so far and where: {0, 0} before the first point. */
    const SignalPeak& largest() const { return largest_; }

private:
    SignalPoint last_{0, 0, 0};
    SignalPeak largest_{0, 0};
    bool started_ = false;
};

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_STEP_PEAK_H_
