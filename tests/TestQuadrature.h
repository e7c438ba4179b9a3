#ifndef FLEXBEAM_TESTS_TEST_QUADRATURE_H_
#define FLEXBEAM_TESTS_TEST_QUADRATURE_H_

// Gauss-Legendre rules computed by the tests themselves (not the library's table in
// plugin/model/GaussQuadrature.h), so that brute-force integrals do not share its errors.

#include <cmath>
#include <vector>

namespace flexbeam {
namespace test {

struct QuadraturePoint {
    double x, weight;
};

/** n-point Gauss-Legendre rule on [a, b] (exact for degree 2n-1), by Newton's method on P_n. */
inline std::vector<QuadraturePoint> gaussLegendre(int n, double a, double b) {
    std::vector<QuadraturePoint> rule;
    const double pi = std::acos(-1.0);
    for (int i = 0; i < n; ++i) {
        double t = std::cos(pi * (i + 0.75) / (n + 0.5)), derivative = 1;
        for (int iteration = 0; iteration < 100; ++iteration) {
            double previous = 1, legendre = t;  // P_0, P_1
            for (int k = 2; k <= n; ++k) {
                const double next = ((2 * k - 1) * t * legendre - (k - 1) * previous) / k;
                previous = legendre, legendre = next;
            }
            derivative = n * (t * legendre - previous) / (t * t - 1);
            const double step = legendre / derivative;
            t -= step;
            if (std::abs(step) < 1e-16) break;
        }
        const double weight = 2 / ((1 - t * t) * derivative * derivative);
        rule.push_back({a + 0.5 * (b - a) * (1 + t), 0.5 * (b - a) * weight});
    }
    return rule;
}

}  // namespace test
}  // namespace flexbeam

#endif  // FLEXBEAM_TESTS_TEST_QUADRATURE_H_
