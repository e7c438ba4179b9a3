#ifndef FLEXBEAM_EXAMPLES_COMMON_MESHMODES_H_
#define FLEXBEAM_EXAMPLES_COMMON_MESHMODES_H_

/** @file
How many finite elements a beam needs for the normal modes asked on an example's command line,
checked before any work: the library's own refusal comes later, as a run failure naming
ReductionOptions.modesPerFamily instead of the flags. */

#include <algorithm>
#include <string>

#include "CommandLine.h"

namespace flexbeam {
namespace examples {

/** The fewest elements per beam whose mesh has `bendingModes` fixed-interface modes in each
bending family and `torsionModes` in torsion. Both ends of a beam are interfaces, so only its
elements - 1 interior nodes carry modes: 2 (elements - 1) per bending family (a deflection and
a slope at each), elements - 1 in torsion. */
inline int fewestElementsFor(int bendingModes, int torsionModes) {
    return std::max((bendingModes + 1) / 2, torsionModes) + 1;
}

/** Throws a UsageError naming --elements, --modes and --torsion-modes and the least
--elements that works when `elements` is too few for the modes asked. */
inline void requireElementsForModes(int elements, int bendingModes, int torsionModes) {
    const int fewest = fewestElementsFor(bendingModes, torsionModes);
    if (elements >= fewest) return;
    throw UsageError("--modes " + std::to_string(bendingModes) + " and --torsion-modes " +
                     std::to_string(torsionModes) + " need --elements " +
                     std::to_string(fewest) + " or more (a beam of N elements has 2 (N - 1) "
                     "modes per bending family and N - 1 in torsion); got --elements " +
                     std::to_string(elements) + ": give more elements or fewer modes");
}

}  // namespace examples
}  // namespace flexbeam

#endif  // FLEXBEAM_EXAMPLES_COMMON_MESHMODES_H_
