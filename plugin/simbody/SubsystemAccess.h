#ifndef FLEXBEAM_SIMBODY_SUBSYSTEM_ACCESS_H_
#define FLEXBEAM_SIMBODY_SUBSYSTEM_ACCESS_H_

/** @file
The library's way into a FlexibleBeamSubsystem's implementation. The public handle keeps its
Guts private, as Simbody's handles keep their reps; the beam handles, the statics solver and the
tests of the coupling (which adopt elements of their own, tests/SliderElement.h) go through
here. Not installed. */

#include "FlexibleBeamSubsystemGuts.h"

namespace flexbeam {
namespace internal {

class SubsystemAccess {
public:
    static const FlexibleBeamSubsystem::Guts& getGuts(const FlexibleBeamSubsystem& beams) {
        return beams.getGuts();
    }
    static FlexibleBeamSubsystem::Guts& updGuts(FlexibleBeamSubsystem& beams) {
        return beams.updGuts();
    }
    using JointSolve = FlexibleBeamSubsystem::Guts::JointSolve;
};

}  // namespace internal
}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_SUBSYSTEM_ACCESS_H_
