#ifndef FLEXBEAM_SIMBODY_MODE_AMPLITUDE_H_
#define FLEXBEAM_SIMBODY_MODE_AMPLITUDE_H_

// How far along a mode SystemLinearization::calcModeState may displace a state.

#include <Simbody.h>

#include "flexbeam/FlexibleBeamSubsystem.h"
#include "flexbeam/Linearization.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace internal {

/** Ten validity ranges (ReducedBeam::kMaxTipRotation): a tip section turned further relative to
its root frame is no state of the model (far past where its second-order kinematics hold), and
an integrator released from one creeps on in steps of nanoseconds instead of failing. */
constexpr double kMaxModeTipRotation = 10 * ReducedBeam::kMaxTipRotation;

/** Throws std::invalid_argument, naming the amplitude and the largest this mode takes, when
`displaced` (the linearization state `base` displaced along `mode` by `amplitude`, not yet
projected) turns some element's tip section by more than kMaxModeTipRotation, or cannot be
evaluated while the amplitude is beyond that bound to first order. The bound is
kMaxModeTipRotation over the largest rate of any tip rotation per unit amplitude (central
differences along the mode's real and imaginary parts). */
void checkModeAmplitude(const FlexibleBeamSubsystem& beams, const SimTK::State& base,
                        const SystemMode& mode, double amplitude,
                        const SimTK::State& displaced);

}  // namespace internal
}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_MODE_AMPLITUDE_H_
