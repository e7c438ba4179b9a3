#ifndef FLEXBEAM_MODEL_CRAIG_BAMPTON_H_
#define FLEXBEAM_MODEL_CRAIG_BAMPTON_H_

/** @file
Craig-Bampton reduction of the root-clamped mesh (docs/theory.md §4): the boundary is the tip
node, whose coordinates are kept as they are (constraint modes = static response to a unit tip
coordinate with the others held), plus k fixed-interface normal modes (tip also clamped),
mass-normalized. Reduced coordinates qbar = (qbar_b, qbar_n), boundary first. */

#include <Eigen/Dense>
#include <vector>

#include "FiniteElementMesh.h"

namespace flexbeam {
namespace model {

struct CraigBamptonBasis {
    int numBoundary = 0;
    /** N x n: FE free coordinates = transformation * qbar. */
    Eigen::MatrixXd transformation;
    Eigen::MatrixXd mass, stiffness;         ///< reduced, n x n
    Eigen::VectorXd normalModeFrequencies;   ///< fixed-interface modes [rad/s], ascending
    std::vector<ModeFamily> normalModeFamilies;
};

/** The family of a deformation x of the mesh's free coordinates: the one whose coordinates hold
the largest share of its kinetic energy x^T M x (theory §4.3). */
ModeFamily classifyModeFamily(const FiniteElementMesh& mesh, const Eigen::VectorXd& x);

/** The modes `options` selects (normalModes, modeSelection and its parameters). With
AxialModel::Inextensible, the fixed-interface modes are those of the mesh with every axial
coordinate held at zero, so no normal mode has axial content (theory §9); the boundary
coordinates are the same. */
CraigBamptonBasis reduceCraigBampton(const FiniteElementMesh& mesh,
                                     const ReductionOptions& options);
/** The `normalModes` lowest. */
CraigBamptonBasis reduceCraigBampton(const FiniteElementMesh& mesh, int normalModes,
                                     bool inextensible = false);

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_CRAIG_BAMPTON_H_
