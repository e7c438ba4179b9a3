#include "FreeTipModes.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "ModalAnalysis.h"

namespace flexbeam {
namespace model {

namespace {

bool isBending(ModeFamily f) { return f == ModeFamily::BendingB2 || f == ModeFamily::BendingB3; }

/** Columns over the free coordinates: the static tip shapes of the axial and torsional tip
coordinates (Craig-Bampton's constraint modes of those coordinates), then the lowest bending
modes of the tip-free beam, two per bending plane first (the tip's displacement and slope in
that plane need two), then the lowest others, nb + k in all (theory §11.1). */
Eigen::MatrixXd spanningShapes(const FiniteElementMesh& mesh, int normalModes,
                               bool inextensible) {
    const int N = mesh.getNumFreeDofs(), d = mesh.getNumDofsPerNode(), ni = N - d;
    const Eigen::MatrixXd& M = mesh.getMassMatrix();
    const Eigen::MatrixXd& K = mesh.getStiffnessMatrix();
    std::vector<int> staticTip;
    std::array<int, 4> tipCoordinatesPerFamily{};
    for (int j = 0; j < d; ++j) {
        const ModeFamily f = familyOfNodalCoordinate(j, d);
        ++tipCoordinatesPerFamily[int(f)];
        if (!isBending(f)) staticTip.push_back(j);
    }
    const int bendingWanted = d - int(staticTip.size()) + normalModes;

    // The tip-free beam's modes, with the axial coordinates held when the axis is inextensible.
    const std::vector<int> modal = movableCoordinates(
        mesh, N, inextensible ? AxialModel::Inextensible : AxialModel::Dynamic);
    const int nm = int(modal.size());
    const Modes free = allModesWithMass(principalSubmatrix(M, modal), principalSubmatrix(K, modal),
                                        "ReductionOptions.normalModes");
    std::vector<Eigen::VectorXd> bending;
    std::vector<ModeFamily> families;
    for (int c = 0; c < free.frequencies.size(); ++c) {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(N);
        for (int a = 0; a < nm; ++a) x(modal[a]) = free.shapes(a, c);
        const ModeFamily f = classifyModeFamily(mesh, x);
        if (isBending(f)) bending.push_back(x), families.push_back(f);
    }
    std::vector<int> chosen;
    std::array<int, 4> taken{};
    for (int c = 0; c < int(bending.size()) && int(chosen.size()) < bendingWanted; ++c) {
        int stillNeeded = 0;  // modes some plane still needs for its tip displacement and slope
        for (int f = 0; f < 4; ++f)
            if (isBending(ModeFamily(f)))
                stillNeeded += std::max(0, tipCoordinatesPerFamily[f] - taken[f]);
        const int f = int(families[c]);
        if (taken[f] < tipCoordinatesPerFamily[f] ||
            int(chosen.size()) + stillNeeded < bendingWanted)
            chosen.push_back(c), ++taken[f];
    }
    if (int(chosen.size()) < bendingWanted) {
        const int available = int(bending.size()) - (d - int(staticTip.size()));
        throw std::invalid_argument(
            "ReductionOptions.normalModes must be in [0, " + std::to_string(std::max(0, available)) +
            "] with ReductionBasis::FreeTipModes (the bending modes of a " +
            std::to_string(mesh.getNumElements()) + "-element mesh beyond the " +
            std::to_string(d - int(staticTip.size())) + " the tip's bending coordinates take); got " +
            std::to_string(normalModes) + ". Use more elements or fewer modes.");
    }

    Eigen::MatrixXd shapes = Eigen::MatrixXd::Zero(N, int(staticTip.size()) + bendingWanted);
    const Eigen::MatrixXd staticShapes =
        -K.topLeftCorner(ni, ni).llt().solve(K.topRightCorner(ni, d));
    int column = 0;
    for (int j : staticTip) {
        shapes.col(column).head(ni) = staticShapes.col(j);
        shapes(ni + j, column++) = 1;
    }
    for (int c : chosen) shapes.col(column++) = bending[c];
    return shapes;
}

/** Whether the tip rows B of the spanning shapes have rank nb, judged on B with its rotation
rows in metres (times the beam's length) and its columns of unit length, so that neither the
units nor the shapes' normalization decide. */
bool hasFullRowRank(const Eigen::MatrixXd& B, const FiniteElementMesh& mesh) {
    const int d = mesh.getNumDofsPerNode();
    Eigen::MatrixXd scaled = B;
    for (int j = 0; j < d; ++j) {
        const bool rotation = d == 3 ? j == 2 : j >= 3;
        if (rotation) scaled.row(j) *= mesh.getLength();
    }
    for (int c = 0; c < scaled.cols(); ++c) {
        const double norm = scaled.col(c).norm();
        if (norm > 0) scaled.col(c) /= norm;
    }
    const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(scaled).singularValues();
    return sigma(d - 1) > 1e-9 * sigma(0);
}

}  // namespace

BoundaryFirstBasis reduceFreeTipModes(const FiniteElementMesh& mesh,
                                      const ReductionOptions& options) {
    // ReductionOptions::validate() holds the combination rules (Lowest only); the count
    // depends on the mesh.
    const int k = options.normalModes;
    if (k < 0 || k > mesh.getNumFreeDofs())  // the latter before any count is formed with it
        throw std::invalid_argument(
            "ReductionOptions.normalModes must be in [0, " + std::to_string(mesh.getNumFreeDofs()) +
            "] (at most the mesh's coordinates) with ReductionBasis::FreeTipModes; got " +
            std::to_string(k) + ". Use more elements or fewer modes.");
    const Eigen::MatrixXd P =
        spanningShapes(mesh, k, options.axial == AxialModel::Inextensible);
    const int N = mesh.getNumFreeDofs(), nb = mesh.getNumDofsPerNode(), n = int(P.cols());

    // The same subspace in Craig-Bampton's layout (theory §11.2): with P's tip rows B (nb x n,
    // full rank), the normal coordinates are the Ritz modes of its part that vanishes at the
    // tip, null(B) = span Y, and the boundary columns X solve B X = I while staying
    // stiffness-orthogonal to it, so the reduced K is block-diagonal as Craig-Bampton's is.
    const Eigen::MatrixXd B = P.bottomRows(nb);
    if (!hasFullRowRank(B, mesh))
        throw std::runtime_error(
            "ReductionBasis::FreeTipModes: the tip-free beam's modes do not span its tip's "
            "coordinates (tip rows of rank below " + std::to_string(nb) +
            "); use ReductionBasis::CraigBampton");
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::MatrixXd Y = svd.matrixV().rightCols(n - nb);
    const Eigen::MatrixXd Kp = P.transpose() * mesh.getStiffnessMatrix() * P;
    const Eigen::MatrixXd Mp = P.transpose() * mesh.getMassMatrix() * P;
    const Eigen::MatrixXd Kyy = Y.transpose() * Kp * Y, Myy = Y.transpose() * Mp * Y;
    const Modes interior = lowestModes(0.5 * (Myy + Myy.transpose()),
                                       0.5 * (Kyy + Kyy.transpose()), n - nb,
                                       "ReductionOptions.normalModes");
    const Eigen::MatrixXd anyX = svd.solve(Eigen::MatrixXd::Identity(nb, nb));
    const Eigen::MatrixXd X = anyX - Y * Kyy.llt().solve(Y.transpose() * Kp * anyX);

    BoundaryFirstBasis basis;
    basis.numBoundary = nb;
    basis.transformation.resize(N, n);
    basis.transformation.leftCols(nb) = P * X;
    basis.transformation.rightCols(n - nb) = P * Y * interior.shapes;
    // B X = I and B Y = 0 up to round-off (checked, since the layout below then promises them
    // exactly and would hide a failed solve).
    const Eigen::MatrixXd tipRows = basis.transformation.bottomRows(nb);
    const double layoutError =
        (tipRows.leftCols(nb) - Eigen::MatrixXd::Identity(nb, nb)).cwiseAbs().maxCoeff() +
        (n > nb ? (B * Y).norm() / B.norm() : 0.0);
    if (!(layoutError < 1e-8))
        throw std::runtime_error(
            "ReductionBasis::FreeTipModes: the tip coordinates could not be separated from the "
            "modes (residual " + std::to_string(layoutError) +
            "); use ReductionBasis::CraigBampton");
    basis.transformation.bottomRows(nb).setZero();
    basis.transformation.bottomLeftCorner(nb, nb).setIdentity();
    basis.normalModeFrequencies = interior.frequencies;
    for (int i = nb; i < n; ++i)
        basis.normalModeFamilies.push_back(classifyModeFamily(mesh, basis.transformation.col(i)));
    projectMeshMatrices(mesh, basis);
    return basis;
}

}  // namespace model
}  // namespace flexbeam
