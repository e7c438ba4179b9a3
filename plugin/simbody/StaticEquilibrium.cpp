#include "flexbeam/StaticEquilibrium.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

#include "BeamElement.h"
#include "InputBounds.h"
#include "NumberText.h"
#include "StaticsProblem.h"
#include "SubsystemAccess.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {

namespace {

/** stable and lowestStiffness from the Hessian at x, the solver's own (the same step). A
gradient that is not finite there leaves them false and 0. */
void checkStability(internal::StaticsProblem& problem, const Eigen::VectorXd& x,
                    double hessianStep, StaticEquilibriumResult& result) {
    if (!problem.gradient(x).allFinite()) return;
    const Eigen::MatrixXd H = problem.hessian(x, hessianStep);
    if (!H.allFinite()) return;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(H, Eigen::EigenvaluesOnly);
    if (eigen.info() != Eigen::Success) return;
    const Eigen::VectorXd& lambda = eigen.eigenvalues();  // ascending
    result.lowestStiffness = lambda(0);
    // The difference Hessian errs by about 1e-10 of its largest entry (docs/simbody.md §5):
    // neutral directions must not read as unstable.
    result.stable = lambda(0) >= -1e-8 * lambda.cwiseAbs().maxCoeff();
    if (!result.stable)
        std::cerr << "FlexBeam warning: solveStaticEquilibrium: the equilibrium reached is "
                     "unstable: the energy's Hessian has the eigenvalue "
                  << lambda(0) << " (its largest " << lambda(lambda.size() - 1)
                  << "), so a small disturbance leaves it (a beam compressed past buckling and "
                     "held straight, a pendulum upside down). Newton stays at it when it starts "
                     "there; start from a disturbed configuration (a small lateral load or "
                     "deflection) to reach a stable one. StaticEquilibriumResult::stable is "
                     "false.\n";
}

/** withinValidityRange and largestTipRotation from every beam at the state (Position). */
void checkValidityRange(const FlexibleBeamSubsystem& beams, const SimTK::State& state,
                        StaticEquilibriumResult& result) {
    const auto& guts = internal::SubsystemAccess::getGuts(beams);
    for (internal::FlexibleElementIndex e(0); e < guts.getNumElements(); ++e) {
        const auto* beam = dynamic_cast<const internal::BeamElement*>(&guts.getElement(e));
        if (!beam) continue;  // not a beam: no tip rotation to check
        double rotation = std::numeric_limits<double>::infinity();  // a tip map not inverted
        try {
            rotation = beam->calcTipRotation(
                beam->calcElastic(state, guts.getElementZ(state, e), SimTK::Stage::Position).q);
        } catch (const std::exception&) {
        }
        result.largestTipRotation = std::max(result.largestTipRotation, rotation);
        if (rotation <= ReducedBeam::kMaxTipRotation) continue;
        result.withinValidityRange = false;
        std::cerr << "FlexBeam warning: solveStaticEquilibrium: " << beam->describe()
                  << ": its tip section is rotated " << rotation
                  << " rad relative to its root frame at the equilibrium reached, beyond the "
                     "second-order model's validity range ("
                  << ReducedBeam::kMaxTipRotation
                  << " rad): the equilibrium is not accurate (or not one of the real beam). Put "
                     "more beams in series (FlexibleBeamSeries). "
                     "StaticEquilibriumResult::withinValidityRange is false.\n";
    }
}

}  // namespace

StaticEquilibriumResult solveStaticEquilibrium(const FlexibleBeamSubsystem& beams, SimTK::State& state,
                                               const std::vector<DeadForce>& forces,
                                               const std::vector<CoordinateMoment>& moments,
                                               const StaticEquilibriumOptions& options) {
    const SimTK::MultibodySystem& system = beams.getMultibodySystem();
    system.realize(state, SimTK::Stage::Position);
    const auto requireBodyOfSystem = [&](const SimTK::MobilizedBody& body, const char* load) {
        if (!body.isInSubsystem() || &body.getMatterSubsystem().getSystem() != &system)
            throw std::invalid_argument(std::string("solveStaticEquilibrium: a ") + load +
                                        "'s body is not a body of the beams' MultibodySystem; "
                                        "apply loads to bodies of the system being solved");
    };
    if (!(std::isfinite(options.forceTolerance) && options.forceTolerance > 0))
        throw std::invalid_argument(
            "solveStaticEquilibrium: StaticEquilibriumOptions.forceTolerance must be finite and "
            "> 0; got " + toText(options.forceTolerance));
    if (options.maxIterations < 1)
        throw std::invalid_argument(
            "solveStaticEquilibrium: StaticEquilibriumOptions.maxIterations must be >= 1; got " +
            std::to_string(options.maxIterations));
    for (const DeadForce& f : forces) {
        requireBodyOfSystem(f.body, "DeadForce");
        if (!internal::isBounded(f.force) || !internal::isBounded(f.station))
            throw std::invalid_argument(
                "solveStaticEquilibrium: a DeadForce's force and station must be finite, each "
                "entry within +-" + toText(ReducedBeam::kMaxMagnitude));
    }
    for (const CoordinateMoment& m : moments) {
        requireBodyOfSystem(m.body, "CoordinateMoment");
        if (!internal::isBounded(m.moment))
            throw std::invalid_argument(
                "solveStaticEquilibrium: a CoordinateMoment's moment must be finite, within +-" +
                toText(ReducedBeam::kMaxMagnitude) + "; got " + toText(m.moment));
        const int nq = m.body.getNumQ(state);
        if (m.coordinate < 0 || m.coordinate >= nq)
            throw std::invalid_argument(
                "solveStaticEquilibrium: CoordinateMoment.coordinate must be in [0, " +
                std::to_string(nq) + ") for its body's mobilizer; got " +
                std::to_string(m.coordinate));
    }
    internal::StaticsProblem problem(beams, state, forces, moments);
    // The Hessian is a central difference of the exact gradient: its round-off, eps |g| / h,
    // and its truncation, h^2 |V''''|, balance near h = eps^(1/3) for coordinates of order one.
    const double hessianStep = 1e-5;

    StaticEquilibriumResult result;
    Eigen::VectorXd x = problem.get();
    double energy = problem.energy(x);
    double previousResidual = std::numeric_limits<double>::infinity();
    for (result.iterations = 0; result.iterations < options.maxIterations; ++result.iterations) {
        const Eigen::VectorXd g = problem.gradient(x);
        result.residual = g.lpNorm<Eigen::Infinity>();
        if (!g.allFinite()) break;  // an infeasible neighbour: stop at the last good point
        if (result.residual < options.forceTolerance) {
            result.converged = true;
            break;
        }
        // Within 1000 times the tolerance a Newton step that no longer halves the force is at
        // the force's round-off floor (each such step "lowers" the energy by its rounding): stop
        // there. Newton's quadratic convergence halves it at every step until that floor.
        if (result.residual < 1e3 * options.forceTolerance &&
            result.residual > 0.5 * previousResidual) {
            result.converged = true;
            break;
        }
        previousResidual = result.residual;
        const Eigen::MatrixXd H = problem.hessian(x, hessianStep);
        // Newton step; if the Hessian is not positive definite, fall back to a shifted one so
        // the step still descends.
        Eigen::LDLT<Eigen::MatrixXd> ldlt(H);
        Eigen::VectorXd step = -ldlt.solve(g);
        if (ldlt.info() != Eigen::Success || step.dot(g) >= 0) {
            const double shift = std::abs(H.diagonal().maxCoeff()) * 1e-3 + 1e-12;
            step = -(H + shift * Eigen::MatrixXd::Identity(H.rows(), H.cols())).ldlt().solve(g);
        }
        // Backtracking on the energy (written so that a NaN or infinite trial never passes).
        const double slope = 1e-4 * g.dot(step);
        const auto decreases = [&](double trialEnergy, double t) {
            return trialEnergy <= energy + t * slope;
        };
        double t = 1;
        double trial = problem.energy(x + step);
        // Near the solution the decrease a full step brings, about g^T H^-1 g / 2, falls below
        // the round-off of the energy long before the (exact) force reaches the tolerance: the
        // stiff axial directions carry large forces for tiny energies. There a full step that
        // leaves the energy unchanged within round-off and halves the force is Newton's own.
        const bool forceMeasuresProgress =
            !decreases(trial, 1) && trial - energy <= 1e-12 * std::max(1.0, std::abs(energy)) &&
            problem.gradient(x + step).lpNorm<Eigen::Infinity>() <= 0.5 * result.residual;
        if (!forceMeasuresProgress) {
            while (!decreases(trial, t) && t > 1e-6) {
                t *= 0.5;
                trial = problem.energy(x + t * step);
            }
            if (!decreases(trial, t)) {
                // No decrease along the Newton direction, and the force does not fall either:
                // the force is at its round-off floor (or the direction is useless); stay at
                // the last good point.
                result.converged = result.residual < 1e3 * options.forceTolerance;
                ++result.iterations;
                break;
            }
        }
        x += t * step;
        energy = trial;
        // A full Newton step below round-off of the coordinates: the force is at its round-off
        // floor; report the residual reached.
        if (t == 1 && step.lpNorm<Eigen::Infinity>() < 1e-13 * (1 + x.lpNorm<Eigen::Infinity>())) {
            result.residual = problem.gradient(x).lpNorm<Eigen::Infinity>();
            result.converged = result.residual < 1e3 * options.forceTolerance;
            ++result.iterations;
            break;
        }
    }
    checkStability(problem, x, hessianStep, result);
    result.energy = problem.energy(x);  // leaves the state at x, realized to Velocity
    checkValidityRange(beams, state, result);
    return result;
}

}  // namespace flexbeam
