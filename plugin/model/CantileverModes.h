#ifndef FLEXBEAM_MODEL_CANTILEVER_MODES_H_
#define FLEXBEAM_MODEL_CANTILEVER_MODES_H_

/** @file
The cantilever-mode reduction (ReductionBasis::CantileverModes, docs/theory.md §12): the lowest
normal modes of the beam with its root clamped and its tip free, and no boundary coordinates.
The tip is then not a coordinate of the model, so no Simbody body rides on it: the classical
floating-frame beam of a free appendage (a blade, an antenna), whose fastest vibration is its
highest mode kept. */

#include "CraigBampton.h"
#include "FiniteElementMesh.h"

namespace flexbeam {
namespace model {

/** A BoundaryFirstBasis with numBoundary = 0: the modes `options` selects (normalModes lowest,
or per family, or below a frequency), at least one, mass-normalized with K = diag(omega^2).
With ModeSelection::Automatic on a spatial beam, the normalModes lowest bending modes and, last,
the static twist shape of a unit tip torque (theory §12.4), mass-normalized, with its Rayleigh
frequency and the Torsion family; M and K are then full.
With AxialModel::Inextensible they are the modes of the mesh with every axial coordinate held,
so none has axial content and no constraint is needed (theory §12.2). Throws
std::invalid_argument naming the option when it selects no mode or more than the mesh has. */
BoundaryFirstBasis reduceCantileverModes(const FiniteElementMesh& mesh,
                                         const ReductionOptions& options);

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_CANTILEVER_MODES_H_
