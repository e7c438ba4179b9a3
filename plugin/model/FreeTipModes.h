#ifndef FLEXBEAM_MODEL_FREE_TIP_MODES_H_
#define FLEXBEAM_MODEL_FREE_TIP_MODES_H_

/** @file
The free-tip reduction (ReductionBasis::FreeTipModes, docs/theory.md §11): the subspace of the
lowest cantilever bending modes and the static axial and torsional tip shapes, written in
Craig-Bampton's layout (tip coordinates first, then shapes that vanish at the tip). */

#include "CraigBampton.h"
#include "FiniteElementMesh.h"

namespace flexbeam {
namespace model {

/** options.normalModes bending modes beyond the two per bending plane the tip needs; with
AxialModel::Inextensible the modes are computed with every axial coordinate held, as
reduceCraigBampton's. Throws std::invalid_argument when the mesh has too few bending modes or
options.modeSelection is not Lowest, std::runtime_error when the modes do not span the tip's
coordinates. */
BoundaryFirstBasis reduceFreeTipModes(const FiniteElementMesh& mesh,
                                      const ReductionOptions& options);

}  // namespace model
}  // namespace flexbeam

#endif  // FLEXBEAM_MODEL_FREE_TIP_MODES_H_
