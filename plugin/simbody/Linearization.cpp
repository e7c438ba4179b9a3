#include "flexbeam/Linearization.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "LinearizationProblem.h"
#include "ModeAmplitude.h"
#include "NumberText.h"

namespace flexbeam {

void LinearizationOptions::validate() const {
    if (!(stateStep > 0 && stateStep <= 1e-2))
        throw std::invalid_argument(
            "LinearizationOptions.stateStep must be in (0, 1e-2] (central differences of the "
            "state derivative; 1e-6 is the default); got " + toText(stateStep));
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

SteadyStateResult solveSteadyState(const FlexibleBeamSubsystem& beams, SimTK::State& state,
                                   const SteadyStateOptions& options) {
    options.validate();
    const SimTK::MultibodySystem& system = beams.getMultibodySystem();
    SteadyStateResult result;
    for (result.iterations = 0;; ++result.iterations) {
        const internal::LinearizationProblem problem(beams, state, options.linearization);
        state = problem.getState();
        const Eigen::VectorXd f = problem.calcDerivative();
        result.residual = f.lpNorm<Eigen::Infinity>();
        if (!std::isfinite(result.residual))
            throw std::runtime_error("solveSteadyState: the state derivative is not finite");
        if (result.residual <= options.tolerance) {
            result.converged = true;
            return result;
        }
        if (result.iterations == options.maxIterations) return result;
        // Newton on the tangent space; the least-squares solve also takes the step when A is
        // singular (a conserved quantity, a neutral rigid motion).
        const Eigen::MatrixXd T = problem.calcTangentBasis();
        const Eigen::MatrixXd A = calcTangentStateMatrix(problem, T);
        const Eigen::VectorXd step = A.completeOrthogonalDecomposition().solve(T.transpose() * f);
        problem.setFreeValues(state, problem.getFreeValues(state) - T * step);
        if (state.getNQErr() + state.getNUErr() > 0) {
            system.realize(state, SimTK::Stage::Time);
            system.project(state, 1e-12);
        }
    }
}

}  // namespace flexbeam
