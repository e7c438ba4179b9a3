#include "CraigBampton.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "ModalAnalysis.h"

namespace flexbeam {
namespace model {

namespace {

const char* familyName(ModeFamily f) {
    switch (f) {
        case ModeFamily::Axial: return "Axial";
        case ModeFamily::BendingB2: return "BendingB2";
        case ModeFamily::BendingB3: return "BendingB3";
        case ModeFamily::Torsion: return "Torsion";
    }
    return "?";
}

/** Indices (into `all`, ascending frequency) of the modes `options` selects. */
std::vector<int> selectModes(const std::vector<ModeFamily>& families,
                             const Eigen::VectorXd& frequencies,
                             const ReductionOptions& options) {
    std::vector<int> chosen;
    if (options.modeSelection == ModeSelection::Automatic) {
        // The spatial cantilever-mode beam's bending modes (ReductionOptions.h): the
        // normalModes lowest of either plane; its torsion shape is added by the reduction
        // (CantileverModes.cpp).
        for (int i = 0; i < frequencies.size() && int(chosen.size()) < options.normalModes; ++i)
            if (families[i] == ModeFamily::BendingB2 || families[i] == ModeFamily::BendingB3)
                chosen.push_back(i);
        if (int(chosen.size()) < options.normalModes)
            throw std::invalid_argument(
                "ReductionOptions.normalModes asks for " + std::to_string(options.normalModes) +
                " bending modes; the mesh has only " + std::to_string(chosen.size()) +
                ". Use more elements or fewer modes.");
        return chosen;
    }
    if (options.modeSelection == ModeSelection::BelowFrequency) {
        for (int i = 0; i < frequencies.size(); ++i)
            if (frequencies(i) < options.frequencyCutoff) chosen.push_back(i);
        return chosen;
    }
    std::array<int, 4> wanted = options.modesPerFamily;
    for (int i = 0; i < frequencies.size(); ++i) {
        int& left = wanted[int(families[i])];
        if (left > 0) chosen.push_back(i), --left;
    }
    for (int f = 0; f < 4; ++f)
        if (wanted[f] > 0)
            throw std::invalid_argument(
                "ReductionOptions.modesPerFamily asks for " +
                std::to_string(options.modesPerFamily[f]) + " " +
                familyName(ModeFamily(f)) + " modes; the mesh has only " +
                std::to_string(options.modesPerFamily[f] - wanted[f]) +
                (options.axial == AxialModel::Inextensible && f == 0
                     ? " (an inextensible axis has no axial modes)"
                 : ModeFamily(f) == ModeFamily::Torsion && frequencies.size() > 0 &&
                           wanted[f] == options.modesPerFamily[f]
                     ? ". Its sections have no polar rotary inertia (rotaryInertia2 + "
                       "rotaryInertia3 = 0), so their twist carries no mass and there is no "
                       "torsion mode: give the sections their rotary inertias, or ask for no "
                       "Torsion modes."
                     : ". Use more elements or fewer modes of that family."));
    return chosen;
}

}  // namespace

ModeFamily familyOfNodalCoordinate(int local, int dofsPerNode) {
    if (dofsPerNode == 3) return local == 0 ? ModeFamily::Axial : ModeFamily::BendingB2;
    static const ModeFamily spatial[] = {ModeFamily::Axial,     ModeFamily::BendingB2,
                                         ModeFamily::BendingB3, ModeFamily::Torsion,
                                         ModeFamily::BendingB3, ModeFamily::BendingB2};
    return spatial[local];
}

Eigen::MatrixXd principalSubmatrix(const Eigen::MatrixXd& A, const std::vector<int>& indices) {
    const int n = int(indices.size());
    Eigen::MatrixXd S(n, n);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) S(a, b) = A(indices[a], indices[b]);
    return S;
}

void projectMeshMatrices(const FiniteElementMesh& mesh, BoundaryFirstBasis& basis) {
    const Eigen::MatrixXd& T = basis.transformation;
    basis.mass = T.transpose() * mesh.getMassMatrix() * T;
    basis.stiffness = T.transpose() * mesh.getStiffnessMatrix() * T;
    basis.mass = 0.5 * (basis.mass + basis.mass.transpose()).eval();
    basis.stiffness = 0.5 * (basis.stiffness + basis.stiffness.transpose()).eval();
}

ModeFamily classifyModeFamily(const FiniteElementMesh& mesh, const Eigen::VectorXd& x) {
    const Eigen::VectorXd Mx = mesh.getMassMatrix() * x;
    std::array<double, 4> energy{};
    for (int i = 0; i < x.size(); ++i)
        energy[int(familyOfNodalCoordinate(i % mesh.getNumDofsPerNode(),
                                           mesh.getNumDofsPerNode()))] += x(i) * Mx(i);
    return ModeFamily(std::max_element(energy.begin(), energy.end()) - energy.begin());
}

BoundaryFirstBasis reduceCraigBampton(const FiniteElementMesh& mesh, int normalModes,
                                     bool inextensible) {
    ReductionOptions options = ReductionOptions::paper(mesh.getVariant(), normalModes);
    options.axial = inextensible ? AxialModel::Inextensible : AxialModel::Dynamic;
    return reduceCraigBampton(mesh, options);
}

std::vector<int> movableCoordinates(const FiniteElementMesh& mesh, int count, AxialModel axial) {
    std::vector<int> movable;
    for (int i = 0; i < count; ++i)
        if (axial != AxialModel::Inextensible || i % mesh.getNumDofsPerNode() != 0)
            movable.push_back(i);
    return movable;
}

SelectedModes selectNormalModes(const FiniteElementMesh& mesh, const std::vector<int>& modal,
                                const ReductionOptions& options) {
    const bool lowest = options.modeSelection == ModeSelection::Lowest;
    const int N = mesh.getNumFreeDofs(), nm = int(modal.size());
    SelectedModes selected;
    selected.shapes.resize(N, 0);
    if (nm == 0) {
        if (!lowest && options.modeSelection == ModeSelection::PerFamily)
            selectModes({}, Eigen::VectorXd(), options);  // names the family that cannot be had
        return selected;
    }
    const Eigen::MatrixXd Mmm = principalSubmatrix(mesh.getMassMatrix(), modal);
    const Eigen::MatrixXd Kmm = principalSubmatrix(mesh.getStiffnessMatrix(), modal);
    const Modes modes =
        lowest ? lowestModes(Mmm, Kmm, options.normalModes, "ReductionOptions.normalModes")
               : allModesWithMass(Mmm, Kmm, "ReductionOptions.modeSelection");
    Eigen::MatrixXd all = Eigen::MatrixXd::Zero(N, modes.frequencies.size());
    for (int a = 0; a < nm; ++a) all.row(modal[a]) = modes.shapes.row(a);
    std::vector<ModeFamily> families;
    for (int i = 0; i < all.cols(); ++i) families.push_back(classifyModeFamily(mesh, all.col(i)));
    std::vector<int> chosen(all.cols());
    for (int i = 0; i < int(chosen.size()); ++i) chosen[i] = i;
    if (!lowest) chosen = selectModes(families, modes.frequencies, options);
    selected.shapes.resize(N, int(chosen.size()));
    selected.frequencies.resize(int(chosen.size()));
    for (std::size_t c = 0; c < chosen.size(); ++c) {
        selected.shapes.col(int(c)) = all.col(chosen[c]);
        selected.frequencies(int(c)) = modes.frequencies(chosen[c]);
        selected.families.push_back(families[chosen[c]]);
    }
    return selected;
}

BoundaryFirstBasis reduceCraigBampton(const FiniteElementMesh& mesh,
                                     const ReductionOptions& options) {
    const bool inextensible = options.axial == AxialModel::Inextensible;
    const bool lowest = options.modeSelection == ModeSelection::Lowest;
    const int normalModes = options.normalModes;
    const int N = mesh.getNumFreeDofs();
    const std::vector<int> boundary = mesh.getTipDofs();
    const int nb = int(boundary.size()), ni = N - nb;
    // The interior coordinates (the tip node is the last block of the free coordinates).
    const std::vector<int> modal = movableCoordinates(mesh, ni, options.axial);
    const int nm = int(modal.size());
    if (lowest && (normalModes < 0 || normalModes > nm))
        throw std::invalid_argument(
            "ReductionOptions.normalModes must be in [0, " + std::to_string(nm) +
            "] (interior coordinates of a " + std::to_string(mesh.getNumElements()) +
            "-element mesh" + (inextensible ? " without its axial ones" : "") + "); got " +
            std::to_string(normalModes) +
            ". Use more elements or fewer modes.");

    // The tip node is the last block of the free coordinates: interior = [0, ni). The
    // fixed-interface modes are columns over the free coordinates, zero on the tip.
    const Eigen::MatrixXd& K = mesh.getStiffnessMatrix();
    const SelectedModes fixedInterface = selectNormalModes(mesh, modal, options);
    BoundaryFirstBasis basis;
    basis.numBoundary = nb;
    basis.normalModeFrequencies = fixedInterface.frequencies;
    basis.normalModeFamilies = fixedInterface.families;
    const int n = nb + int(fixedInterface.shapes.cols());
    basis.transformation.setZero(N, n);
    basis.transformation.bottomLeftCorner(nb, nb).setIdentity();
    if (ni > 0) {
        basis.transformation.topLeftCorner(ni, nb) =
            -K.topLeftCorner(ni, ni).llt().solve(K.topRightCorner(ni, nb));  // constraint modes
        basis.transformation.rightCols(n - nb) = fixedInterface.shapes;
    }
    projectMeshMatrices(mesh, basis);
    return basis;
}

}  // namespace model
}  // namespace flexbeam
