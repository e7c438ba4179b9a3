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

/** A reduction basis in Craig-Bampton's layout: the first numBoundary reduced coordinates are
the tip node's FE coordinates (rows of the tip in `transformation` = [I 0]) and the others are
normal coordinates of shapes that vanish at the tip, mass-normalized and stiffness-orthogonal.
reduceCraigBampton and reduceFreeTipModes (FreeTipModes.h) both produce it. */
struct BoundaryFirstBasis {
    int numBoundary = 0;
    /** N x n: FE free coordinates = transformation * qbar. */
    Eigen::MatrixXd transformation;
    Eigen::MatrixXd mass, stiffness;         ///< reduced, n x n
    /** Of the normal coordinates [rad/s], ascending: the fixed-interface modes' frequencies
    (Craig-Bampton) or the Ritz frequencies of the tip-clamped part of the subspace (free tip). */
    Eigen::VectorXd normalModeFrequencies;
    std::vector<ModeFamily> normalModeFamilies;
};

/** The family of nodal coordinate `local` (0 .. dofsPerNode-1): Spatial (u, v, w, phi, theta2,
theta3), Planar (u, v, theta3). */
ModeFamily familyOfNodalCoordinate(int local, int dofsPerNode);

/** The rows and columns `indices` of A (the mesh's matrices with some coordinates held). */
Eigen::MatrixXd principalSubmatrix(const Eigen::MatrixXd& A, const std::vector<int>& indices);

/** Sets basis.mass = T^T M T and basis.stiffness = T^T K T from the mesh (T =
basis.transformation), symmetrized so downstream Cholesky and eigen solvers see exact
symmetry. */
void projectMeshMatrices(const FiniteElementMesh& mesh, BoundaryFirstBasis& basis);

/** The family of a deformation x of the mesh's free coordinates: the one whose coordinates hold
the largest share of its kinetic energy x^T M x (theory §4.3). */
ModeFamily classifyModeFamily(const FiniteElementMesh& mesh, const Eigen::VectorXd& x);

/** The first `count` free coordinates of the mesh that a normal mode may move: all of them, or
with AxialModel::Inextensible all but the axial ones (the first coordinate of every node). */
std::vector<int> movableCoordinates(const FiniteElementMesh& mesh, int count, AxialModel axial);

/** Normal modes chosen from a mesh: shapes as columns over all its free coordinates. */
struct SelectedModes {
    Eigen::MatrixXd shapes;
    Eigen::VectorXd frequencies;  ///< [rad/s]
    std::vector<ModeFamily> families;
};
/** The modes of the mesh with only the free coordinates `modal` moving (the others held at
zero), as `options` selects them (the normalModes lowest, ModeSelection::PerFamily or
BelowFrequency), mass-normalized, in ascending frequency. Throws std::invalid_argument when the
mesh lacks a family's modes. Craig-Bampton's fixed-interface modes and the cantilever modes
(CantileverModes.h) are this with different `modal` sets. */
SelectedModes selectNormalModes(const FiniteElementMesh& mesh, const std::vector<int>& modal,
                                const ReductionOptions& options);

/** The modes `options` selects (normalModes, modeSelection and its parameters). With
AxialModel::Inextensible, the fixed-interface modes are those of the mesh with every axial
coordinate held at zero, so no normal mode has axial content (theory §9); the boundary
coordinates are the same. */
BoundaryFirstBasis reduceCraigBampton(const FiniteElementMesh& mesh,
                                     const ReductionOptions& options);
/** The `normalModes` lowest. */
BoundaryFirstBasis reduceCraigBampton(const FiniteElementMesh& mesh, int normalModes,
                                     bool inextensible = false);

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_CRAIG_BAMPTON_H_
