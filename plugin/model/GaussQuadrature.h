#ifndef FLEXBEAM_MODEL_GAUSS_QUADRATURE_H_
#define FLEXBEAM_MODEL_GAUSS_QUADRATURE_H_

/** @file
Five-point Gauss-Legendre rule on [0, 1]: exact for polynomials of degree <= 9, which covers
every integrand of the model on one element (the highest, in the nested integrals of the
second-order field times a Hermite cubic, is of degree 8; docs/theory.md §5). */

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

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_GAUSS_QUADRATURE_H_
