#include "CantileverModes.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace flexbeam {
namespace model {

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
    const SelectedModes modes = selectNormalModes(mesh, modal, options);
    if (modes.shapes.cols() == 0)
        throw std::invalid_argument(
            "ReductionOptions.modeSelection selects no mode; ReductionBasis::CantileverModes "
            "needs at least one (raise modesPerFamily or frequencyCutoff)");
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
