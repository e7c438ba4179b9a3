#include "flexbeam/FlexibleBeamSubsystem.h"

#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "FlexibleBeamSubsystemGuts.h"

namespace flexbeam {

using SimTK::SpatialVec;
using SimTK::Stage;
using SimTK::State;
using internal::FlexibleElementIndex;

namespace {

/** The joint solves index the linearization by the element's interface without bounds checks
(Eigen's are off in the library): an element that returns the wrong sizes is refused. */
void checkSizes(const internal::InterfaceLinearization& lin,
                const internal::FlexibleElement& element) {
    const int n = element.getInterface().size(), m = element.getNumConstraints();
    const int z = element.getNumZ();
    const bool ok =
        lin.inertia.rows() == n && lin.inertia.cols() == n && lin.rhs.size() == n &&
        lin.zdotBias.size() == z && lin.zdotGain.rows() == z && lin.zdotGain.cols() == n &&
        (m == 0 || (lin.constraintForce.rows() == n && lin.constraintForce.cols() == m &&
                    lin.constraintRow.rows() == m && lin.constraintRow.cols() == n &&
                    lin.constraintSelf.rows() == m && lin.constraintSelf.cols() == m &&
                    lin.constraintBias.size() == m && lin.zdotConstraintGain.rows() == z &&
                    lin.zdotConstraintGain.cols() == m));
    if (!ok)
        throw std::logic_error("the element's linearization does not match its interface (" +
                               std::to_string(n) + " accelerations, " + std::to_string(m) +
                               " constraints, " + std::to_string(z) + " z)");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Guts
// ---------------------------------------------------------------------------------------------

FlexibleBeamSubsystem::Guts::Guts() : SimTK::ForceSubsystem::Guts("FlexibleBeamSubsystem", "0.1") {}

FlexibleElementIndex FlexibleBeamSubsystem::Guts::adoptElement(
    std::shared_ptr<internal::FlexibleElement> element) {
    if (!element) throw std::invalid_argument("FlexibleBeamSubsystem::adoptElement: null element");
    elements_.push_back(std::move(element));
    invalidateSubsystemTopologyCache();
    return FlexibleElementIndex(getNumElements() - 1);
}

Eigen::VectorXd FlexibleBeamSubsystem::Guts::getElementZ(const State& s,
                                                         FlexibleElementIndex e) const {
    return elements_[e]->getZ(s);
}

void FlexibleBeamSubsystem::Guts::findGravityForces() const {
    // Gravity acts on the elements' own mass (not Simbody bodies): every Force::Gravity and
    // Force::UniformGravity of every GeneralForceSubsystem. Found once per topology, read per
    // evaluation.
    gravityForces_.clear();
    const SimTK::MultibodySystem& system = getMultibodySystem();
    for (SimTK::SubsystemIndex i(0); i < system.getNumSubsystems(); ++i) {
        const SimTK::Subsystem& sub = system.getSubsystem(i);
        // Simbody 3.7's GeneralForceSubsystem::isInstanceOf() accepts any force subsystem, so
        // its guts are recognized by name as well.
        if (!SimTK::ForceSubsystem::isInstanceOf(sub) ||
            std::string(sub.getName()) != "GeneralForceSubsystem")
            continue;
        const auto& forces =
            SimTK::GeneralForceSubsystem::downcast(SimTK::ForceSubsystem::downcast(sub));
        for (SimTK::ForceIndex f(0); f < forces.getNumForces(); ++f) {
            const SimTK::Force& force = forces.getForce(f);
            if (SimTK::Force::Gravity::isInstanceOf(force)) gravityForces_.push_back({i, f, false});
            else if (SimTK::Force::UniformGravity::isInstanceOf(force))
                gravityForces_.push_back({i, f, true});
        }
    }
}

internal::ElementContext FlexibleBeamSubsystem::Guts::makeContext(const State& s) const {
    const SimTK::MultibodySystem& system = getMultibodySystem();
    SimTK::Vec3 gravity(0);
    for (const GravityForce& g : gravityForces_) {
        // Recognized at Topology stage; a handle downcast needs no check here.
        const auto& forces =
            static_cast<const SimTK::GeneralForceSubsystem&>(system.getSubsystem(g.subsystem));
        if (forces.isForceDisabled(s, g.index)) continue;
        const SimTK::Force& force = forces.getForce(g.index);
        gravity += g.uniform ? static_cast<const SimTK::Force::UniformGravity&>(force).getGravity()
                             : static_cast<const SimTK::Force::Gravity&>(force).getGravityVector(s);
    }
    return {system, gravity};
}

int FlexibleBeamSubsystem::Guts::realizeSubsystemTopologyImpl(State& s) const {
    // The pre-solve must see every other force: MultibodySystem realizes force subsystems in
    // the order they were added, so nothing that applies forces may come after this one.
    const SimTK::System& system = getSystem();
    for (SimTK::SubsystemIndex i(getMySubsystemIndex() + 1); i < system.getNumSubsystems(); ++i)
        if (SimTK::ForceSubsystem::isInstanceOf(system.getSubsystem(i)))
            throw std::logic_error(
                "FlexibleBeamSubsystem must be the last force subsystem of its MultibodySystem, "
                "but force subsystem '" + std::string(system.getSubsystem(i).getName()) +
                "' was added after it. Create the FlexibleBeamSubsystem after every other force "
                "subsystem (e.g. after GeneralForceSubsystem).");

    const SimTK::MultibodySystem& mbs = getMultibodySystem();
    findGravityForces();
    SimTK::ZIndex z(0);
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e) {
        elements_[e]->checkTopology(mbs);
        elements_[e]->assignZ(getMySubsystemIndex(), z);
        z = SimTK::ZIndex(z + elements_[e]->getNumZ());
    }
    SimTK::Vector zInit(z, 0.0);
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e) {
        const Eigen::VectorXd d = elements_[e]->getDefaultZ();
        for (int i = 0; i < d.size(); ++i) zInit[elements_[e]->getZStart() + i] = d(i);
    }
    if (z > 0) allocateZ(s, zInit);
    for (const auto& element : elements_) element->allocateCache(s, getMySubsystemIndex());
    couplingIndex_ = allocateCacheEntry(s, Stage::Dynamics, new SimTK::Value<CouplingCache>());
    residualIndex_ = allocateCacheEntry(s, Stage::Acceleration, new SimTK::Value<SimTK::Real>(0));
    return 0;
}

int FlexibleBeamSubsystem::Guts::realizeSubsystemModelImpl(State& s) const {
    // Mobility indices exist from Model stage on (Simbody assigns them in realizeModel).
    interfaceStart_.assign(elements_.size(), 0);
    int interface = 0;
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e) {
        elements_[e]->resolveInterface(s);
        interfaceStart_[e] = interface;
        interface += elements_[e]->getInterface().size();
    }
    interfaceSize_ = interface;
    constraintStart_.assign(elements_.size(), 0);
    numConstraints_ = 0;
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e) {
        constraintStart_[e] = numConstraints_;
        numConstraints_ += elements_[e]->getNumConstraints();
    }
    std::vector<const internal::ElementInterface*> interfaces;
    std::vector<int> elementConstraints;
    for (const auto& element : elements_) {
        interfaces.push_back(&element->getInterface());
        elementConstraints.push_back(element->getNumConstraints());
    }
    treeSolve_.plan(getMultibodySystem().getMatterSubsystem(), s, interfaces, elementConstraints,
                    interfaceStart_, constraintStart_);
    return 0;
}

Eigen::VectorXd FlexibleBeamSubsystem::Guts::gatherAccelerations(
    const SimTK::Vector& udot, const SimTK::Vector_<SpatialVec>& A_GB) const {
    Eigen::VectorXd acc;
    gatherAccelerations(udot, A_GB, acc);
    return acc;
}

void FlexibleBeamSubsystem::Guts::gatherAccelerations(const SimTK::Vector& udot,
                                                      const SimTK::Vector_<SpatialVec>& A_GB,
                                                      Eigen::VectorXd& acc) const {
    acc.resize(interfaceSize_);
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e) {
        const internal::ElementInterface& in = elements_[e]->getInterface();
        int k = interfaceStart_[e];
        for (SimTK::MobilizedBodyIndex b : in.bodies)
            for (int part = 0; part < 2; ++part)
                for (int i = 0; i < 3; ++i) acc(k++) = A_GB[b][part][i];
        for (SimTK::UIndex u : in.mobilities) acc(k++) = udot[u];
    }
}

void FlexibleBeamSubsystem::Guts::scatterForces(const Eigen::VectorXd& forces,
                                                SimTK::Vector& mobilityForces,
                                                SimTK::Vector_<SpatialVec>& bodyForces) const {
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e) {
        const internal::ElementInterface& in = elements_[e]->getInterface();
        int k = interfaceStart_[e];
        for (SimTK::MobilizedBodyIndex b : in.bodies)
            for (int part = 0; part < 2; ++part)
                for (int i = 0; i < 3; ++i) bodyForces[b][part][i] += forces(k++);
        for (SimTK::UIndex u : in.mobilities) mobilityForces[u] += forces(k++);
    }
}

void FlexibleBeamSubsystem::Guts::projectConstraints(State& s) const {
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e)
        elements_[e]->projectConstraints(s, getElementZ(s, e));
}

void FlexibleBeamSubsystem::Guts::writeZDot(const State& s, const CouplingCache& cache,
                                            const Eigen::VectorXd& acc) const {
    SimTK::Vector& zdot = updZDot(s);
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e) {
        const internal::InterfaceLinearization& lin = cache.elements[e];
        const auto accE = acc.segment(interfaceStart_[e], lin.zdotGain.cols());
        const int mc = elements_[e]->getNumConstraints();
        const auto muE = cache.multipliers.segment(constraintStart_[e], mc);
        for (int i = 0; i < lin.zdotBias.size(); ++i)  // row by row: no temporaries
            zdot[elements_[e]->getZStart() + i] =
                lin.zdotBias(i) + lin.zdotGain.row(i).dot(accE) +
                (mc > 0 ? lin.zdotConstraintGain.row(i).dot(muE) : 0.0);
    }
}

void FlexibleBeamSubsystem::Guts::addFrameJacobianRows(const State& s,
                                                       const SimTK::MobilizedBody& body,
                                                       Eigen::MatrixXd& J, int row) const {
    // V_GB at B's origin = sum over B and its ancestors A of A's hinge columns (H_PA_G, at A's
    // origin, in Ground) shifted rigidly to B's origin: the frame Jacobian from Position-stage
    // cache entries, without Simbody's general (allocating) calcFrameJacobian.
    const SimTK::Vec3& p_GB = body.getBodyOriginLocation(s);
    for (const SimTK::MobilizedBody* a = &body; !a->isGround(); a = &a->getParentMobilizedBody()) {
        const SimTK::Vec3 r = p_GB - a->getBodyOriginLocation(s);
        const int first = a->getFirstUIndex(s);
        for (int ux = 0; ux < a->getNumU(s); ++ux) {
            const SimTK::SpatialVec H = a->getHCol(s, SimTK::MobilizerUIndex(ux));
            const SimTK::Vec3 v = H[1] + H[0] % r;
            for (int i = 0; i < 3; ++i) {
                J(row + i, first + ux) = H[0][i];
                J(row + 3 + i, first + ux) = v[i];
            }
        }
    }
}

bool FlexibleBeamSubsystem::Guts::hasEnabledConstraints(const State& s) const {
    const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
    for (SimTK::ConstraintIndex c(0); c < matter.getNumConstraints(); ++c)
        if (!matter.getConstraint(c).isDisabled(s)) return true;
    return false;
}

void FlexibleBeamSubsystem::Guts::solveByProbes(const State& s, CouplingCache& work) const {
    // Simbody's constrained response to forces is affine: acc = acc0 + Psi F, with acc0 from
    // every other applied force (constraints and prescribed motion included) and Psi column by
    // column, one constrained solve per unit interface force. Every element states
    // F = rhs - D acc + B mu and 0 = C acc + S mu + c; jointly (docs/simbody.md §2.2-2.3):
    //   [I + D Psi  -B] [F ]   [rhs - D acc0]
    //   [  C Psi     S] [mu] = [-c - C acc0 ]
    // D is block diagonal, so D Psi is formed block by block.
    const SimTK::MultibodySystem& mbs = getMultibodySystem();
    const SimTK::SimbodyMatterSubsystem& matter = mbs.getMatterSubsystem();
    const int N = interfaceSize_, m = numConstraints_;
    const SimTK::Vector& otherMobility = mbs.getMobilityForces(s, Stage::Dynamics);
    const SimTK::Vector_<SpatialVec>& otherBody = mbs.getRigidBodyForces(s, Stage::Dynamics);
    SimTK::Vector udot;
    SimTK::Vector_<SpatialVec> A_GB;
    matter.calcAcceleration(s, otherMobility, otherBody, udot, A_GB);
    work.acc0 = gatherAccelerations(udot, A_GB);
    work.Psi.resize(N, N);
    for (int j = 0; j < N; ++j) {
        SimTK::Vector mobility = otherMobility;
        SimTK::Vector_<SpatialVec> body = otherBody;
        scatterForces(Eigen::VectorXd::Unit(N, j), mobility, body);
        matter.calcAcceleration(s, mobility, body, udot, A_GB);
        work.Psi.col(j) = gatherAccelerations(udot, A_GB) - work.acc0;
    }
    const Eigen::VectorXd& acc0 = work.acc0;
    const Eigen::MatrixXd& Psi = work.Psi;
    Eigen::MatrixXd& A = work.A;
    Eigen::VectorXd& b = work.b;
    A.setIdentity(N + m, N + m);
    b.resize(N + m);
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e) {
        const int n = elements_[e]->getInterface().size(), k = interfaceStart_[e];
        const internal::InterfaceLinearization& lin = work.elements[e];
        A.block(k, 0, n, N).noalias() += lin.inertia * Psi.middleRows(k, n);
        b.segment(k, n) = lin.rhs - lin.inertia * acc0.segment(k, n);
        const int mc = elements_[e]->getNumConstraints(), c = N + constraintStart_[e];
        if (mc == 0) continue;
        A.block(k, c, n, mc) = -lin.constraintForce;
        A.block(c, 0, mc, N).noalias() = lin.constraintRow * Psi.middleRows(k, n);
        A.block(c, c, mc, mc) = lin.constraintSelf;
        b.segment(c, mc) = -lin.constraintBias - lin.constraintRow * acc0.segment(k, n);
    }
    work.lu.compute(A);
    work.solution = work.lu.solve(b);
    work.forces = work.solution.head(N);
    work.multipliers = work.solution.tail(m);
    work.predicted = acc0 + Psi * work.forces;
}

void FlexibleBeamSubsystem::Guts::solveInMobilitySpace(const State& s, CouplingCache& work) const {
    // A tree: acc = acc0 + J M^-1 J^T F, J the interface Jacobian (frame Jacobians of the
    // interface bodies at their origins, unit rows for the interface mobilities); M^-1 acts on
    // the free mobilities only, which is exactly Simbody's response under prescribed motion.
    // With y = J^T F (a generalized force, nu entries) the joint equations become
    //   [I + sum_e J_e^T D_e J_e M^-1   -sum_e J_e^T B_e] [y ]   [sum_e J_e^T (rhs_e - D_e acc0_e)]
    //   [C_e J_e M^-1                    S_e            ] [mu] = [-c_e - C_e acc0_e              ]
    // of size nu + constraints instead of N + constraints (docs/simbody.md §2.2): for beams in
    // series nu = 3 or 6 per beam against 9 or 12 interface coordinates. Then
    // acc = acc0 + J M^-1 y and F_e = rhs_e - D_e acc_e + B_e mu_e.
    const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
    const int N = interfaceSize_, m = numConstraints_, nu = matter.getNumMobilities();
    Eigen::MatrixXd& J = work.J;
    J.setZero(N, nu);
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e) {
        const internal::ElementInterface& in = elements_[e]->getInterface();
        int k = interfaceStart_[e];
        for (SimTK::MobilizedBodyIndex b : in.bodies) {
            addFrameJacobianRows(s, matter.getMobilizedBody(b), J, k);
            k += 6;
        }
        for (SimTK::UIndex u : in.mobilities) J(k++, int(u)) = 1;
    }
    // M^-1 column by column, then J M^-1. Simbody's M^-1 has zero rows and columns for the
    // mobilities whose acceleration is known (prescribed or locked), so those columns are not
    // solved for: a prescribed hub costs nothing here.
    SimTK::Vector unit(nu, 0.0), column(nu);
    Eigen::MatrixXd& MInv = work.MInv;
    MInv.setZero(nu, nu);
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& body = matter.getMobilizedBody(b);
        if (body.getUDotMotionMethod(s) != SimTK::Motion::Free) continue;
        const int first = int(body.getFirstUIndex(s));
        for (int j = first; j < first + body.getNumU(s); ++j) {
            unit[j] = 1;
            matter.multiplyByMInv(s, unit, column);
            unit[j] = 0;
            for (int u = 0; u < nu; ++u) MInv(u, j) = column[u];
        }
    }
    work.JMInv.noalias() = J * MInv;

    Eigen::MatrixXd& A = work.A;
    Eigen::VectorXd& b = work.b;
    A.setIdentity(nu + m, nu + m);
    b.setZero(nu + m);
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e) {
        const int n = elements_[e]->getInterface().size(), k = interfaceStart_[e];
        const internal::InterfaceLinearization& lin = work.elements[e];
        const auto Je = J.middleRows(k, n);
        A.topLeftCorner(nu, nu).noalias() +=
            Je.transpose() * (lin.inertia * work.JMInv.middleRows(k, n));
        b.head(nu).noalias() += Je.transpose() * (lin.rhs - lin.inertia * work.acc0.segment(k, n));
        const int mc = elements_[e]->getNumConstraints(), c = nu + constraintStart_[e];
        if (mc == 0) continue;
        A.block(0, c, nu, mc).noalias() = -(Je.transpose() * lin.constraintForce);
        A.block(c, 0, mc, nu).noalias() = lin.constraintRow * work.JMInv.middleRows(k, n);
        A.block(c, c, mc, mc) = lin.constraintSelf;
        b.segment(c, mc) = -lin.constraintBias - lin.constraintRow * work.acc0.segment(k, n);
    }
    work.lu.compute(A);
    work.solution = work.lu.solve(b);
    work.multipliers = work.solution.tail(m);
    work.predicted = work.acc0;
    work.predicted.noalias() += work.JMInv * work.solution.head(nu);
    work.forces.resize(N);
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e) {
        const int n = elements_[e]->getInterface().size(), k = interfaceStart_[e];
        const internal::InterfaceLinearization& lin = work.elements[e];
        work.forces.segment(k, n) = lin.rhs - lin.inertia * work.predicted.segment(k, n);
        const int mc = elements_[e]->getNumConstraints();
        if (mc > 0)
            work.forces.segment(k, n) +=
                lin.constraintForce * work.multipliers.segment(constraintStart_[e], mc);
    }
}

void FlexibleBeamSubsystem::Guts::calcUnconstrainedAcc0(const State& s, CouplingCache& work) const {
    const SimTK::MultibodySystem& mbs = getMultibodySystem();
    mbs.getMatterSubsystem().calcAccelerationIgnoringConstraints(
        s, mbs.getMobilityForces(s, Stage::Dynamics), mbs.getRigidBodyForces(s, Stage::Dynamics),
        work.udot0, work.A_GB0);
    gatherAccelerations(work.udot0, work.A_GB0, work.acc0);
}

bool FlexibleBeamSubsystem::Guts::solveOnTree(const State& s, CouplingCache& work) const {
    // The same equations as solveInMobilitySpace, by the articulated-body recursion of
    // TreeJointSolve (docs/simbody.md §2.4).
    if (!treeSolve_.isPlanned()) return false;
    work.forces.resize(interfaceSize_);
    work.multipliers.resize(numConstraints_);
    return treeSolve_.solve(getMultibodySystem().getMatterSubsystem(), s, work.elements,
                            work.acc0, work.tree, work.predicted, work.forces, work.multipliers);
}

bool FlexibleBeamSubsystem::Guts::solvedOnTree(const State& s) const {
    return SimTK::Value<CouplingCache>::downcast(getCacheEntry(s, couplingIndex_)).get().onTree;
}

internal::InterfaceLinearization FlexibleBeamSubsystem::Guts::linearizeElement(
    const State& s, const internal::ElementContext& context, FlexibleElementIndex e) const {
    const internal::FlexibleElement& element = *elements_[e];
    try {
        internal::InterfaceLinearization lin = element.linearize(s, context, getElementZ(s, e));
        checkSizes(lin, element);
        element.evaluationFailures.succeeded(s.getTime());
        return lin;
    } catch (const std::exception& failure) {
        std::ostringstream message;
        message << "FlexBeam: element " << int(e) << " (" << element.describe()
                << ") could not be evaluated at t = " << s.getTime() << " s: " << failure.what();
        // Simbody's integrators discard the text of an exception thrown while they evaluate a
        // step and report only "Unable to advance time": say it where the user sees it, once,
        // but only when the failures outlast the retries of a rejected trial step (an
        // integrator's trial states may be far out of range while every accepted one is in it).
        if (element.evaluationFailures.failed(s.getTime()))
            std::cerr << message.str() << " (said once per element)\n";
        throw std::runtime_error(message.str());
    }
}

int FlexibleBeamSubsystem::Guts::realizeSubsystemDynamicsImpl(const State& s) const {
    if (elements_.empty()) return 0;
    const SimTK::MultibodySystem& mbs = getMultibodySystem();
    // Work arrays live in the Dynamics cache entry: an evaluation reuses their storage (large
    // temporaries allocated and freed per evaluation cost page faults for long series).
    CouplingCache& cache =
        SimTK::Value<CouplingCache>::updDowncast(updCacheEntry(s, couplingIndex_)).upd();
    const internal::ElementContext context = makeContext(s);
    cache.elements.resize(elements_.size());
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e)
        cache.elements[e] = linearizeElement(s, context, e);
    cache.onTree = false;
    if (hasEnabledConstraints(s)) {
        solveByProbes(s, cache);
    } else {
        calcUnconstrainedAcc0(s, cache);  // shared by both tree solves
        cache.onTree = jointSolve_ == JointSolve::Automatic && solveOnTree(s, cache);
        if (!cache.onTree) solveInMobilitySpace(s, cache);
    }
    scatterForces(cache.forces, mbs.updMobilityForces(s, Stage::Dynamics),
                  mbs.updRigidBodyForces(s, Stage::Dynamics));
    markCacheValueRealized(s, couplingIndex_);
    writeZDot(s, cache, cache.predicted);  // zdot is valid from Dynamics; refreshed at Acceleration
    return 0;
}

int FlexibleBeamSubsystem::Guts::realizeSubsystemAccelerationImpl(const State& s) const {
    if (elements_.empty()) return 0;
    const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
    CouplingCache& cache =  // writable for its Acceleration-stage work arrays only
        SimTK::Value<CouplingCache>::updDowncast(updCacheEntry(s, couplingIndex_)).upd();
    SimTK::Vector_<SpatialVec>& A_GB = cache.A_GBActual;
    A_GB.resize(matter.getNumBodies());  // only the interface bodies' entries are read
    for (const auto& element : elements_)
        for (SimTK::MobilizedBodyIndex b : element->getInterface().bodies)
            A_GB[b] = matter.getMobilizedBody(b).getBodyAcceleration(s);
    Eigen::VectorXd& actual = cache.actual;
    gatherAccelerations(matter.getUDot(s), A_GB, actual);
    SimTK::Value<SimTK::Real>::updDowncast(updCacheEntry(s, residualIndex_)) =
        (actual - cache.predicted).lpNorm<Eigen::Infinity>();
    markCacheValueRealized(s, residualIndex_);
    writeZDot(s, cache, actual);
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e)
        elements_[e]->checkValidity(s, getElementZ(s, e), /*accepted*/ false);
    return 0;
}

int FlexibleBeamSubsystem::Guts::realizeSubsystemReportImpl(const State& s) const {
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e)
        elements_[e]->checkValidity(s, getElementZ(s, e), /*accepted*/ true);
    return 0;
}

SimTK::Real FlexibleBeamSubsystem::Guts::getCouplingResidual(const State& s) const {
    if (elements_.empty()) return 0;
    return SimTK::Value<SimTK::Real>::downcast(getCacheEntry(s, residualIndex_));
}

SimTK::Real FlexibleBeamSubsystem::Guts::calcPotentialEnergy(const State& s) const {
    const internal::ElementContext context = makeContext(s);
    SimTK::Real energy = 0;
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e)
        energy += elements_[e]->calcPotentialEnergy(s, context, getElementZ(s, e));
    return energy;
}

SimTK::Real FlexibleBeamSubsystem::Guts::calcElementKineticEnergy(const State& s) const {
    SimTK::Real energy = 0;
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e)
        energy += elements_[e]->calcKineticEnergy(s, getElementZ(s, e));
    return energy;
}

int FlexibleBeamSubsystem::Guts::calcDecorativeGeometryAndAppendImpl(
    const State& s, Stage stage, SimTK::Array_<SimTK::DecorativeGeometry>& geometry) const {
    if (stage != Stage::Position) return 0;
    for (FlexibleElementIndex e(0); e < getNumElements(); ++e)
        elements_[e]->appendDecorations(s, getElementZ(s, e), geometry);
    return 0;
}

// ---------------------------------------------------------------------------------------------
// Handle
// ---------------------------------------------------------------------------------------------

FlexibleBeamSubsystem::FlexibleBeamSubsystem(SimTK::MultibodySystem& system) {
    adoptSubsystemGuts(new Guts());
    system.addForceSubsystem(*this);  // the system takes ownership of the guts
}

bool FlexibleBeamSubsystem::isInstanceOf(const SimTK::ForceSubsystem& s) {
    return dynamic_cast<const Guts*>(&s.getRep()) != nullptr;
}
const FlexibleBeamSubsystem& FlexibleBeamSubsystem::downcast(const SimTK::ForceSubsystem& s) {
    if (!isInstanceOf(s)) throw std::invalid_argument("not a FlexibleBeamSubsystem");
    return static_cast<const FlexibleBeamSubsystem&>(s);
}
FlexibleBeamSubsystem& FlexibleBeamSubsystem::updDowncast(SimTK::ForceSubsystem& s) {
    if (!isInstanceOf(s)) throw std::invalid_argument("not a FlexibleBeamSubsystem");
    return static_cast<FlexibleBeamSubsystem&>(s);
}

const FlexibleBeamSubsystem::Guts& FlexibleBeamSubsystem::getGuts() const {
    return dynamic_cast<const Guts&>(getRep());
}
FlexibleBeamSubsystem::Guts& FlexibleBeamSubsystem::updGuts() {
    return dynamic_cast<Guts&>(updRep());
}

int FlexibleBeamSubsystem::getNumElements() const { return getGuts().getNumElements(); }
const SimTK::MultibodySystem& FlexibleBeamSubsystem::getMultibodySystem() const {
    return getGuts().getMultibodySystem();
}
SimTK::Real FlexibleBeamSubsystem::calcKineticEnergy(const State& s) const {
    return getGuts().calcElementKineticEnergy(s);
}
SimTK::Real FlexibleBeamSubsystem::calcEnergy(const State& s) const {
    return getMultibodySystem().calcEnergy(s) + calcKineticEnergy(s);
}
SimTK::Real FlexibleBeamSubsystem::getCouplingResidual(const State& s) const {
    return getGuts().getCouplingResidual(s);
}
void FlexibleBeamSubsystem::projectConstraints(State& s) const { getGuts().projectConstraints(s); }

}  // namespace flexbeam
