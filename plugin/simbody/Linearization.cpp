#include "flexbeam/Linearization.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "LinearizationProblem.h"
#include "ModeAmplitude.h"
#include "NumberText.h"

namespace flexbeam {

void LinearizationOptions::validate() const {
    if (!(stateStep >= kMinStateStep && stateStep <= kMaxStateStep))
        throw std::invalid_argument(
            "LinearizationOptions.stateStep must be in [" + toText(kMinStateStep) + ", " +
            toText(kMaxStateStep) + "] (central differences of the state derivative: larger "
            "steps err by their truncation, smaller by round-off; 1e-6 is the default); got " +
            toText(stateStep));
}

void SteadyStateOptions::validate() const {
    if (!(std::isfinite(tolerance) && tolerance > 0))
        throw std::invalid_argument(
            "SteadyStateOptions.tolerance must be finite and > 0; got " + toText(tolerance));
    if (maxIterations < 1)
        throw std::invalid_argument("SteadyStateOptions.maxIterations must be >= 1; got " +
                                    std::to_string(maxIterations));
    linearization.validate();
}

bool SystemMode::isOscillatory() const {
    return frequency > 1e-9 * naturalFrequency;
}

namespace {

/** A = T^T J T on the tangent space, checked finite. */
Eigen::MatrixXd calcTangentStateMatrix(const internal::LinearizationProblem& problem,
                                       const Eigen::MatrixXd& T) {
    const Eigen::MatrixXd A = T.transpose() * problem.calcJacobianTimes(T);
    if (!A.allFinite())
        throw std::runtime_error(
            "SystemLinearization: the state derivative is not finite near the state "
            "(a state outside the model's range, or NaN in q, u or Z)");
    return A;
}

/** The largest column-wise difference of two differenced state matrices, relative to the
column's largest entry of `A` (at least 1e-9 of A's largest, so that a column of zeros or of
round-off does not count). */
double calcStepDisagreement(const Eigen::MatrixXd& A, const Eigen::MatrixXd& coarse) {
    const double floor = 1e-9 * A.lpNorm<Eigen::Infinity>();
    double largest = 0;
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
        const double scale = std::max(A.col(j).lpNorm<Eigen::Infinity>(), floor);
        if (scale > 0)
            largest = std::max(
                largest, (A.col(j) - coarse.col(j)).lpNorm<Eigen::Infinity>() / scale);
    }
    return largest;
}

SystemMode makeMode(std::complex<double> eigenvalue, const Eigen::VectorXcd& shapeOverY) {
    SystemMode mode;
    mode.eigenvalue = eigenvalue;
    mode.frequency = std::abs(eigenvalue.imag());
    mode.naturalFrequency = std::abs(eigenvalue);
    mode.dampingRatio = mode.naturalFrequency > 0 ? -eigenvalue.real() / mode.naturalFrequency : 1;
    // Unit norm, the largest entry real and positive: a shape independent of the solver's
    // arbitrary complex scale.
    Eigen::Index largest = 0;
    shapeOverY.cwiseAbs().maxCoeff(&largest);
    const std::complex<double> pivot = shapeOverY(largest);
    mode.shape = shapeOverY * (std::abs(pivot) / pivot) / shapeOverY.norm();
    return mode;
}

}  // namespace

SystemLinearization::SystemLinearization(const FlexibleBeamSubsystem& beams,
                                         const SimTK::State& state,
                                         const LinearizationOptions& options)
    : beams_(&beams) {
    const internal::LinearizationProblem problem(beams, state, options);
    state_ = problem.getState();
    // A copied State keeps its cache only through Instance stage.
    beams.getMultibodySystem().realize(state_, SimTK::Stage::Acceleration);
    free_ = problem.getFreeStates();
    const Eigen::MatrixXd tangent = problem.calcTangentBasis();
    A_ = calcTangentStateMatrix(problem, tangent);
    if (options.checkStep) {
        // Twice the step may exceed kMaxStateStep: only the user's step is validated.
        LinearizationOptions doubled = options;
        doubled.stateStep = 2 * options.stateStep;
        const internal::LinearizationProblem coarse(beams, state, doubled, /*validate*/ false);
        stepDisagreement_ = calcStepDisagreement(A_, calcTangentStateMatrix(coarse, tangent));
        if (stepDisagreement_ > kStepDisagreementLimit)
            std::cerr << "FlexBeam warning: SystemLinearization: the state matrix differenced "
                         "with stateStep " << options.stateStep << " and with twice it differ by "
                      << stepDisagreement_ << " (relative, the largest column), more than "
                      << kStepDisagreementLimit << ": the state derivative is not smooth on the "
                         "scale of the step (or its round-off dominates), so frequencies and "
                         "damping ratios may be wrong. Try another LinearizationOptions::"
                         "stateStep within ["
                      << LinearizationOptions::kMinStateStep << ", "
                      << LinearizationOptions::kMaxStateStep
                      << "]: smaller if the forces change on a short scale, larger if the "
                         "derivative is a small difference of large terms.\n";
    }
    T_ = Eigen::MatrixXd::Zero(state_.getNY(), tangent.cols());
    for (std::size_t i = 0; i < free_.size(); ++i) T_.row(free_[i]) = tangent.row(i);

    const Eigen::EigenSolver<Eigen::MatrixXd> eigen(A_);
    if (eigen.info() != Eigen::Success)
        throw std::runtime_error("SystemLinearization: the eigenvalue solver did not converge");
    for (int k = 0; k < A_.rows(); ++k) {
        const std::complex<double> lambda = eigen.eigenvalues()(k);
        if (lambda.imag() < 0) continue;  // its conjugate is the same vibration
        modes_.push_back(makeMode(lambda, T_ * eigen.eigenvectors().col(k)));
    }
    std::sort(modes_.begin(), modes_.end(), [](const SystemMode& a, const SystemMode& b) {
        if (a.naturalFrequency != b.naturalFrequency)
            return a.naturalFrequency < b.naturalFrequency;
        return a.frequency < b.frequency;
    });
}

int SystemLinearization::getNumStates() const { return int(A_.rows()); }
const Eigen::MatrixXd& SystemLinearization::getStateMatrix() const { return A_; }
const Eigen::MatrixXd& SystemLinearization::getTangentBasis() const { return T_; }
const std::vector<SimTK::SystemYIndex>& SystemLinearization::getFreeStates() const {
    return free_;
}
const SimTK::State& SystemLinearization::getState() const { return state_; }
const FlexibleBeamSubsystem& SystemLinearization::getBeamSubsystem() const { return *beams_; }
const std::vector<SystemMode>& SystemLinearization::getModes() const { return modes_; }

std::vector<SystemMode> SystemLinearization::getVibrationModes() const {
    std::vector<SystemMode> vibrations;
    for (const SystemMode& mode : modes_)
        if (mode.isOscillatory()) vibrations.push_back(mode);
    std::sort(vibrations.begin(), vibrations.end(),
              [](const SystemMode& a, const SystemMode& b) { return a.frequency < b.frequency; });
    return vibrations;
}

SimTK::State SystemLinearization::calcModeState(const SystemMode& mode, double amplitude,
                                                double phase) const {
    if (mode.shape.size() != state_.getNY())
        throw std::invalid_argument(
            "SystemLinearization::calcModeState: the mode is not one of this linearization's "
            "(its shape has " + std::to_string(mode.shape.size()) + " entries, the state " +
            std::to_string(state_.getNY()) + ")");
    if (!(std::isfinite(amplitude) && std::isfinite(phase)))
        throw std::invalid_argument(
            "SystemLinearization::calcModeState: amplitude and phase must be finite; got " +
            toText(amplitude) + " and " + toText(phase));
    SimTK::State displaced = state_;
    const std::complex<double> rotation = std::polar(1.0, phase);
    SimTK::Vector& y = displaced.updY();
    for (int i = 0; i < y.size(); ++i) y[i] += amplitude * (rotation * mode.shape(i)).real();
    internal::checkModeAmplitude(*beams_, state_, mode, amplitude, displaced);
    beams_->projectConstraints(displaced);
    return displaced;
}

namespace {

/** The problem at `state` and its largest |dx/dt|; null where the derivative cannot be
evaluated or is not finite there (a trial step the line search must back off from). */
std::unique_ptr<internal::LinearizationProblem> tryProblemAt(const FlexibleBeamSubsystem& beams,
                                                             const SimTK::State& state,
                                                             const LinearizationOptions& options,
                                                             double& residual) {
    try {
        auto problem = std::make_unique<internal::LinearizationProblem>(beams, state, options);
        residual = problem->calcDerivative().lpNorm<Eigen::Infinity>();
        if (std::isfinite(residual)) return problem;
    } catch (const std::exception&) {
    }
    return nullptr;
}

}  // namespace

SteadyStateResult solveSteadyState(const FlexibleBeamSubsystem& beams, SimTK::State& state,
                                   const SteadyStateOptions& options) {
    options.validate();
    const SimTK::MultibodySystem& system = beams.getMultibodySystem();
    SteadyStateResult result;
    auto problem =
        std::make_unique<internal::LinearizationProblem>(beams, state, options.linearization);
    state = problem->getState();
    Eigen::VectorXd f = problem->calcDerivative();
    result.residual = f.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(result.residual))
        throw std::runtime_error("solveSteadyState: the state derivative is not finite");
    for (result.iterations = 0;; ++result.iterations) {
        if (result.residual <= options.tolerance) {
            result.converged = true;
            return result;
        }
        if (result.iterations == options.maxIterations) return result;
        // Newton on the tangent space; the least-squares solve also takes the step when A is
        // singular (a conserved quantity, a neutral rigid motion).
        const Eigen::MatrixXd T = problem->calcTangentBasis();
        const Eigen::MatrixXd A = calcTangentStateMatrix(*problem, T);
        const Eigen::VectorXd step = A.completeOrthogonalDecomposition().solve(T.transpose() * f);
        // Backtracking on the largest |dx/dt|: where Newton's linear model holds, a fraction t
        // of the step leaves (1 - t) of the residual, so a trial that does not lower it is
        // outside that region (or the model has no steady state there). Each accepted iterate
        // lowers the residual, so a failed solve leaves the state at its best iterate.
        const Eigen::VectorXd values = problem->getFreeValues(state);
        std::unique_ptr<internal::LinearizationProblem> next;
        double trialResidual = 0;
        for (double t = 1; t >= 1.0 / 1024; t *= 0.5) {
            SimTK::State trial = problem->getState();  // realized: a copy it is safe to make
            problem->setFreeValues(trial, values - t * (T * step));
            if (trial.getNQErr() + trial.getNUErr() > 0) {
                system.realize(trial, SimTK::Stage::Time);
                system.project(trial, 1e-12);
            }
            next = tryProblemAt(beams, trial, options.linearization, trialResidual);
            if (next && (trialResidual <= (1 - 1e-4 * t) * result.residual ||
                         trialResidual <= options.tolerance))
                break;
            next.reset();
        }
        if (!next) return result;  // no step lowers the residual: stay at the best iterate
        problem = std::move(next);
        state = problem->getState();
        f = problem->calcDerivative();
        result.residual = trialResidual;
    }
}

}  // namespace flexbeam
