#ifndef FLEXBEAM_STATIC_EQUILIBRIUM_H_
#define FLEXBEAM_STATIC_EQUILIBRIUM_H_

/** @file
Static equilibrium of a MultibodySystem with flexible beams under conservative loads: Newton's
method on the total potential energy over every mobility coordinate q and every beam's normal
modes (docs/simbody.md §6). Simbody's LocalEnergyMinimizer cannot be used: it varies q only,
not the beams' Z state. Loads are dead (constant in Ground) forces at body stations, and moments
about a fixed Ground axis on planar mobilizers' rotation (potential -M theta).

The energy is the beams' (strain and weight), Force::Gravity on every Simbody body, and the
given loads; other force elements are not included: express them as DeadForce or
CoordinateMoment loads. Derivatives are central finite differences of the energy (gradient) and of the gradient
(Hessian); convergence is declared when the largest generalized force falls below the
tolerance, or, with the force within 1000 times the tolerance (the finite-difference noise
floor), when a full Newton step is below the coordinates' round-off or the Newton direction no
longer lowers the energy; `residual` says which. A trial configuration that a beam cannot
represent (its tip map not invertible) counts as infinite energy, so the line search backs off. Quaternion (ball/free) mobilizers are rejected: use Euler-angle ones. */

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
    bool converged = false;
    int iterations = 0;
    double residual = 0;  ///< largest generalized force left
    double energy = 0;
};

/** Moves `state` (its q and the beams' modes) to the nearest stable equilibrium. */
StaticEquilibriumResult solveStaticEquilibrium(const FlexibleBeamSubsystem& beams,
                                               SimTK::State& state,
                                               const std::vector<DeadForce>& forces,
                                               const std::vector<CoordinateMoment>& moments = {},
                                               const StaticEquilibriumOptions& options = {});

}  // namespace flexbeam

#endif  // FLEXBEAM_STATIC_EQUILIBRIUM_H_
