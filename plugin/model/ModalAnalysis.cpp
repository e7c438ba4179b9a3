#include "ModalAnalysis.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace flexbeam {
namespace model {

namespace {

/** The modes of M x = mu K x that carry mass, lowest frequency first (at most `limit`). */
Modes solveModes(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, int count, bool all,
                 const char* what) {
    Modes modes;
    if (!all && count == 0) {
        modes.frequencies.resize(0);
        modes.shapes.resize(M.rows(), 0);
        return modes;
    }
    // M x = mu K x; Eigen returns mu ascending, K-normalized vectors (x^T K x = 1).
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(M, K);
    if (solver.info() != Eigen::Success)
        throw std::runtime_error(std::string(what) +
                                 ": eigenvalue solution failed (stiffness not positive definite)");
    const Eigen::VectorXd& mu = solver.eigenvalues();
    const int n = int(mu.size());
    const double massless = 1e-12 * mu(n - 1);  // relative to the softest mode
    int available = 0;
    while (available < n && mu(n - 1 - available) > massless) ++available;
    if (all) count = available;
    if (count > available)
        throw std::invalid_argument(std::string(what) + " must be <= " +
                                    std::to_string(available) +
                                    " (the mesh's coordinates that carry mass); got " +
                                    std::to_string(count) +
                                    ". Use more elements or fewer modes.");
    modes.frequencies.resize(count);
    modes.shapes.resize(M.rows(), count);
    for (int i = 0; i < count; ++i) {
        const int k = n - 1 - i;
        modes.frequencies(i) = 1 / std::sqrt(mu(k));
        // x^T M x = mu for a K-normalized vector: scale to unit modal mass.
        modes.shapes.col(i) = solver.eigenvectors().col(k) / std::sqrt(mu(k));
    }
    return modes;
}

}  // namespace

Modes lowestModes(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, int count,
                  const char* what) {
    return solveModes(M, K, count, /*all*/ false, what);
}

Modes allModesWithMass(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, const char* what) {
    return solveModes(M, K, 0, /*all*/ true, what);
}

}  // namespace model
}  // namespace flexbeam
