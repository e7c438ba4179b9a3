#ifndef FLEXBEAM_LINEARIZATION_H_
#define FLEXBEAM_LINEARIZATION_H_

/** @file
Linearization of a whole MultibodySystem with flexible beams about a steady state: a static
equilibrium, or a steady motion under prescribed mobilities (a hub spinning at constant rate),
where every free state is at rest (docs/simbody.md §6). The result is the state-space matrix
A of x' = A x in independent coordinates x, its eigenvalues as frequencies and damping ratios,
and its mode shapes in the system's state; FlexibleBeam::calcModeDeflection shows a mode as a
beam's deflected shape.

Which states take part (the free states):
- every q, u and Z of the system, except
- the q and u of a mobilizer whose motion is given: prescribed at any level or locked (a
  Motion: the hub angle of Motion::Steady follows from time, so it is left out with its rate);
- the coordinates an inextensible beam's constraint determines (its tip's axial mobility and
  rate: they follow from the others, FlexibleBeamSubsystem::projectConstraints);
- the coordinates you name cyclic (LinearizationOptions::cyclicCoordinates), e.g. the angle of a
  freely spinning hub, whose rate is steady but not zero.
Simbody's constraints and the unit-norm condition of quaternions are then removed by working on
the tangent space of the constraint manifold: x holds coordinates of an orthonormal basis T of
the free perturbations that keep Simbody's position and velocity constraint errors at zero to
first order, so a ball-jointed pendulum built from a Free body has 6 states, not 13.

Method: central differences of the state derivative, one pair of evaluations per free state,
with step `stateStep` (scaled by the state's magnitude when that exceeds 1); the truncation
error is O(step^2) relative, about 1e-12 at the default. The step is refused outside
[1e-8, 1e-5], and SystemLinearization checks it by differencing again with twice the step,
warning on stderr when the two disagree (LinearizationOptions::checkStep). The system must be
autonomous about the state (forces that do not depend on time, or depend on it slowly): the
linearization is that of the instant `state.getTime()`.

@code
  flexbeam::SteadyStateResult steady = flexbeam::solveSteadyState(beams, state);
  flexbeam::SystemLinearization linear(beams, state);
  for (const flexbeam::SystemMode& mode : linear.getModes())
      if (mode.isOscillatory()) std::cout << mode.frequency << " " << mode.dampingRatio << "\n";
@endcode */

#include <Eigen/Dense>
#include <Simbody.h>

#include <complex>
#include <vector>

#include "flexbeam/FlexibleBeamSubsystem.h"

namespace flexbeam {

struct LinearizationOptions {
    /** The range of stateStep: the truncation error of the differences grows as step^2 (at
    1e-2 a beam's frequencies were 6 % and 20 % low), their round-off as 1/step (5e-324 gave
    4 % high); within it the frequencies of the tests' beams agree with the default's to 1e-7. */
    static constexpr double kMinStateStep = 1e-8, kMaxStateStep = 1e-5;
    /** Central-difference step per unit state; the step of a state of magnitude |y| > 1 is
    stateStep |y|. Must be in [kMinStateStep, kMaxStateStep]. */
    double stateStep = 1e-6;
    /** SystemLinearization differences a second time with twice the step and warns on stderr
    when the two state matrices disagree (SystemLinearization::getStepDisagreement): the state
    derivative is not smooth on the scale of the step. Doubles the cost; a sweep that has
    checked its system may turn it off. */
    bool checkStep = true;
    /** Coordinates left out with nothing depending on them, e.g. a free hub's angle (its rate
    stays a state). */
    std::vector<SimTK::QIndex> cyclicCoordinates;
    void validate() const;  ///< throws std::invalid_argument naming the bad option
};

/** One eigenvalue of A with its mode shape. A perturbation in this mode evolves as
Re(shape e^(eigenvalue t)) over the system's state Y. */
struct SystemMode {
    std::complex<double> eigenvalue;
    double frequency = 0;         ///< Im(eigenvalue) [rad/s]: the damped frequency, >= 0
    double naturalFrequency = 0;  ///< |eigenvalue| [rad/s]
    double dampingRatio = 0;      ///< -Re(eigenvalue) / |eigenvalue|; 1 for a zero eigenvalue
    /** Over the State's Y (getNY() entries; zero on the states left out), unit 2-norm, its
    largest entry real and positive. */
    Eigen::VectorXcd shape;
    /** A vibration: an eigenvalue off the real axis (relative to its magnitude, 1e-9). */
    bool isOscillatory() const;
};

class SystemLinearization {
public:
    /** Linearizes the system of `beams` about `state` (its time, q, u and Z; realized here, a
    copy). Throws std::invalid_argument if the state is not of this system or options are
    bad. */
    SystemLinearization(const FlexibleBeamSubsystem& beams, const SimTK::State& state,
                        const LinearizationOptions& options = LinearizationOptions());

    /** The dimension n of x. */
    int getNumStates() const;
    /** A (n x n): x' = A x. */
    const Eigen::MatrixXd& getStateMatrix() const;
    /** T (NY x n): the state perturbation dY = T x; orthonormal columns, zero on the states
    left out. */
    const Eigen::MatrixXd& getTangentBasis() const;
    /** Indices into the State's Y of the free states. */
    const std::vector<SimTK::SystemYIndex>& getFreeStates() const;
    /** The largest difference between the state matrix and the one differenced with twice
    the step, column by column relative to the column's largest entry (at least 1e-9 of A's):
    the differences' error is about a third of it. 0 when LinearizationOptions::checkStep is
    off. Above kStepDisagreementLimit the constructor warns on stderr. */
    double getStepDisagreement() const { return stepDisagreement_; }
    static constexpr double kStepDisagreementLimit = 1e-6;
    /** The state linearized about (realized to Acceleration). */
    const SimTK::State& getState() const;
    const FlexibleBeamSubsystem& getBeamSubsystem() const;

    /** Every eigenvalue of A once per conjugate pair (frequency >= 0), by ascending
    natural frequency, then ascending frequency. */
    const std::vector<SystemMode>& getModes() const;
    /** The oscillatory ones (isOscillatory), by ascending frequency. */
    std::vector<SystemMode> getVibrationModes() const;

    /** The linearization state displaced along a mode: Y + amplitude Re(e^(i phase) shape),
    the beams' constraints projected (Model stage). At phase 0 this is the mode at t = 0.
    Throws std::invalid_argument, naming the largest amplitude the mode takes, for an amplitude
    that turns a beam's tip section by more than ten validity ranges (3 rad). */
    SimTK::State calcModeState(const SystemMode& mode, double amplitude, double phase = 0) const;

private:
    SimTK::State state_;
    std::vector<SimTK::SystemYIndex> free_;
    Eigen::MatrixXd T_, A_;
    std::vector<SystemMode> modes_;
    double stepDisagreement_ = 0;
    const FlexibleBeamSubsystem* beams_;
};

struct SteadyStateOptions {
    double tolerance = 1e-10;  ///< largest |dx/dt| at convergence (units of the states per s)
    int maxIterations = 30;
    LinearizationOptions linearization;
    void validate() const;  ///< throws std::invalid_argument naming the bad option
};

struct SteadyStateResult {
    bool converged = false;
    int iterations = 0;
    double residual = 0;  ///< largest |dx/dt| left
};

/** Moves `state` to the nearby steady state, where every free state's derivative vanishes
(the beams at rest relative to a hub spinning steadily, stretched and stiffened by the
centrifugal load; or a static equilibrium): Newton's method on x' = 0 with the Jacobian A of
SystemLinearization, Simbody's constraints projected after each step. A step that does not
lower the largest |dx/dt| is halved (down to 1/1024 of it); each accepted iterate lowers it,
so when the solve fails (no step lowers it, or maxIterations reached) `state` is left at the
best iterate and `residual` is its own. */
SteadyStateResult solveSteadyState(const FlexibleBeamSubsystem& beams, SimTK::State& state,
                                   const SteadyStateOptions& options = SteadyStateOptions());

}  // namespace flexbeam

#endif  // FLEXBEAM_LINEARIZATION_H_
