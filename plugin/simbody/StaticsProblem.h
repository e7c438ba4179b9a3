#ifndef FLEXBEAM_SIMBODY_STATICS_PROBLEM_H_
#define FLEXBEAM_SIMBODY_STATICS_PROBLEM_H_

/** @file
The function statics minimizes (docs/simbody.md §5): the total potential energy V(x) of a
system with FlexBeam elements over x = (every independent q, then each element's Z positions),
with its exact gradient and the finite differences it is tested against. Dependent
coordinates (an inextensible tip's axial mobility) are placed from x by projection and enter
the gradient through their constraint (chain rule). solveStaticEquilibrium is Newton's method
on it. */

#include <Eigen/Dense>
#include <Simbody.h>

#include <vector>

#include "flexbeam/FlexibleBeamSubsystem.h"
#include "flexbeam/StaticEquilibrium.h"

namespace flexbeam {
namespace internal {

class StaticsProblem {
public:
    /** `state` is the one moved; the loads are checked by the caller. Throws
    std::invalid_argument for quaternion mobilizers. */
    StaticsProblem(const FlexibleBeamSubsystem& beams, SimTK::State& state,
                   const std::vector<DeadForce>& forces,
                   const std::vector<CoordinateMoment>& moments);

    int size() const { return nq_ + int(zSlots_.size()); }
    Eigen::VectorXd get() const;
    /** Moves the state to x (dependent coordinates projected) and realizes Velocity; false if x
    is not finite or an inextensible beam's tip cannot be placed (a beam whose tip map cannot be
    inverted at x is found by energy() and gradient()). */
    bool set(const Eigen::VectorXd& x);

    /** V(x); +infinity where x is not a configuration, so that a line search backs off. */
    double energy(const Eigen::VectorXd& x);
    /** dV/dx from the generalized forces of every load at rest: Simbody's J^T of the bodies'
    weights, the dead forces and the elements' static forces, then N^-T to the q, plus the
    coordinate moments and the elements' forces on their Z; dependent coordinates by the chain
    rule. Exact up to round-off. Falls back to differenceGradient when an element does not
    provide its static forces. NaN entries where x is not a configuration. */
    Eigen::VectorXd gradient(const Eigen::VectorXd& x);
    /** Central differences of energy() with step h (the reference for the gradient). */
    Eigen::VectorXd differenceGradient(const Eigen::VectorXd& x, double h);
    /** Central differences of gradient() with step h, symmetrized: the one finite difference
    Newton's method takes (of an exact gradient, so its error is O(h^2) of V''''). */
    Eigen::MatrixXd hessian(const Eigen::VectorXd& x, double h);

private:
    /** V at the state's configuration; throws where it is not one of the model. */
    double calcEnergy() const;
    bool calcExactGradient(Eigen::VectorXd& gradient) const;

    const FlexibleBeamSubsystem& beams_;
    SimTK::State& state_;
    const std::vector<DeadForce>& forces_;
    const std::vector<CoordinateMoment>& moments_;
    int nq_ = 0;
    std::vector<int> qSlots_;  // independent q, in x order
    std::vector<int> slotOfQ_;  // x index of each q, -1 for a dependent one
    std::vector<int> zSlots_;  // Z positions, in x order
};

}  // namespace internal
}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_STATICS_PROBLEM_H_
