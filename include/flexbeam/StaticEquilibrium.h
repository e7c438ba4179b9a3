#ifndef FLEXBEAM_STATIC_EQUILIBRIUM_H_
#define FLEXBEAM_STATIC_EQUILIBRIUM_H_

/** @file
Static equilibrium of a MultibodySystem with flexible beams under conservative loads: Newton's
method on the total potential energy over every mobility coordinate q and every beam's normal
modes (docs/simbody.md §5). Simbody's LocalEnergyMinimizer cannot be used: it varies q only,
not the beams' Z state.

The energy is the beams' (strain and weight), Force::Gravity and Force::UniformGravity on every
body, and the loads given here: dead forces (constant in Ground) at body stations, and moments
on a mobilizer's coordinate (potential -M q, e.g. a tip moment on a planar chain). Other force
elements are not included: express them as DeadForce or CoordinateMoment loads.

Convergence: the largest generalized force falls below `forceTolerance`. The force (the
gradient) is exact, from the generalized forces of the loads at rest; the Hessian is a central
difference of it (docs/simbody.md §5). Near the solution a full Newton step is accepted when it
halves the force with the energy unchanged within round-off. At the force's round-off floor,
within 1000 times the tolerance, the solver also stops, converged, when a Newton step no longer
halves the force, changes the coordinates or lowers the energy (`residual` says what is left).
A trial configuration a beam cannot represent (its tip map not invertible) counts as infinite
energy, so the line search backs off. Quaternion (Ball, Free) mobilizers are rejected: use
Euler-angle ones (Gimbal, Bushing). */

#include <Simbody.h>

#include <vector>

#include "flexbeam/FlexibleBeamSubsystem.h"

namespace flexbeam {

struct DeadForce {
    SimTK::MobilizedBody body;
    SimTK::Vec3 station;  ///< in the body frame
    SimTK::Vec3 force;    ///< in Ground
};

/** A moment M on generalized coordinate q (conjugate work M dq), e.g. about z on the angle of
a MobilizedBody::Planar. */
struct CoordinateMoment {
    SimTK::MobilizedBody body;
    int coordinate = 0;
    double moment = 0;
};

struct StaticEquilibriumOptions {
    double forceTolerance = 1e-9;  ///< largest generalized force at convergence
    int maxIterations = 60;
};

struct StaticEquilibriumResult {
    bool converged = false;  ///< the force criterion alone: an equilibrium, stable or not
    int iterations = 0;
    double residual = 0;  ///< largest generalized force left
    double energy = 0;
    /** No direction of the free coordinates (every independent q, the beams' modes) lowers the
    energy to second order at the end point: the Hessian's smallest eigenvalue is at least
    -1e-8 times its largest magnitude (neutral directions, e.g. a free rotation, count as
    stable). False at a saddle or maximum: a pendulum upside down, a beam compressed past
    buckling and held straight; Newton stops there if it starts there (the force has no
    component that would leave it). Start from a disturbed configuration to reach a stable one
    where there is one: past buckling the second-order model has none (its energy falls
    without bound as the beam bends, and the solve runs out of the validity range). Said on
    stderr when false; false without a word if the Hessian cannot be evaluated there. */
    bool stable = false;
    double lowestStiffness = 0;  ///< the Hessian's smallest eigenvalue (the coordinates' units)
    /** Every beam's tip rotation at the end point is within FlexibleBeam::kMaxTipRotation;
    beyond it the second-order model, and so the equilibrium, is not accurate (put more beams
    in series). Said on stderr when false. */
    bool withinValidityRange = true;
    double largestTipRotation = 0;  ///< the largest beam tip rotation |vartheta(L)| [rad]
};

/** Moves `state` (its q and the beams' modes) to the equilibrium Newton's method reaches from
it: the nearest stable one unless the result says otherwise (`stable`,
`withinValidityRange`). */
StaticEquilibriumResult solveStaticEquilibrium(const FlexibleBeamSubsystem& beams,
                                               SimTK::State& state,
                                               const std::vector<DeadForce>& forces,
                                               const std::vector<CoordinateMoment>& moments = {},
                                               const StaticEquilibriumOptions& options = {});

}  // namespace flexbeam

#endif  // FLEXBEAM_STATIC_EQUILIBRIUM_H_
