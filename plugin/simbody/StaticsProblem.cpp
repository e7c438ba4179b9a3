#include "StaticsProblem.h"

#include <limits>
#include <stdexcept>

#include "SubsystemAccess.h"

namespace flexbeam {
namespace internal {

using SimTK::SpatialVec;
using SimTK::State;
using SimTK::Vec3;

StaticsProblem::StaticsProblem(const FlexibleBeamSubsystem& beams, State& state,
                               const std::vector<DeadForce>& forces,
                               const std::vector<CoordinateMoment>& moments)
    : beams_(beams), state_(state), forces_(forces), moments_(moments) {
    const SimTK::SimbodyMatterSubsystem& matter = beams.getMultibodySystem().getMatterSubsystem();
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b)
        if (matter.getMobilizedBody(b).getNumQ(state) != matter.getMobilizedBody(b).getNumU(state))
            throw std::invalid_argument(
                "solveStaticEquilibrium: quaternion mobilizers are not supported; use "
                "Euler-angle mobilizers (e.g. Bushing, Gimbal)");
    // Coordinates the beams' constraints determine (an inextensible tip's axial mobility) are
    // not varied: set() places them from the others (projectConstraints).
    const auto& guts = SubsystemAccess::getGuts(beams);
    std::vector<bool> dependent(state.getNQ(), false);
    for (FlexibleElementIndex e(0); e < guts.getNumElements(); ++e)
        for (SimTK::QIndex q : guts.getElement(e).getDependentQ(state)) dependent[q] = true;
    slotOfQ_.assign(state.getNQ(), -1);
    for (int q = 0; q < state.getNQ(); ++q)
        if (!dependent[q]) slotOfQ_[q] = int(qSlots_.size()), qSlots_.push_back(q);
    nq_ = int(qSlots_.size());
    for (FlexibleElementIndex e(0); e < guts.getNumElements(); ++e) {
        const FlexibleElement& element = guts.getElement(e);
        for (int i = 0; i < element.getNumZPositions(); ++i)
            zSlots_.push_back(element.getZStart() + i);
    }
    // At rest: the potential energy does not depend on the rates, its gradient is the forces of
    // the loads alone.
    state.updU() = 0;
    SimTK::Vector& z = state.updZ(beams.getMySubsystemIndex());
    for (FlexibleElementIndex e(0); e < guts.getNumElements(); ++e) {
        const FlexibleElement& element = guts.getElement(e);
        for (int i = element.getNumZPositions(); i < element.getNumZ(); ++i)
            z[element.getZStart() + i] = 0;
    }
}

Eigen::VectorXd StaticsProblem::get() const {
    Eigen::VectorXd x(size());
    for (int i = 0; i < nq_; ++i) x(i) = state_.getQ()[qSlots_[i]];
    const SimTK::Vector& z = state_.getZ(beams_.getMySubsystemIndex());
    for (std::size_t i = 0; i < zSlots_.size(); ++i) x(nq_ + i) = z[zSlots_[i]];
    return x;
}

bool StaticsProblem::set(const Eigen::VectorXd& x) {
    if (!x.allFinite()) return false;
    for (int i = 0; i < nq_; ++i) state_.updQ()[qSlots_[i]] = x(i);
    SimTK::Vector& z = state_.updZ(beams_.getMySubsystemIndex());
    for (std::size_t i = 0; i < zSlots_.size(); ++i) z[zSlots_[i]] = x(nq_ + i);
    try {
        // A tip map that cannot be inverted (or a number beyond the model's range) throws here
        // for an inextensible beam, in the projection; for the others in the first use of
        // their elastic coordinates (energy() and gradient() catch it there).
        beams_.projectConstraints(state_);
        // At rest (u = 0) Velocity costs little, and an element may compute its energy from
        // kinematics it realizes together with the rates.
        beams_.getMultibodySystem().realize(state_, SimTK::Stage::Velocity);
    } catch (const std::exception&) {
        return false;
    }
    return true;
}

double StaticsProblem::energy(const Eigen::VectorXd& x) {
    if (!set(x)) return std::numeric_limits<double>::infinity();
    try {
        return calcEnergy();
    } catch (const std::exception&) {  // not a configuration of the model
        return std::numeric_limits<double>::infinity();
    }
}

double StaticsProblem::calcEnergy() const {
    const auto& guts = SubsystemAccess::getGuts(beams_);
    const SimTK::SimbodyMatterSubsystem& matter = beams_.getMultibodySystem().getMatterSubsystem();
    const Vec3 gravity = guts.makeContext(state_).gravity;
    // The beams' energy (strain, their weight, minus what Force::Gravity gives the Simbody
    // bodies' mass shares), plus Force::Gravity on every Simbody body, plus the loads.
    double energy = guts.calcPotentialEnergy(state_);
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& body = matter.getMobilizedBody(b);
        energy -= body.getBodyMass(state_) * ~gravity * body.findMassCenterLocationInGround(state_);
    }
    for (const DeadForce& f : forces_)
        energy -= ~f.force * f.body.findStationLocationInGround(state_, f.station);
    for (const CoordinateMoment& m : moments_) energy -= m.moment * m.body.getOneQ(state_, m.coordinate);
    return energy;
}

bool StaticsProblem::calcExactGradient(Eigen::VectorXd& gradient) const {
    const auto& guts = SubsystemAccess::getGuts(beams_);
    const SimTK::SimbodyMatterSubsystem& matter = beams_.getMultibodySystem().getMatterSubsystem();
    const ElementContext context = guts.makeContext(state_);
    const Vec3& g = context.gravity;
    // Generalized forces of every load at rest, as virtual work: spatial forces at the body
    // origins (Ground), mobility forces, and forces on the Z positions.
    SimTK::Vector_<SpatialVec> bodyForces(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector mobilityForces(state_.getNU(), 0.0);
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& body = matter.getMobilizedBody(b);
        const Vec3 weight = body.getBodyMass(state_) * g;
        const Vec3 arm = body.findMassCenterLocationInGround(state_) - body.getBodyOriginLocation(state_);
        bodyForces[b] += SpatialVec(arm % weight, weight);
    }
    for (const DeadForce& f : forces_) {
        const Vec3 arm = f.body.findStationLocationInGround(state_, f.station) -
                         f.body.getBodyOriginLocation(state_);
        bodyForces[f.body.getMobilizedBodyIndex()] += SpatialVec(arm % f.force, f.force);
    }
    Eigen::VectorXd zForces = Eigen::VectorXd::Zero(Eigen::Index(zSlots_.size()));
    struct Dependent {
        SimTK::QIndex q;
        StaticForces::Dependence on;
        int zSlot;  // the element's first Z position in zForces
    };
    std::vector<Dependent> dependents;
    int zSlot = 0;
    for (FlexibleElementIndex e(0); e < guts.getNumElements(); ++e) {
        const FlexibleElement& element = guts.getElement(e);
        StaticForces forces;
        if (!element.calcStaticForces(state_, context, guts.getElementZ(state_, e), forces))
            return false;
        for (const auto& f : forces.bodies) bodyForces[f.first] += f.second;
        for (const auto& f : forces.mobilities) mobilityForces[f.first] += f.second;
        const int positions = element.getNumZPositions();
        zForces.segment(zSlot, positions) += forces.zPositions;
        const std::vector<SimTK::QIndex> dependentQ = element.getDependentQ(state_);
        for (std::size_t i = 0; i < dependentQ.size(); ++i)
            dependents.push_back({dependentQ[i], forces.dependents[i], zSlot});
        zSlot += positions;
    }
    SimTK::Vector transmitted;  // J^T F
    matter.multiplyBySystemJacobianTranspose(state_, bodyForces, transmitted);
    mobilityForces += transmitted;
    // qdot = N u, so the forces conjugate to q are N^-T times those conjugate to u.
    SimTK::Vector coordinateForces;
    matter.multiplyByNInv(state_, /*transpose*/ true, mobilityForces, coordinateForces);
    for (const CoordinateMoment& m : moments_)
        coordinateForces[m.body.getFirstQIndex(state_) + m.coordinate] += m.moment;

    // dV = -forces; then V(x) = V(q_indep, q_dep(q_indep, z), z): the chain rule.
    Eigen::VectorXd dVdq(state_.getNQ());
    for (int q = 0; q < state_.getNQ(); ++q) dVdq(q) = -coordinateForces[q];
    Eigen::VectorXd dVdz = -zForces;
    gradient.resize(size());
    for (int i = 0; i < nq_; ++i) gradient(i) = dVdq(qSlots_[i]);
    gradient.tail(dVdz.size()) = dVdz;
    for (const Dependent& d : dependents) {
        const double dVdDependent = dVdq(int(d.q));
        for (const auto& along : d.on.q) gradient(slotOfQ_[int(along.first)]) += dVdDependent * along.second;
        gradient.segment(nq_ + d.zSlot, d.on.zPositions.size()) += dVdDependent * d.on.zPositions;
    }
    return true;
}

Eigen::VectorXd StaticsProblem::gradient(const Eigen::VectorXd& x) {
    const Eigen::VectorXd notAConfiguration =
        Eigen::VectorXd::Constant(size(), std::numeric_limits<double>::quiet_NaN());
    if (!set(x)) return notAConfiguration;
    Eigen::VectorXd g;
    try {
        if (calcExactGradient(g)) return g;
    } catch (const std::exception&) {
        return notAConfiguration;
    }
    return differenceGradient(x, 1e-6);
}

Eigen::VectorXd StaticsProblem::differenceGradient(const Eigen::VectorXd& x, double h) {
    Eigen::VectorXd g(size());
    for (int i = 0; i < size(); ++i) {
        Eigen::VectorXd a = x, b = x;
        a(i) += h, b(i) -= h;
        g(i) = (energy(a) - energy(b)) / (2 * h);
    }
    set(x);
    return g;
}

Eigen::MatrixXd StaticsProblem::hessian(const Eigen::VectorXd& x, double h) {
    Eigen::MatrixXd H(size(), size());
    for (int i = 0; i < size(); ++i) {
        Eigen::VectorXd a = x, b = x;
        a(i) += h, b(i) -= h;
        H.col(i) = (gradient(a) - gradient(b)) / (2 * h);
    }
    set(x);
    return 0.5 * (H + H.transpose());
}

}  // namespace internal
}  // namespace flexbeam
