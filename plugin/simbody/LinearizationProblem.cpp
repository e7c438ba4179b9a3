#include "LinearizationProblem.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "SubsystemAccess.h"

namespace flexbeam {
namespace internal {

using SimTK::Stage;
using SimTK::SystemYIndex;

namespace {

/** Whether a mobilizer's motion is given rather than computed from forces: prescribed at any
level, or locked. */
bool hasGivenMotion(const SimTK::MobilizedBody& body, const SimTK::State& state) {
    return body.getQMotionMethod(state) != SimTK::Motion::Free ||
           body.getUMotionMethod(state) != SimTK::Motion::Free ||
           body.getUDotMotionMethod(state) != SimTK::Motion::Free;
}

}  // namespace

LinearizationProblem::LinearizationProblem(const FlexibleBeamSubsystem& beams,
                                           const SimTK::State& state,
                                           const LinearizationOptions& options, bool validate)
    : beams_(beams), system_(beams.getMultibodySystem()), options_(options) {
    if (validate) options_.validate();
    if (state.getSystemStage() < Stage::Topology ||
        state.getSystemTopologyStageVersion() != system_.getSystemTopologyCacheVersion() ||
        state.getNumSubsystems() != system_.getNumSubsystems() ||
        state.getNY() != system_.getDefaultState().getNY())
        throw std::invalid_argument(
            "SystemLinearization: the state is not a state of the beams' MultibodySystem; "
            "pass a state made by its realizeTopology()");
    // Simbody 3.7 (PerSubsystemInfo::copyFrom) copies lazy cache entries with the versions
    // they were computed at, but a stage above the source's current one keeps the copy's own
    // version (1 in a new State): a source whose q changed since it was last realized gives a
    // copy in which Force::Gravity's body forces and a beam's elastic coordinates of the old q
    // look current, however the copy is realized (solveSteadyState's residual stayed that of
    // its start, issue #29). A source realized to Acceleration gives every stage above
    // Instance a newer version than any entry's. Realizing it (its cache is mutable) is
    // the price of one evaluation.
    system_.realize(state, Stage::Acceleration);
    base_ = state;
    system_.realize(base_, Stage::Time);
    system_.prescribe(base_);
    system_.realize(base_, Stage::Acceleration);

    const int nq = base_.getNQ();
    std::vector<bool> leftOut(base_.getNY(), false);
    const auto leaveOutQ = [&](SimTK::QIndex q) { leftOut[base_.getQStart() + q] = true; };
    const auto leaveOutU = [&](SimTK::UIndex u) { leftOut[base_.getUStart() + u] = true; };
    const SimTK::SimbodyMatterSubsystem& matter = system_.getMatterSubsystem();
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& body = matter.getMobilizedBody(b);
        if (!hasGivenMotion(body, base_)) continue;
        for (int i = 0; i < body.getNumQ(base_); ++i)
            leaveOutQ(SimTK::QIndex(body.getFirstQIndex(base_) + i));
        for (int i = 0; i < body.getNumU(base_); ++i)
            leaveOutU(SimTK::UIndex(body.getFirstUIndex(base_) + i));
    }
    const auto& guts = SubsystemAccess::getGuts(beams_);
    for (FlexibleElementIndex e(0); e < guts.getNumElements(); ++e) {
        for (SimTK::QIndex q : guts.getElement(e).getDependentQ(base_)) leaveOutQ(q);
        for (SimTK::UIndex u : guts.getElement(e).getDependentU(base_)) leaveOutU(u);
    }
    for (SimTK::QIndex q : options_.cyclicCoordinates) {
        if (!q.isValid() || q >= nq)
            throw std::invalid_argument(
                "SystemLinearization: LinearizationOptions.cyclicCoordinates holds " +
                std::to_string(int(q)) + ", not a coordinate of the system (it has " +
                std::to_string(nq) + ")");
        leaveOutQ(q);
    }
    for (int i = 0; i < base_.getNY(); ++i)
        if (!leftOut[i]) free_.push_back(SystemYIndex(i));
    if (free_.empty())
        throw std::invalid_argument(
            "SystemLinearization: the system has no free state (every motion is prescribed)");
    work_ = base_;
}

Eigen::VectorXd LinearizationProblem::getFreeValues(const SimTK::State& state) const {
    Eigen::VectorXd values(free_.size());
    for (std::size_t i = 0; i < free_.size(); ++i) values(i) = state.getY()[free_[i]];
    return values;
}

void LinearizationProblem::setFreeValues(SimTK::State& state, const Eigen::VectorXd& values) const {
    SimTK::Vector& y = state.updY();
    for (std::size_t i = 0; i < free_.size(); ++i) y[free_[i]] = values(i);
    beams_.projectConstraints(state);
}

Eigen::VectorXd LinearizationProblem::calcDerivative() const {
    Eigen::VectorXd f(free_.size());
    for (std::size_t i = 0; i < free_.size(); ++i) f(i) = base_.getYDot()[free_[i]];
    return f;
}

const SimTK::State& LinearizationProblem::displaced(const Eigen::VectorXd& dy,
                                                    SimTK::Stage stage) const {
    work_.updY() = base_.getY();
    setFreeValues(work_, getFreeValues(base_) + dy);
    system_.realize(work_, stage);
    return work_;
}

Eigen::VectorXd LinearizationProblem::calcDerivative(const Eigen::VectorXd& dy) const {
    const SimTK::Vector& ydot = displaced(dy, Stage::Acceleration).getYDot();
    Eigen::VectorXd f(free_.size());
    for (std::size_t i = 0; i < free_.size(); ++i) f(i) = ydot[free_[i]];
    return f;
}

Eigen::VectorXd LinearizationProblem::calcConstraintErrors(const Eigen::VectorXd& dy) const {
    const SimTK::State& s = displaced(dy, Stage::Velocity);
    const SimTK::Vector &qErr = s.getQErr(), &uErr = s.getUErr();
    Eigen::VectorXd errors(qErr.size() + uErr.size());
    for (int i = 0; i < qErr.size(); ++i) errors(i) = qErr[i];
    for (int i = 0; i < uErr.size(); ++i) errors(qErr.size() + i) = uErr[i];
    return errors;
}

double LinearizationProblem::stepAlong(const Eigen::VectorXd& direction) const {
    // Relative to the largest state the direction moves (absolute below magnitude 1).
    double scale = 1;
    for (std::size_t i = 0; i < free_.size(); ++i)
        if (direction(i) != 0) scale = std::max(scale, std::abs(base_.getY()[free_[i]]));
    return options_.stateStep * scale;
}

Eigen::MatrixXd LinearizationProblem::calcTangentBasis() const {
    const int n = getNumFree();
    if (base_.getNQErr() + base_.getNUErr() == 0) return Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd G(base_.getNQErr() + base_.getNUErr(), n);
    for (int j = 0; j < n; ++j) {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
        e(j) = 1;
        const double h = stepAlong(e);
        G.col(j) = (calcConstraintErrors(h * e) - calcConstraintErrors(-h * e)) / (2 * h);
    }
    // The null space of G from its SVD: the right singular vectors of the singular values at
    // the differences' round-off (relative 1e-8) or below.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(G, Eigen::ComputeFullV);
    const Eigen::VectorXd& sigma = svd.singularValues();
    const double threshold = 1e-8 * (sigma.size() > 0 ? sigma(0) : 0.0);
    int rank = 0;
    while (rank < sigma.size() && sigma(rank) > threshold) ++rank;
    return svd.matrixV().rightCols(n - rank);
}

Eigen::MatrixXd LinearizationProblem::calcJacobianTimes(const Eigen::MatrixXd& directions) const {
    Eigen::MatrixXd JT(getNumFree(), directions.cols());
    for (int j = 0; j < directions.cols(); ++j) {
        const Eigen::VectorXd d = directions.col(j);
        const double h = stepAlong(d);
        JT.col(j) = (calcDerivative(h * d) - calcDerivative(-h * d)) / (2 * h);
    }
    return JT;
}

}  // namespace internal
}  // namespace flexbeam
