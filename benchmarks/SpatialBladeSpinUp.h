#ifndef FLEXBEAM_BENCHMARKS_SPATIAL_BLADE_SPIN_UP_H_
#define FLEXBEAM_BENCHMARKS_SPATIAL_BLADE_SPIN_UP_H_

/** @file
A spatial benchmark in which bending and torsion couple dynamically: a 1 m aluminium blade of
rectangular section (chord 50 mm, thickness 5 mm) pitched 20 degrees about its axis, clamped to
a hub that spins up about the vertical (Ground y) with the profile of eq. 36 (Omega = 10 rad/s
reached at T = 2 s), under gravity, 3 s simulated from rest, undeformed. With the pitch, the
flap (out of the rotation plane) and lag (in it) bending of the blade mix, and the section's
offset of centrifugal load from its principal axes twists it.

Two models of the same mechanics:
- FlexBeam: `beams` spatial beams in series, each reduced with `modes` normal modes;
- the rigid chain a Simbody user would build: N rigid segments on Gimbal (X-Y-Z angle)
  mobilizers, each angle carrying a linear spring, the same trapezoidal rule as the planar chain
  (RigidChainSpinUp.h): GJ/h (torsion), EI2/h and EI3/h (bending about the section axes) at the
  interior joints and twice that at the root, segment inertia that of its piece of beam. Its
  tip station is the end of the last segment.

The output is the tip position in the hub frame: flap (hub z, vertical) and lag (hub y); the
accuracy measures are the largest |flap| and |lag| over the run. The blade, released undeformed
into gravity at t = 0, swings down and vibrates, pitch-coupled in flap, lag and twist, while the
hub spins up; the largest excursions are those of the first swing (t ~ 0.12 s). Peaks later in
the run, of the undamped multi-mode vibration about the stiffened equilibrium, were tried as the
measure and rejected: they do not converge monotonically with the chain's segments (8, 16, 32
segments gave ratios of successive differences of 1.8 and -13 instead of 4), so no reference
could be extrapolated from them.

The tip twist is recorded too: the tip section's rotation relative to the root section's
(pitched) frame as a rotation vector in that frame, its component along the root's axis b1
(FlexibleBeamSeries::calcTipTwist; for the chain, the last segment's frame, which is its end
section's, relative to the pitched root frame on the hub). It is a history at the report times,
not a peak: observed at the integrator's steps (run.observeSteps), it is interpolated at them by
the cubic through the four nearest step ends (resampleCubic, TimeHistory.h). The chain's twist
converges about as 1/N, not 1/N^2 as its deflection does: the spring on a Gimbal's first angle
a holds the joint's rotation-vector twist less b c / 2 (b, c its bending angles; the X-Y-Z
body-fixed angles to second order), an O(h) error in the twist strain, so the benchmark
extrapolates the twist from three chains (richardsonFirstAndSecondOrder, TimeHistory.h). */

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "SpinUp.h"

namespace flexbeam {
namespace benchmarks {

struct SpatialBladeOptions {
    int segments = 0;  ///< > 0: the rigid chain of that many segments; 0: FlexBeam
    int beams = 1;     ///< FlexBeam: beams in series
    int modes = 2;     ///< FlexBeam: normal modes per beam (ModeSelection::Lowest)
    /** FlexBeam: which modes (ReductionOptions::modeSelection). With PerFamily, `modes` is not
    read and every beam keeps modesPerFamily (ModeFamily order: axial, lag along the chord b2,
    flap along the thickness b3, torsion); the blade's axis is inextensible, so no axial. */
    ModeSelection modeSelection = ModeSelection::Lowest;
    std::array<int, 4> modesPerFamily{};
    /** FlexBeam: the reduction basis (FreeTipModes or CantileverModes on the last beam only,
    FlexibleBeamSeries). */
    ReductionBasis basis = ReductionBasis::CraigBampton;
    /** FlexBeam: reduce with a default-constructed ReductionOptions, only its variant set
    (Spatial): whatever the library's defaults are. modes, modeSelection, modesPerFamily and
    basis are then not read. */
    bool libraryDefaults = false;
    /** beta [s]: D = beta K for the beam, c = beta k on every chain spring; 0: undamped. */
    double stiffnessDamping = 0;
    /** 3 s simulated, reported every 5 ms (run.divergenceLimit is not used). */
    examples::SpinUpRun run{"rkmerson", 1e-6, 3.0, 0.005,
                            std::numeric_limits<double>::infinity()};
};

struct SpatialBladeResult {
    /** Signed values of the largest |flap| and |lag| over the run [m], time of the flap's [s]. */
    double maxFlap = 0, timeOfMaxFlap = 0, maxLag = 0;
    int steps = 0, states = 0;
    /** FlexBeam: the fastest vibration of any one beam clamped at its root
    (ReducedBeam::calcClampedFrequencies), which holds an explicit step [rad/s]; 0 for a chain. */
    double fastestBeamFrequency = 0;
    /** The tip twist (file comment) at t = 0, run.reportInterval, 2 run.reportInterval, ... up
    to run.duration [rad]. */
    std::vector<double> tipTwist;
};

/** Runs one model; throws std::invalid_argument naming a bad option. */
SpatialBladeResult runSpatialBladeSpinUp(const SpatialBladeOptions& options);

}  // namespace benchmarks
}  // namespace flexbeam

#endif  // FLEXBEAM_BENCHMARKS_SPATIAL_BLADE_SPIN_UP_H_
