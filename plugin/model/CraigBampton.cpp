#include "CraigBampton.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "ModalAnalysis.h"

namespace flexbeam {
namespace model {

CraigBamptonBasis reduceCraigBampton(const FiniteElementMesh& mesh, int normalModes,
                                     bool inextensible) {
    const int N = mesh.getNumFreeDofs();
    const std::vector<int> boundary = mesh.getTipDofs();
    const int nb = int(boundary.size()), ni = N - nb;
    // Interior coordinates the normal modes may use: all, or all but the axial ones (the first
    // coordinate of every node).
    std::vector<int> modal;
    for (int i = 0; i < ni; ++i)
        if (!inextensible || i % mesh.getNumDofsPerNode() != 0) modal.push_back(i);
    const int nm = int(modal.size());
    if (normalModes < 0 || normalModes > nm)
        throw std::invalid_argument(
            "ReductionOptions.normalModes must be in [0, " + std::to_string(nm) +
            "] (interior coordinates of a " + std::to_string(mesh.getNumElements()) +
            "-element mesh" + (inextensible ? " without its axial ones" : "") + "); got " +
            std::to_string(normalModes) +
            ". Use more elements or fewer modes.");

    // The tip node is the last block of the free coordinates: interior = [0, ni).
    const Eigen::MatrixXd& M = mesh.getMassMatrix();
    const Eigen::MatrixXd& K = mesh.getStiffnessMatrix();
    const Eigen::MatrixXd Kii = K.topLeftCorner(ni, ni), Kib = K.topRightCorner(ni, nb);

    CraigBamptonBasis basis;
    basis.numBoundary = nb;
    const int n = nb + normalModes;
    basis.transformation.setZero(N, n);
    basis.transformation.bottomLeftCorner(nb, nb).setIdentity();
    if (ni > 0) {
        basis.transformation.topLeftCorner(ni, nb) = -Kii.llt().solve(Kib);  // constraint modes
        Eigen::MatrixXd Mmm(nm, nm), Kmm(nm, nm);
        for (int a = 0; a < nm; ++a)
            for (int b = 0; b < nm; ++b) {
                Mmm(a, b) = M(modal[a], modal[b]);
                Kmm(a, b) = K(modal[a], modal[b]);
            }
        const Modes fixedInterface = lowestModes(Mmm, Kmm, normalModes, "ReductionOptions.normalModes");
        for (int a = 0; a < nm; ++a)
            basis.transformation.block(modal[a], nb, 1, normalModes) = fixedInterface.shapes.row(a);
        basis.normalModeFrequencies = fixedInterface.frequencies;
    }
    const Eigen::MatrixXd& T = basis.transformation;
    basis.mass = T.transpose() * M * T;
    basis.stiffness = T.transpose() * K * T;
    // Symmetrize away round-off so downstream Cholesky and eigen solvers see exact symmetry.
    basis.mass = 0.5 * (basis.mass + basis.mass.transpose()).eval();
    basis.stiffness = 0.5 * (basis.stiffness + basis.stiffness.transpose()).eval();
    return basis;
}

}  // namespace model
}  // namespace flexbeam
