#include "flexbeam/StaticEquilibrium.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "InputBounds.h"
#include "NumberText.h"
#include "SubsystemAccess.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

using SimTK::State;

/** The coordinates the solver moves: every q, then this subsystem's Z values (not rates). */
class Coordinates {
public:
    Coordinates(const FlexibleBeamSubsystem& beams, State& state) : beams_(beams), state_(state) {
        const SimTK::SimbodyMatterSubsystem& matter = beams.getMultibodySystem().getMatterSubsystem();
        for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b)
            if (matter.getMobilizedBody(b).getNumQ(state) != matter.getMobilizedBody(b).getNumU(state))
                throw std::invalid_argument(
                    "solveStaticEquilibrium: quaternion mobilizers are not supported; use "
                    "Euler-angle mobilizers (e.g. Bushing, Gimbal)");
        // Coordinates the beams' constraints determine (an inextensible tip's axial mobility)
        // are not varied: set() places them from the others (projectConstraints).
        const auto& guts = internal::SubsystemAccess::getGuts(beams);
        std::vector<bool> dependent(state.getNQ(), false);
        for (internal::FlexibleElementIndex e(0); e < guts.getNumElements(); ++e)
            for (SimTK::QIndex q : guts.getElement(e).getDependentQ(state)) dependent[q] = true;
        for (int q = 0; q < state.getNQ(); ++q)
            if (!dependent[q]) qSlots_.push_back(q);
        nq_ = int(qSlots_.size());
        for (internal::FlexibleElementIndex e(0); e < guts.getNumElements(); ++e) {
            const int positions = guts.getElement(e).getNumZPositions();
            for (int i = 0; i < positions; ++i) zSlots_.push_back(guts.getElement(e).getZStart() + i);
        }
    }
    int size() const { return nq_ + int(zSlots_.size()); }
    Eigen::VectorXd get() const {
        Eigen::VectorXd x(size());
        for (int i = 0; i < nq_; ++i) x(i) = state_.getQ()[qSlots_[i]];
        const SimTK::Vector& z = state_.getZ(beams_.getMySubsystemIndex());
        for (std::size_t i = 0; i < zSlots_.size(); ++i) x(nq_ + i) = z[zSlots_[i]];
        return x;
    }
    void set(const Eigen::VectorXd& x) {
        for (int i = 0; i < nq_; ++i) state_.updQ()[qSlots_[i]] = x(i);
        SimTK::Vector& z = state_.updZ(beams_.getMySubsystemIndex());
        for (std::size_t i = 0; i < zSlots_.size(); ++i) z[zSlots_[i]] = x(nq_ + i);
        beams_.projectConstraints(state_);
    }

private:
    const FlexibleBeamSubsystem& beams_;
    State& state_;
    int nq_ = 0;
    std::vector<int> qSlots_, zSlots_;
};

}  // namespace

StaticEquilibriumResult solveStaticEquilibrium(const FlexibleBeamSubsystem& beams, State& state,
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
    state.updU() = 0;
    SimTK::Vector& zAll = state.updZ(beams.getMySubsystemIndex());
    Coordinates coords(beams, state);
    // Rates to zero: the potential energy does not depend on them.
    for (internal::FlexibleElementIndex e(0); e < beams.getNumElements(); ++e) {
        const internal::FlexibleElement& element = internal::SubsystemAccess::getGuts(beams).getElement(e);
        const SimTK::ZIndex start = element.getZStart();
        for (int i = element.getNumZPositions(); i < element.getNumZ(); ++i) zAll[start + i] = 0;
    }

    const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    const SimTK::Vec3 gravity = internal::SubsystemAccess::getGuts(beams).makeContext(state).gravity;
    const auto energyAt = [&](const Eigen::VectorXd& x) {
        // A trial point so deformed that a beam's tip map cannot be inverted (or an inextensible
        // tip not placed on its axis) is no configuration of the model: infinite energy, so the
        // line search backs off from it.
        if (!x.allFinite()) return std::numeric_limits<double>::infinity();
        try {
            coords.set(x);
        } catch (const std::exception&) {  // not invertible, or beyond the model's number range
            return std::numeric_limits<double>::infinity();
        }
        system.realize(state, SimTK::Stage::Position);
        // The beams' energy (strain, their weight, minus what Force::Gravity gives the Simbody
        // bodies' mass shares), plus Force::Gravity on every Simbody body.
        double energy = internal::SubsystemAccess::getGuts(beams).calcPotentialEnergy(state);
        for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
            const SimTK::MobilizedBody& body = matter.getMobilizedBody(b);
            energy -= body.getBodyMass(state) * ~gravity * body.findMassCenterLocationInGround(state);
        }
        for (const DeadForce& f : forces)
            energy -= ~f.force * f.body.findStationLocationInGround(state, f.station);
        for (const CoordinateMoment& m : moments) energy -= m.moment * m.body.getOneQ(state, m.coordinate);
        return energy;
    };
    const int n = coords.size();
    const double h = 1e-6;
    const auto gradientAt = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd g(n);
        for (int i = 0; i < n; ++i) {
            Eigen::VectorXd a = x, b = x;
            a(i) += h, b(i) -= h;
            g(i) = (energyAt(a) - energyAt(b)) / (2 * h);
        }
        return g;
    };

    StaticEquilibriumResult result;
    Eigen::VectorXd x = coords.get();
    double energy = energyAt(x);
    double previousResidual = std::numeric_limits<double>::infinity();
    for (result.iterations = 0; result.iterations < options.maxIterations; ++result.iterations) {
        const Eigen::VectorXd g = gradientAt(x);
        result.residual = g.lpNorm<Eigen::Infinity>();
        if (!g.allFinite()) break;  // an infeasible neighbour: stop at the last good point
        if (result.residual < options.forceTolerance) {
            result.converged = true;
            break;
        }
        // Within the noise band a Newton step that no longer halves the force is moving in the
        // gradient's noise (each such step "lowers" the energy by its rounding): stop there.
        // Newton's quadratic convergence halves it at every step until the noise floor.
        if (result.residual < 1e3 * options.forceTolerance &&
            result.residual > 0.5 * previousResidual) {
            result.converged = true;
            break;
        }
        previousResidual = result.residual;
        const double hh = 1e-4;
        Eigen::MatrixXd H(n, n);
        for (int i = 0; i < n; ++i) {
            Eigen::VectorXd a = x, b = x;
            a(i) += hh, b(i) -= hh;
            H.col(i) = (gradientAt(a) - gradientAt(b)) / (2 * hh);
        }
        H = 0.5 * (H + H.transpose()).eval();
        // Newton step; if the Hessian is not positive definite, fall back to a shifted one so
        // the step still descends.
        Eigen::LDLT<Eigen::MatrixXd> ldlt(H);
        Eigen::VectorXd step = -ldlt.solve(g);
        if (ldlt.info() != Eigen::Success || step.dot(g) >= 0) {
            const double shift = std::abs(H.diagonal().maxCoeff()) * 1e-3 + 1e-12;
            step = -(H + shift * Eigen::MatrixXd::Identity(n, n)).ldlt().solve(g);
        }
        // Backtracking on the energy (written so that a NaN or infinite trial never passes).
        const double slope = 1e-4 * g.dot(step);
        double t = 1;
        double trial = energyAt(x + t * step);
        while (!(trial <= energy + t * slope) && t > 1e-6) {
            t *= 0.5;
            trial = energyAt(x + t * step);
        }
        if (!(trial <= energy + t * slope)) {
            // No decrease along the Newton direction: the finite-difference gradient is at its
            // noise floor (or the direction is useless); stay at the last good point.
            result.converged = result.residual < 1e3 * options.forceTolerance;
            ++result.iterations;
            break;
        }
        x += t * step;
        energy = trial;
        // A full Newton step below round-off of the coordinates: the gradient is at its
        // finite-difference noise floor; report the residual reached.
        if (t == 1 && step.lpNorm<Eigen::Infinity>() < 1e-13 * (1 + x.lpNorm<Eigen::Infinity>())) {
            result.residual = gradientAt(x).lpNorm<Eigen::Infinity>();
            result.converged = result.residual < 1e3 * options.forceTolerance;
            ++result.iterations;
            break;
        }
    }
    coords.set(x);
    system.realize(state, SimTK::Stage::Position);
    result.energy = energyAt(x);
    return result;
}

}  // namespace flexbeam
