#ifndef FLEXBEAM_SIMBODY_INPUT_BOUNDS_H_
#define FLEXBEAM_SIMBODY_INPUT_BOUNDS_H_

/** @file
The element layer's one test for a number a user gives it (a load, a station, a placement):
finite and within +-ReducedBeam::kMaxMagnitude, the model's own test on Simbody's types. */

#include <Simbody.h>

#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace internal {

inline bool isBounded(double x) { return ReducedBeam::isWithinMagnitude(x); }

inline bool isBounded(const SimTK::Vec3& v) {
    return isBounded(v[0]) && isBounded(v[1]) && isBounded(v[2]);  // NaN fails each test
}

}  // namespace internal
}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_INPUT_BOUNDS_H_
