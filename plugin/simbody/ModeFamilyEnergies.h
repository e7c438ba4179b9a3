#ifndef FLEXBEAM_SIMBODY_MODE_FAMILY_ENERGIES_H_
#define FLEXBEAM_SIMBODY_MODE_FAMILY_ENERGIES_H_

// FlexibleBeam::calcModeFamilyEnergies measured from another beam's frame: what
// FlexibleBeamSeries::classifyModes sums over its beams.

#include <array>
#include <vector>

#include "flexbeam/FlexibleBeam.h"

namespace flexbeam {
namespace internal {

/** The family energies of each mode's motion of `beam`'s sections relative to `root`'s beam
frame R, resolved in R's axes: the beam's own deflection plus the rigid motion of its frame
relative to R (what the beams between R and it carry). Without it an outer beam of a series
counts only its deflection from its own root, and a mode's label changes with the number of
beams (issue #29, item 8). `root` null or `&beam`: FlexibleBeam::calcModeFamilyEnergies. */
std::vector<std::array<double, 4>> calcModeFamilyEnergiesInFrame(
    const FlexibleBeam& beam, const FlexibleBeam* root, const SystemLinearization& linearization,
    const std::vector<SystemMode>& modes);

}  // namespace internal
}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_MODE_FAMILY_ENERGIES_H_
