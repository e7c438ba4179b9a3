#include "CantileverModes.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace flexbeam {
namespace model {
namespace {

/** The static twist of the clamped-free beam under a unit torque at its tip, over the mesh's
free coordinates (zero where the beam has no torsion: a section without polar inertia leaves it
massless, and then it is not kept), mass-normalized. By Maxwell-Betti its tip value is the tip
twist's influence function, so as a Ritz shape it gives the exact quasi-static tip twist of the
discretized beam under any distributed torque (docs/options.md §2). */
void appendTipTorqueTwistShape(const FiniteElementMesh& mesh, const std::vector<int>& modal,
                               SelectedModes& modes) {
    const int N = mesh.getNumFreeDofs(), d = mesh.getNumDofsPerNode();
    const int tipTwist = N - d + 3;  // the tip node's phi (FiniteElementMesh's node layout)
    Eigen::VectorXd torque = Eigen::VectorXd::Zero(int(modal.size()));
    for (int a = 0; a < int(modal.size()); ++a)
        if (modal[a] == tipTwist) torque(a) = 1;
    const Eigen::VectorXd xm =
        principalSubmatrix(mesh.getStiffnessMatrix(), modal).llt().solve(torque);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(N);
    for (int a = 0; a < int(modal.size()); ++a) x(modal[a]) = xm(a);
    const double mass = x.dot(mesh.getMassMatrix() * x);
    if (!(mass > 1e-12 * x.squaredNorm() * mesh.getMassMatrix().diagonal().maxCoeff()))
        return;  // no polar inertia: the twist carries no mass
    x /= std::sqrt(mass);
    const double stiffness = x.dot(mesh.getStiffnessMatrix() * x);
    modes.shapes.conservativeResize(N, modes.shapes.cols() + 1);
    modes.shapes.rightCols(1) = x;
    modes.frequencies.conservativeResize(modes.frequencies.size() + 1);
    modes.frequencies(modes.frequencies.size() - 1) = std::sqrt(stiffness);  // Rayleigh's
    modes.families.push_back(ModeFamily::Torsion);
}

}  // namespace

BoundaryFirstBasis reduceCantileverModes(const FiniteElementMesh& mesh,
                                         const ReductionOptions& options) {
    const bool inextensible = options.axial == AxialModel::Inextensible;
    // Every free coordinate moves, the tip's included.
    const std::vector<int> modal = movableCoordinates(mesh, mesh.getNumFreeDofs(), options.axial);
    const int nm = int(modal.size());
    if (options.modeSelection == ModeSelection::Lowest &&
        (options.normalModes < 1 || options.normalModes > nm))
        throw std::invalid_argument(
            "ReductionOptions.normalModes must be in [1, " + std::to_string(nm) +
            "] with ReductionBasis::CantileverModes (its modes are the beam's only coordinates; "
            "a " + std::to_string(mesh.getNumElements()) + "-element mesh" +
            (inextensible ? " without its axial coordinates" : "") + " has " +
            std::to_string(nm) + "); got " + std::to_string(options.normalModes));
    SelectedModes modes = selectNormalModes(mesh, modal, options);
    if (options.modeSelection == ModeSelection::Automatic &&
        mesh.getVariant() == BeamVariant::Spatial)
        appendTipTorqueTwistShape(mesh, modal, modes);
    if (modes.shapes.cols() == 0)  // only a frequency cut-off can select nothing here
        throw std::invalid_argument(
            "ReductionOptions.frequencyCutoff selects no mode; ReductionBasis::CantileverModes "
            "needs at least one (raise frequencyCutoff above the lowest mode's frequency)");
    BoundaryFirstBasis basis;
    basis.numBoundary = 0;
    basis.transformation = modes.shapes;
    basis.normalModeFrequencies = modes.frequencies;
    basis.normalModeFamilies = modes.families;
    projectMeshMatrices(mesh, basis);
    return basis;
}

}  // namespace model
}  // namespace flexbeam
