#ifndef FLEXBEAM_BENCHMARKS_RIGID_CHAIN_SPINUP_H_
#define FLEXBEAM_BENCHMARKS_RIGID_CHAIN_SPINUP_H_

/** @file
The planar spin-up benchmark (examples/spinup/SpinUp.h) modelled the way Simbody users do it
without a flexible body: the beam is a chain of N rigid segments joined by pins with rotational
springs. It is the baseline FlexBeam is compared against, so its hub, reporting and result
mirror runSpinUp() (the samples are the same SpinUpSample).

Model: segment j (length h = L/N, mass m h at its midpoint, centroidal inertia m h^3/12 about z,
the exact inertia of that piece of a slender beam) is pinned about z to the end of segment j-1;
segment 1 is pinned to the hub origin. Each pin carries a linear rotational spring of rest angle
0: stiffness EI/h at the N-1 interior joints, 2 EI/h at the root.

Why these stiffnesses: they are the trapezoidal rule for the bending energy 1/2 int EI kappa^2 dx
over the nodes x_j = j h. At an interior node the joint angle is phi_j = kappa_j h, so the weight
h gives 1/2 (EI/h) phi_j^2. At the clamped root the node has weight h/2, and the first segment's
angle is its chord slope, phi_0 = kappa_0 h/2 (the slope is zero at the clamp), which gives
1/2 (2 EI/h) phi_0^2. For a tip load P the chain's tip deflection is then
PL^3/(3EI) (1 + 1/(2N^2)): O(1/N^2) convergence, whereas EI/h at the root would add PL^3/(2EI N),
an O(1/N) error. Foreshortening and centrifugal stiffening come from the rigid-body kinematics
exactly, so no geometric-stiffness term is needed. */

#include <Simbody.h>

#include <functional>
#include <string>
#include <vector>

#include "SpinUp.h"
#include "flexbeam/BuildCheck.h"

namespace flexbeam {
namespace benchmarks {

struct RigidChainOptions {
    int segments = 8;                  ///< N rigid segments
    double youngsModulus = 6.8952e10;  ///< E [Pa], as in SpinUpOptions
    /** beta of stiffness-proportional joint damping, c = beta k on every joint [s]; 0 (the
    benchmark) is undamped. The same damping law as SpinUpOptions::stiffnessDamping. */
    double stiffnessDamping = 0;
    examples::SpinUpManoeuvre manoeuvre;
    /** As the beam's; the chain never diverges, so run.divergenceLimit is not used. */
    examples::SpinUpRun run;
};

/** The flexible beam's result (SpinUp.h); the chain never diverges, so `diverged` stays false. */
using RigidChainResult = examples::SpinUpResult;

/** The chain as built on a hub: its segments, root to tip, and the tip point on the last. */
struct RigidChain {
    std::vector<SimTK::MobilizedBody::Pin> segments;
    double segmentLength = 0;
    double rootStiffness = 0;  ///< of the root joint's spring [N m/rad]
    SimTK::Vec3 tipStation;  ///< on segments.back(), in its body frame
    /** The root joint's spring moment k theta_1 (what the chain exerts on the hub; its damper,
    if any, excluded) [N m]: the chain's root bending moment (RootMomentConvergence.h). */
    double calcRootMoment(const SimTK::State& state) const;
};

/** Adds the benchmark beam (L = 8 m, classic section data) as a rigid chain along the hub's +x,
rooted at the hub origin, with its springs in `forces`. Throws std::invalid_argument for
segments < 1 or youngsModulus <= 0. */
RigidChain addRigidChain(SimTK::GeneralForceSubsystem& forces, SimTK::MobilizedBody& hub,
                         int segments, double youngsModulus, double stiffnessDamping = 0);

/** Runs the benchmark; `onSample` sees each report as it is made. Throws std::invalid_argument
naming the offending option. */
RigidChainResult runRigidChainSpinUp(
    const RigidChainOptions& options,
    const std::function<void(const examples::SpinUpSample&)>& onSample = nullptr);

}  // namespace benchmarks
}  // namespace flexbeam

#endif  // FLEXBEAM_BENCHMARKS_RIGID_CHAIN_SPINUP_H_
