#ifndef FLEXBEAM_MODEL_GAUSS_QUADRATURE_H_
#define FLEXBEAM_MODEL_GAUSS_QUADRATURE_H_

/** @file
Gauss-Legendre rules on [0, 1]. Five points are exact for polynomials of degree <= 9: the finite
element matrices (degree <= 6) and the nested integrals of the second-order field (degree <= 4).
Six points are exact to degree 11: the inertia invariants, whose highest integrand is the square
of the field's quadratic part, of degree 10 on an element (docs/theory.md §5.3). */

#include <array>
#include <cmath>
#include <vector>

namespace flexbeam {
namespace model {

struct GaussPoint {
    double xi;      ///< abscissa in [0, 1]
    double weight;  ///< weights sum to 1
};

inline const std::array<GaussPoint, 5>& gaussLegendre5() {
    static const std::array<GaussPoint, 5> rule = {{
        {0.5 - 0.5 * 0.9061798459386640, 0.5 * 0.2369268850561891},
        {0.5 - 0.5 * 0.5384693101056831, 0.5 * 0.4786286704993665},
        {0.5, 0.5 * 0.5688888888888889},
        {0.5 + 0.5 * 0.5384693101056831, 0.5 * 0.4786286704993665},
        {0.5 + 0.5 * 0.9061798459386640, 0.5 * 0.2369268850561891},
    }};
    return rule;
}

inline const std::array<GaussPoint, 6>& gaussLegendre6() {
    static const std::array<GaussPoint, 6> rule = {{
        {0.5 - 0.5 * 0.9324695142031521, 0.5 * 0.1713244923791704},
        {0.5 - 0.5 * 0.6612093864662645, 0.5 * 0.3607615730481386},
        {0.5 - 0.5 * 0.2386191860831969, 0.5 * 0.4679139345726910},
        {0.5 + 0.5 * 0.2386191860831969, 0.5 * 0.4679139345726910},
        {0.5 + 0.5 * 0.6612093864662645, 0.5 * 0.3607615730481386},
        {0.5 + 0.5 * 0.9324695142031521, 0.5 * 0.1713244923791704},
    }};
    return rule;
}

/** The `points`-point rule (points >= 1), exact for degree <= 2 points - 1: for integrands of
a degree the fixed rules above do not reach (the higher-order planar field, docs/theory.md
§14). The nodes are the roots of the Legendre polynomial, by Newton's method from Chebyshev
guesses (the recurrence gives P_n and P_n'), to round-off. The tests compute their own rule
(tests/TestQuadrature.h, the same textbook method written separately) so that their brute-force
integrals do not rest on this one. */
inline std::vector<GaussPoint> gaussLegendre(int points) {
    std::vector<GaussPoint> rule(points);
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < points; ++i) {
        double t = std::cos(pi * (i + 0.75) / (points + 0.5)), derivative = 0;
        for (int iteration = 0; iteration < 100; ++iteration) {
            double p0 = 1, p1 = t;  // P_0, P_1; then up to P_n by the three-term recurrence
            for (int k = 2; k <= points; ++k) {
                const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
                p0 = p1, p1 = p2;
            }
            derivative = points * (t * p1 - p0) / (t * t - 1);
            const double step = p1 / derivative;
            t -= step;
            if (std::abs(step) < 1e-16) break;
        }
        // On [0, 1]: xi = (1 - t) / 2 (ascending), weight = 1 / ((1 - t^2) P_n'(t)^2).
        rule[i] = {0.5 * (1 - t), 1 / ((1 - t * t) * derivative * derivative)};
    }
    return rule;
}

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_GAUSS_QUADRATURE_H_
