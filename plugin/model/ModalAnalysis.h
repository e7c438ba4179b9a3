#ifndef FLEXBEAM_MODEL_MODAL_ANALYSIS_H_
#define FLEXBEAM_MODEL_MODAL_ANALYSIS_H_

/** @file
Lowest modes of K x = omega^2 M x with K symmetric positive definite and M symmetric positive
semi-definite. M may be singular (a beam without rotary inertia has massless twist and slope
coordinates), so the problem is solved in the inverted form M x = mu K x, mu = 1/omega^2, which
only needs K to be definite; massless directions come out with mu = 0 (infinite frequency). */

#include <Eigen/Dense>

namespace flexbeam {
namespace model {

struct Modes {
    Eigen::VectorXd frequencies;  ///< circular frequencies [rad/s], ascending
    Eigen::MatrixXd shapes;       ///< columns mass-normalized: x^T M x = 1
};

/** The `count` lowest modes. Throws std::invalid_argument when fewer than `count` directions
carry mass, naming `what` (e.g. "ReductionOptions.normalModes"). */
Modes lowestModes(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, int count,
                  const char* what);
/** Every mode that carries mass, lowest first. */
Modes allModesWithMass(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, const char* what);

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_MODAL_ANALYSIS_H_
