#ifndef FLEXBEAM_MODEL_GAUSS_QUADRATURE_H_
#define FLEXBEAM_MODEL_GAUSS_QUADRATURE_H_

/** @file
Gauss-Legendre rules on [0, 1]. Five points are exact for polynomials of degree <= 9: the finite
element matrices (degree <= 6) and the nested integrals of the second-order field (degree <= 4).
Six points are exact to degree 11: the inertia invariants, whose highest integrand is the square
of the field's quadratic part, of degree 10 on an element (docs/theory.md §5.3). */

#include <array>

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

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_GAUSS_QUADRATURE_H_
