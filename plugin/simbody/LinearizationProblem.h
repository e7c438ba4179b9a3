#ifndef FLEXBEAM_SIMBODY_LINEARIZATION_PROBLEM_H_
#define FLEXBEAM_SIMBODY_LINEARIZATION_PROBLEM_H_

/** @file
The first-order system a linearization differences (flexbeam/Linearization.h,
docs/simbody.md §6): which of the State's Y are free, the derivative of the free states at a
perturbation of them, and the tangent basis of Simbody's constraints. Shared by
SystemLinearization and solveSteadyState. */

#include <Eigen/Dense>
#include <Simbody.h>

#include <vector>

#include "flexbeam/Linearization.h"

namespace flexbeam {
namespace internal {

class LinearizationProblem {
public:
    /** Copies `state` (realized to Acceleration first, so that no stale cache entry is copied:
    see the constructor), prescribes the copy and realizes it to Acceleration. `validate`
    false: the options were validated by the caller, which may then double their step (the
    check of SystemLinearization). */
    LinearizationProblem(const FlexibleBeamSubsystem& beams, const SimTK::State& state,
                         const LinearizationOptions& options, bool validate = true);

    const SimTK::State& getState() const { return base_; }
    const std::vector<SimTK::SystemYIndex>& getFreeStates() const { return free_; }
    int getNumFree() const { return int(free_.size()); }

    /** d/dt of the free states at the base state (Acceleration stage). */
    Eigen::VectorXd calcDerivative() const;
    /** The same at the base state displaced by `dy` on the free states, the beams'
    constraints projected. */
    Eigen::VectorXd calcDerivative(const Eigen::VectorXd& dy) const;

    /** Orthonormal basis (free x n) of the free perturbations that keep Simbody's position and
    velocity constraint errors (quaternion norms included) zero to first order; the identity
    when there are none. */
    Eigen::MatrixXd calcTangentBasis() const;
    /** d(derivative)/d(free states) times `directions` (free x n), by central differences. */
    Eigen::MatrixXd calcJacobianTimes(const Eigen::MatrixXd& directions) const;

    /** The free states of `state` (a state of the same system). */
    Eigen::VectorXd getFreeValues(const SimTK::State& state) const;
    /** Writes free values into `state` and projects the beams' constraints. */
    void setFreeValues(SimTK::State& state, const Eigen::VectorXd& values) const;

private:
    /** The base state displaced by `dy` on the free states, the beams' constraints projected,
    realized to `stage` (the one work state). */
    const SimTK::State& displaced(const Eigen::VectorXd& dy, SimTK::Stage stage) const;
    /** Simbody's position then velocity constraint errors at the displaced state. */
    Eigen::VectorXd calcConstraintErrors(const Eigen::VectorXd& dy) const;
    /** The difference step along a unit direction over the free states. */
    double stepAlong(const Eigen::VectorXd& direction) const;

    const FlexibleBeamSubsystem& beams_;
    const SimTK::MultibodySystem& system_;
    LinearizationOptions options_;
    SimTK::State base_;
    mutable SimTK::State work_;
    std::vector<SimTK::SystemYIndex> free_;
};

}  // namespace internal
}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_LINEARIZATION_PROBLEM_H_
