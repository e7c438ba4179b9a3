#include "BeamElement.h"

#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "EigenSimTK.h"

namespace flexbeam {
namespace internal {

using SimTK::Vec3;

using Mat6 = Eigen::Matrix<double, 6, 6>;
// Interface-sized storage (6 + nb <= 12): on the stack, and small products by coefficients.
using InterfaceMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12>;
using InterfaceVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1>;

struct BeamElement::CondensedEquations {
    const Elastic* elastic = nullptr;  // the cached one (calcElastic)
    BeamDynamics dynamics;
    // x_I = E acc + e0, x_I = (alpha_B, a_B, pddot), acc = (A_F, pddot), E = diag(T, I_nb): the
    // beam frame's motion follows from F's through T, the tip mobilities' pass unchanged.
    Mat6 T;
    InterfaceVector e0;
    InterfaceMatrix interfaceInertia;  // dI: Schur complement of the modes
    InterfaceVector interfaceForce;    // b
    Eigen::MatrixXd modalCoupling;     // Mtilde_nI
    Eigen::VectorXd modalForce;        // ftilde_n
    Eigen::LDLT<Eigen::MatrixXd> modalMass;
    Eigen::MatrixXd modalCouplingSolved;  // Mnn^-1 Mtilde_nI
    Eigen::VectorXd modalForceSolved;     // Mnn^-1 ftilde_n
};

namespace {

// Products with E = diag(T, I_nb) (CondensedEquations) change only the frame block. Coefficient
// loops (lazyProduct): the operands are at most 12 wide, where Eigen's blocked products cost
// more in packing than in arithmetic.
template <class Derived>
typename Derived::PlainObject timesE(const Eigen::MatrixBase<Derived>& X, const Mat6& T) {
    typename Derived::PlainObject out = X;
    out.template leftCols<6>() = X.template leftCols<6>().lazyProduct(T);
    return out;
}

template <class Derived>
typename Derived::PlainObject transposeETimes(const Mat6& T, const Eigen::MatrixBase<Derived>& X) {
    typename Derived::PlainObject out = X;
    out.template topRows<6>() = T.transpose().lazyProduct(X.template topRows<6>());
    return out;
}

/** Why the tip mobilizer's pose p cannot be mapped back to boundary coordinates, from p and
the modes alone (no Newton solve): the tip's rotation and displacement relative to the beam
frame against the model's range. Planar p = (angle, x, y); spatial p = (body-fixed X-Y-Z
angles, translation), as TipPoseMap::inMobilizerCoordinates. */
template <class Pose>
std::string describeUnmappedTipPose(const ReducedBeam& model, const Pose& p,
                                    const Eigen::VectorXd& modes) {
    const bool planar = model.getOptions().variant == BeamVariant::Planar;
    double rotation, displacement;
    if (planar) {
        rotation = std::abs(p(0)), displacement = std::hypot(p(1), p(2));
    } else {
        // Body-fixed X-Y-Z: R = Rx(e1) Ry(e2) Rz(e3).
        const Eigen::Matrix3d R =
            (Eigen::AngleAxisd(p(0), Eigen::Vector3d::UnitX()) *
             Eigen::AngleAxisd(p(1), Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(p(2), Eigen::Vector3d::UnitZ())).toRotationMatrix();
        rotation = Eigen::AngleAxisd(R).angle();
        displacement = std::sqrt(p(3) * p(3) + p(4) * p(4) + p(5) * p(5));
    }
    std::ostringstream text;
    text << "its tip pose cannot be mapped back to boundary coordinates: the tip is rotated "
         << rotation << " rad relative to the beam frame (the model's validity range: "
         << ReducedBeam::kMaxTipRotation << " rad) and displaced " << displacement
         << " m (the beam is " << model.getLength() << " m long), with modal coordinates up to "
         << (modes.size() ? modes.cwiseAbs().maxCoeff() : 0.0) << "; ";
    if (rotation > ReducedBeam::kMaxTipRotation)
        text << "a state that far out (an integrator's trial step, or a motion too large for one "
                "beam) needs more beams in series (FlexibleBeamSeries) if it is real";
    else
        text << "the deformation is far outside what the second-order model represents";
    return text.str();
}

}  // namespace

BeamElement::BeamElement(const ReducedBeam& model, const SimTK::MobilizedBody& frameBody,
                         const SimTK::Transform& X_FB, bool frameBodyIsShare, double shareMass,
                         double shareInertia)
    : model_(model), frame_(frameBody), X_FB_(X_FB),
      shareMass_(shareMass), shareInertia_(shareInertia), frameBodyIsShare_(frameBodyIsShare),
      axialConstraint_(model.holdsAxialBoundaryCoordinate()),
      hasTip_(model.getNumBoundaryCoordinates() > 0) {
    // Drift of the inextensibility constraint decays at the beam's own slowest rate, so the
    // stabilization adds nothing faster than the dynamics it accompanies (simbody.md §3.5).
    if (axialConstraint_) stabilizationRate_ = model_.calcClampedFrequencies(1)(0);
}

void BeamElement::setTipBody(const SimTK::MobilizedBody& tip) {
    if (!hasTip_)
        throw std::logic_error("BeamElement::setTipBody: the model has no boundary coordinates");
    tip_ = tip;
    // The tip body's share is expressed through F and the tip mobilities (addMassShares), so
    // the interface is F's acceleration and the tip mobilities only.
    interface_.bodies = {frame_.getMobilizedBodyIndex()};
}

void BeamElement::setWithoutTipBody() {
    if (hasTip_)
        throw std::logic_error(
            "BeamElement::setWithoutTipBody: the model has boundary coordinates");
    interface_.bodies = {frame_.getMobilizedBodyIndex()};  // F's acceleration only
}

const SimTK::MobilizedBody& BeamElement::getTipBody() const {
    if (!hasTip_)
        throw std::invalid_argument(
            "FlexibleBeam: this beam has no tip body (it is reduced in cantilever modes, "
            "ReductionBasis::CantileverModes, the default when ReductionOptions::tip is "
            "TipAttachment::None, whose coordinates are its modes alone); set ReductionOptions::tip = TipAttachment::Body to join something to "
            "its tip, or read its tip with FlexibleBeam::calcTipTransformInBeamFrame");
    return tip_;
}

void BeamElement::checkTopology(const SimTK::MultibodySystem& system) const {
    if (&frame_.getMatterSubsystem().getSystem() != &system)
        throw std::invalid_argument(
            "FlexibleBeam: its frame body belongs to another MultibodySystem than its "
            "FlexibleBeamSubsystem; build the beam on a body of the subsystem's system");
    if (hasTip_ && model_.getOptions().basis == ReductionBasis::FreeTipModes)
        warnIfFreeTipIsLoaded(system.getMatterSubsystem());
}

std::string BeamElement::describeTipAttachment(const SimTK::SimbodyMatterSubsystem& matter) const {
    // Simbody builds the tree before any subsystem's Topology stage, and the matter subsystem
    // realizes its Topology (constraints' bodies included) before the force subsystems.
    const SimTK::MobilizedBodyIndex tip = tip_.getMobilizedBodyIndex();
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b)
        if (matter.getMobilizedBody(b).getParentMobilizedBody().getMobilizedBodyIndex() == tip)
            return "MobilizedBodyIndex " + std::to_string(int(b)) + " is mobilized from it";
    for (SimTK::ConstraintIndex c(0); c < matter.getNumConstraints(); ++c) {
        const SimTK::Constraint& constraint = matter.getConstraint(c);
        for (SimTK::ConstrainedBodyIndex k(0); k < constraint.getNumConstrainedBodies(); ++k)
            if (constraint.getMobilizedBodyFromConstrainedBody(k).getMobilizedBodyIndex() == tip)
                return "Constraint " + std::to_string(int(c)) + " acts on it";
        for (SimTK::ConstrainedMobilizerIndex k(0); k < constraint.getNumConstrainedMobilizers();
             ++k)
            if (constraint.getMobilizedBodyFromConstrainedMobilizer(k).getMobilizedBodyIndex() ==
                tip)
                return "Constraint " + std::to_string(int(c)) + " acts on its mobilities";
    }
    return "";
}

void BeamElement::warnIfFreeTipIsLoaded(const SimTK::SimbodyMatterSubsystem& matter) const {
    if (warnedLoadedFreeTip_.load(std::memory_order_relaxed)) return;
    const std::string attachment = describeTipAttachment(matter);
    if (attachment.empty() || warnedLoadedFreeTip_.exchange(true)) return;
    std::cerr << "FlexBeam warning: " << describe()
              << " is reduced in the free-tip basis (ReductionBasis::FreeTipModes), but its tip "
                 "body carries more than the beam: "
              << attachment
              << ". That basis has no curvature at the tip, so a moment there is resisted too "
                 "stiffly (its static rotation comes out about 10 % short; a tip force's "
                 "deflection is within 0.1 %). Reduce a beam whose tip is loaded with "
                 "ReductionBasis::CraigBampton (docs/theory.md §11). Said once per beam.\n";
}

void BeamElement::resolveInterface(const SimTK::State& state) {
    interface_.mobilities.clear();
    if (!hasTip_) return;
    const SimTK::UIndex first = tip_.getFirstUIndex(state);
    for (int i = 0; i < tip_.getNumU(state); ++i)
        interface_.mobilities.push_back(SimTK::UIndex(first + i));
    tipFirstQ_ = tip_.getFirstQIndex(state);
}

SimTK::Transform BeamElement::calcBeamFrame(const SimTK::State& state) const {
    return frame_.getBodyTransform(state) * X_FB_;
}

FrameMotion BeamElement::calcFrameMotion(const SimTK::State& state) const {
    const SimTK::Rotation R_GB = calcBeamFrame(state).R();
    const SimTK::SpatialVec& V_GF = frame_.getBodyVelocity(state);
    const Vec3 p_FB_G = frame_.getBodyTransform(state).R() * X_FB_.p();
    FrameMotion frame;
    frame.angularVelocity = toEigen(~R_GB * V_GF[0]);
    frame.linearVelocity = toEigen(~R_GB * (V_GF[1] + V_GF[0] % p_FB_G));  // B's origin
    return frame;
}

Eigen::VectorXd BeamElement::calcGeneralizedVelocity(const SimTK::State& state,
                                                     const Elastic& e) const {
    const FrameMotion frame = calcFrameMotion(state);
    Eigen::VectorXd w(6 + e.qdot.size());
    w << frame.angularVelocity, frame.linearVelocity, e.qdot;
    return w;
}

void BeamElement::allocateCache(SimTK::State& state, SimTK::SubsystemIndex subsystem) const {
    cacheSubsystem_ = subsystem;
    positionCache_ = state.allocateLazyCacheEntry(subsystem, SimTK::Stage::Position,
                                                  new SimTK::Value<ElasticCache>());
    velocityCache_ = state.allocateLazyCacheEntry(subsystem, SimTK::Stage::Velocity,
                                                  new SimTK::Value<ElasticCache>());
}

const BeamElement::Elastic& BeamElement::calcElastic(const SimTK::State& state,
                                                     const Eigen::VectorXd& z,
                                                     SimTK::Stage stage) const {
    const bool velocity = stage >= SimTK::Stage::Velocity;
    // The coordinates need q (valid from Time), the rates u (from Position): say so in the
    // beam's words rather than in those of the cache entry that would refuse them.
    SimTK_STAGECHECK_GE_ALWAYS(state.getSystemStage(),
                               velocity ? SimTK::Stage::Position : SimTK::Stage::Time,
                               velocity ? "FlexibleBeam (elastic rates: realize the state to "
                                          "Velocity)"
                                        : "FlexibleBeam (elastic coordinates: realize the state "
                                          "to Position)");
    const SimTK::CacheEntryIndex index = velocity ? velocityCache_ : positionCache_;
    if (state.isCacheValueRealized(cacheSubsystem_, index)) {
        const ElasticCache& cached =
            SimTK::Value<ElasticCache>::downcast(state.getCacheEntry(cacheSubsystem_, index)).get();
        if (areElasticInputs(cached.inputs, state, z, velocity)) return cached.elastic;
    }
    ElasticCache& entry =
        SimTK::Value<ElasticCache>::updDowncast(state.updCacheEntry(cacheSubsystem_, index)).upd();
    // In place, so that the entry keeps its storage; not realized until it is complete (the
    // Newton solve may throw half-way).
    state.markCacheValueNotRealized(cacheSubsystem_, index);
    computeElastic(state, z, stage, entry.elastic);
    recordElasticInputs(state, z, velocity, entry.inputs);
    state.markCacheValueRealized(cacheSubsystem_, index);
    return entry.elastic;
}

void BeamElement::recordElasticInputs(const SimTK::State& state, const Eigen::VectorXd& z,
                                      bool velocity, Eigen::VectorXd& inputs) const {
    // The positions need z's modes only (its head), the rates all of z.
    const int used = velocity ? int(z.size()) : model_.getNumNormalModes();
    const int nb = model_.getNumBoundaryCoordinates();
    inputs.resize(used + (velocity ? 2 : 1) * nb);
    inputs.head(used) = z.head(used);
    for (int i = 0; i < nb; ++i) inputs(used + i) = state.getQ()[tipFirstQ_ + i];
    if (velocity)
        for (int i = 0; i < nb; ++i)
            inputs(used + nb + i) = state.getU()[interface_.mobilities[i]];
}

bool BeamElement::areElasticInputs(const Eigen::VectorXd& inputs, const SimTK::State& state,
                                   const Eigen::VectorXd& z, bool velocity) const {
    const int used = velocity ? int(z.size()) : model_.getNumNormalModes();
    const int nb = model_.getNumBoundaryCoordinates();
    if (inputs.size() != used + (velocity ? 2 : 1) * nb || inputs.head(used) != z.head(used))
        return false;
    for (int i = 0; i < nb; ++i)
        if (inputs(used + i) != state.getQ()[tipFirstQ_ + i]) return false;
    if (velocity)
        for (int i = 0; i < nb; ++i)
            if (inputs(used + nb + i) != state.getU()[interface_.mobilities[i]]) return false;
    return true;
}

void BeamElement::computeElastic(const SimTK::State& state, const Eigen::VectorXd& z,
                                 SimTK::Stage stage, Elastic& e) const {
    const int nb = model_.getNumBoundaryCoordinates(), k = model_.getNumNormalModes(),
              n = nb + k;
    // The tip mobilizer's q and u (Planar, Bushing: nb of each), read in place.
    const auto tipQ = [&](int i) { return state.getQ()[tipFirstQ_ + i]; };
    const auto tipU = [&](int i) { return state.getU()[interface_.mobilities[i]]; };
    if (stage < SimTK::Stage::Velocity) {
        e.q.resize(n);
        e.q.tail(k) = z.head(k);
        if (nb == 0) return;  // the modes are all the coordinates
        Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> p(nb);
        for (int i = 0; i < nb; ++i) p(i) = tipQ(i);
        try {
            e.q.head(nb) = model_.solveBoundaryFromMobilizerTipPose(p, z.head(k));
        } catch (const std::runtime_error&) {  // the Newton solve: say what is out of range
            throw std::runtime_error(describeUnmappedTipPose(model_, p, z.head(k)));
        }
        return;
    }
    e.q = calcElastic(state, z, SimTK::Stage::Position).q;  // the Newton solve, done once
    if (nb == 0) {  // Gamma = I, gamma = 0
        e.qdot = z.tail(k);
        e.Gamma.setIdentity(n, n);
        e.gamma.setZero(n);
        return;
    }
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> JbInverse;
    calcCoordinateJacobian(e.q, e.Gamma, JbInverse);
    e.qdot.resize(n);
    for (int i = 0; i < nb; ++i) e.qdot(i) = tipU(i);
    e.qdot.tail(k) = z.tail(k);
    e.qdot = (e.Gamma * e.qdot).eval();  // qdot = Gamma ydot, ydot = (pdot, qbar_n dot)
    // d^2 p/dt^2 at yddot = 0: (qdot^T H_j qdot)_j.
    e.gamma.setZero(n);
    e.gamma.head(nb).noalias() = -JbInverse * model_.calcMobilizerTipPoseCurvature(e.qdot);
}

void BeamElement::calcCoordinateJacobian(const Eigen::VectorXd& q, Eigen::MatrixXd& Gamma,
                                         SmallMatrix& JbInverse) const {
    // P(qbar_b, qbar_n) = p (the mobilizer's q): d qbar_b = Jb^-1 (dp - Jn d qbar_n).
    const int nb = model_.getNumBoundaryCoordinates(), k = model_.getNumNormalModes(), n = nb + k;
    if (nb == 0) {
        Gamma.setIdentity(n, n);
        JbInverse.resize(0, 0);
        return;
    }
    const Eigen::MatrixXd J = model_.calcMobilizerTipPoseJacobian(q);
    // Fixed-size inverses: nb is 3 (Planar) or 6 (Spatial).
    if (nb == 3) JbInverse = Eigen::Matrix3d(J.leftCols<3>()).inverse();
    else JbInverse = Mat6(J.leftCols<6>()).inverse();
    Gamma.setZero(n, n);
    Gamma.topLeftCorner(nb, nb) = JbInverse;
    Gamma.topRightCorner(nb, k).noalias() = -JbInverse * J.rightCols(k);
    Gamma.bottomRightCorner(k, k).setIdentity();
}

void BeamElement::calcMobilities(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                 SimTK::Vector& p, SimTK::Vector& pdot, Eigen::VectorXd& z) const {
    const int k = model_.getNumNormalModes();
    z.resize(2 * k);
    z << q.tail(k), qdot.tail(k);
    if (!hasTip_) {
        p.resize(0), pdot.resize(0);
        return;
    }
    const Eigen::VectorXd pose = model_.calcMobilizerTipPose(q);
    const Eigen::VectorXd rate = model_.calcMobilizerTipPoseJacobian(q) * qdot;
    p.resize(int(pose.size())), pdot.resize(int(pose.size()));
    for (int i = 0; i < pose.size(); ++i) p[i] = pose(i), pdot[i] = rate(i);
}

BeamElement::CondensedEquations BeamElement::condenseModes(const SimTK::State& state,
                                                           const ElementContext& context,
                                                           const Eigen::VectorXd& z) const {
    const int nb = model_.getNumBoundaryCoordinates(), k = model_.getNumNormalModes();
    const int n = nb + k, nI = 6 + nb;
    CondensedEquations r;
    r.elastic = &calcElastic(state, z, SimTK::Stage::Velocity);

    // Beam frame motion from the frame body F's (Ground frame).
    const SimTK::Transform& X_GF = frame_.getBodyTransform(state);
    const Eigen::Matrix3d R_GB = toEigen((X_GF * X_FB_).R());
    const Eigen::Vector3d p_FB_G = toEigen(X_GF.R() * X_FB_.p());
    const Eigen::Vector3d w = toEigen(frame_.getBodyVelocity(state)[0]);
    FrameMotion frame = calcFrameMotion(state);
    frame.gravity = R_GB.transpose() * toEigen(context.gravity);
    r.dynamics = model_.calcDynamics(r.elastic->q, r.elastic->qdot, frame);
    if (uniformLoad_ != Vec3(0))
        r.dynamics.force += model_.calcUniformLoadForces(
            r.elastic->q, R_GB.transpose() * toEigen(uniformLoad_));
    if (load_) {
        const double t = state.getTime();
        r.dynamics.force += model_.calcDistributedLoadForces(r.elastic->q, [&](double x) {
            return Eigen::Vector3d(R_GB.transpose() * toEigen(load_(x, t)));
        });
    }

    // To y = (p, qbar_n) coordinates: Mt = Lambda^T M Lambda, ft = Lambda^T (f - M_q gamma),
    // Lambda = diag(I6, Gamma), formed by blocks (gamma is zero on the modes).
    const Eigen::MatrixXd& M = r.dynamics.massMatrix;
    const Eigen::MatrixXd& Gamma = r.elastic->Gamma;
    Eigen::MatrixXd Mt(6 + n, 6 + n);
    Mt.topLeftCorner<6, 6>() = M.topLeftCorner<6, 6>();
    Mt.topRightCorner(6, n).noalias() = M.topRightCorner(6, n) * Gamma;
    Mt.bottomLeftCorner(n, 6) = Mt.topRightCorner(6, n).transpose();
    Mt.bottomRightCorner(n, n).noalias() =
        Gamma.transpose() * (M.bottomRightCorner(n, n) * Gamma);
    Eigen::VectorXd ft = r.dynamics.force;
    ft.noalias() -= M.middleCols(6, nb) * r.elastic->gamma.head(nb);
    ft.tail(n) = Gamma.transpose() * ft.tail(n).eval();

    // Eliminate the normal modes.
    r.interfaceInertia = Mt.topLeftCorner(nI, nI);
    r.interfaceForce = ft.head(nI);
    r.modalCoupling = Mt.bottomLeftCorner(k, nI);
    r.modalForce = ft.tail(k);
    if (k > 0) {
        r.modalMass.compute(Mt.bottomRightCorner(k, k));
        r.modalCouplingSolved = r.modalMass.solve(r.modalCoupling);
        r.modalForceSolved = r.modalMass.solve(r.modalForce);
        r.interfaceInertia.noalias() -= r.modalCoupling.transpose().lazyProduct(r.modalCouplingSolved);
        r.interfaceForce.noalias() -= r.modalCoupling.transpose() * r.modalForceSolved;
    }

    // The tip body's acceleration A_T does not enter the beam frame's motion, only the tip
    // body's share (addMassShares).
    const Eigen::Matrix3d R_BG = R_GB.transpose();
    r.T << R_BG, Eigen::Matrix3d::Zero(), -R_BG * skew(p_FB_G), R_BG;
    r.e0.setZero(nI);
    r.e0.segment<3>(3) = R_BG * w.cross(w.cross(p_FB_G));
    return r;
}

double BeamElement::calcTipRotation(const Eigen::VectorXd& q) const {
    const Eigen::VectorXd pose = model_.calcTipPose(q);  // (t, vartheta) or (t1, t2, vartheta3)
    return model_.getOptions().variant == BeamVariant::Planar ? std::abs(pose(2))
                                                              : pose.tail<3>().norm();
}

Eigen::Vector3d BeamElement::calcTipRotationVector(const SimTK::State& state,
                                                   const Eigen::VectorXd& z) const {
    const Eigen::VectorXd pose =
        model_.calcTipPose(calcElastic(state, z, SimTK::Stage::Position).q);
    return model_.getOptions().variant == BeamVariant::Planar ? Eigen::Vector3d(0, 0, pose(2))
                                                              : Eigen::Vector3d(pose.tail<3>());
}

std::string BeamElement::describe() const {
    return "FlexibleBeam on frame body MobilizedBodyIndex " +
           std::to_string(int(frame_.getMobilizedBodyIndex())) +
           (hasTip_ ? ", tip body MobilizedBodyIndex " +
                          std::to_string(int(tip_.getMobilizedBodyIndex()))
                    : std::string(", without tip body"));
}

void BeamElement::checkValidity(const SimTK::State& state, const Eigen::VectorXd& z,
                                bool accepted) const {
    if (warnedOutOfRange_.load(std::memory_order_relaxed)) return;
    // Planar with a tip body: the tip mobilizer's angle is vartheta3 itself
    // (TipPoseMap::inMobilizerCoordinates), so the check costs nothing per evaluation; otherwise
    // from the tip pose of the elastic coordinates.
    const double rotation =
        model_.getOptions().variant == BeamVariant::Planar && hasTip_
            ? std::abs(state.getQ()[tipFirstQ_])
            : calcTipRotation(calcElastic(state, z, SimTK::Stage::Position).q);
    const double t = state.getTime();
    std::lock_guard<std::mutex> lock(rangeWatchMutex_);
    RangeWatch& w = rangeWatch_;
    if (rotation <= ReducedBeam::kMaxTipRotation) {
        if (w.distinctTimes > 0 && t <= w.firstTime) w = RangeWatch();  // that step was rejected
        return;
    }
    if (accepted) return warnOutOfRange(std::max(rotation, w.largestRotation), t);
    if (w.distinctTimes == 0) w.firstTime = w.lastTime = t, w.distinctTimes = 1;
    else if (t > w.lastTime) w.lastTime = t, ++w.distinctTimes;
    w.largestRotation = std::max(w.largestRotation, rotation);
    if (w.distinctTimes >= RangeWatch::kConfirmingTimes)
        warnOutOfRange(w.largestRotation, w.firstTime);
}

void BeamElement::warnOutOfRange(double rotation, double time) const {
    if (warnedOutOfRange_.exchange(true)) return;
    std::cerr << "FlexBeam warning: " << describe() << ": its tip section rotated " << rotation
              << " rad relative to its root frame (from t = " << time
              << " s), beyond the second-order model's validity range ("
              << ReducedBeam::kMaxTipRotation
              << " rad); results lose accuracy, and an integrator failure that follows is most "
                 "likely caused by it. Put more beams in series (FlexibleBeamSeries). Said once "
                 "per beam; query FlexibleBeam::isWithinValidityRange().\n";
}

InterfaceLinearization BeamElement::linearize(const SimTK::State& state,
                                             const ElementContext& context,
                                             const Eigen::VectorXd& z) const {
    const CondensedEquations r = condenseModes(state, context, z);
    InterfaceLinearization lin;
    // Forces on acc: E^T (b - dI (E acc + e0)).
    const InterfaceMatrix dIE = timesE(r.interfaceInertia, r.T);
    lin.inertia = transposeETimes(r.T, dIE);
    lin.rhs = transposeETimes(r.T, r.interfaceForce - r.interfaceInertia * r.e0);
    addMassShares(state, context, lin);
    // Modes: yddot_n = Mnn^-1 (f_n - M_nI (E acc + e0)).
    const int k = model_.getNumNormalModes();
    lin.zdotBias.resize(2 * k);
    lin.zdotGain = Eigen::MatrixXd::Zero(2 * k, r.interfaceInertia.cols());
    if (k > 0) {
        lin.zdotBias << z.tail(k), r.modalForceSolved - r.modalCouplingSolved * r.e0;
        lin.zdotGain.bottomRows(k) = -timesE(r.modalCouplingSolved, r.T);
    }
    if (axialConstraint_) addAxialConstraint(r, lin);
    return lin;
}

void BeamElement::addAxialConstraint(const CondensedEquations& r,
                                     InterfaceLinearization& lin) const {
    // C = ubar_b(y) = 0 with y = (p, qbar_n); its gradient is Gamma's first row, g = (g_p, g_n),
    // and Cddot = g yddot + gamma_0. The multiplier mu acts as -g^T mu on y. Eliminating the
    // modes (theory §9.2):
    //   forces on x_I = b - dI x_I + beta mu,  beta = Mt_In Mnn^-1 g_n^T - (0, g_p)^T,
    //   0 = -beta^T x_I - s mu + c,  s = g_n Mnn^-1 g_n^T,
    //   c = g_n Mnn^-1 ft_n + gamma_0 + 3 alpha Cdot + 2 alpha^2 C.
    const int nb = model_.getNumBoundaryCoordinates(), k = model_.getNumNormalModes();
    const int nI = 6 + nb;
    const Eigen::RowVectorXd g = r.elastic->Gamma.row(0);
    InterfaceVector beta = InterfaceVector::Zero(nI);
    beta.tail(nb) = -g.head(nb).transpose();
    double self = 0, bias = r.elastic->gamma(0);
    Eigen::VectorXd modalGain = Eigen::VectorXd::Zero(k);  // Mnn^-1 g_n^T
    if (k > 0) {
        modalGain = r.modalMass.solve(g.tail(k).transpose());
        beta.noalias() += r.modalCoupling.transpose() * modalGain;
        self = g.tail(k).dot(modalGain);
        bias += g.tail(k).dot(r.modalForceSolved);  // g_n Mnn^-1 ft_n
    }
    const double alpha = stabilizationRate_;
    // Drift stabilization Cddot + 3 alpha Cdot + 2 alpha^2 C = 0: C decays at the distinct real
    // rates alpha and 2 alpha (no oscillation, and no defective double root in a linearization).
    bias += 3 * alpha * r.elastic->qdot(0) + 2 * alpha * alpha * r.elastic->q(0);
    lin.constraintForce = transposeETimes(r.T, beta);  // E^T beta
    lin.constraintRow = -lin.constraintForce.transpose();  // -beta^T E
    lin.constraintSelf = Eigen::MatrixXd::Constant(1, 1, -self);
    lin.constraintBias = Eigen::VectorXd::Constant(1, bias - beta.dot(r.e0));
    lin.zdotConstraintGain = Eigen::MatrixXd::Zero(2 * k, 1);
    lin.zdotConstraintGain.bottomRows(k) = -modalGain;
}

int BeamElement::getAxialMobility() const {
    // MobilizedBody::Planar (angle, x, y); MobilizedBody::Bushing (3 angles, x, y, z).
    return model_.getOptions().variant == BeamVariant::Planar ? 1 : 3;
}

std::vector<SimTK::QIndex> BeamElement::getDependentQ(const SimTK::State& state) const {
    if (!axialConstraint_) return {};
    return {SimTK::QIndex(tip_.getFirstQIndex(state) + getAxialMobility())};
}

std::vector<SimTK::UIndex> BeamElement::getDependentU(const SimTK::State& state) const {
    // The tip mobilizers (Planar, Bushing) have qdot = u, coordinate by coordinate.
    if (!axialConstraint_) return {};
    return {SimTK::UIndex(tip_.getFirstUIndex(state) + getAxialMobility())};
}

void BeamElement::projectConstraints(SimTK::State& state, const Eigen::VectorXd& z) const {
    if (!axialConstraint_) return;
    // Newton on the axial mobility alone: ubar_b(p) = 0, dubar_b/dp_axial = (Jb^-1)(0, axial).
    const int nb = model_.getNumBoundaryCoordinates(), k = model_.getNumNormalModes();
    const int axial = getAxialMobility();
    Eigen::VectorXd p = toEigen(tip_.getQAsVector(state)), q(nb + k);
    q.tail(k) = z.head(k);
    for (int iteration = 0;; ++iteration) {
        q.head(nb) = model_.solveBoundaryFromMobilizerTipPose(p, z.head(k));
        if (std::abs(q(0)) <= 1e-15 * model_.getLength()) break;
        if (iteration == 50)
            throw std::runtime_error("FlexibleBeam: the inextensible beam's tip cannot be placed "
                                     "on its axis (deformation far outside the model's range)");
        const Eigen::MatrixXd JbInverse = model_.calcMobilizerTipPoseJacobian(q).leftCols(nb).inverse();
        p(axial) -= q(0) / JbInverse(0, axial);
    }
    // Rates: Cdot = Gamma_0 ydot is linear in the axial rate.
    const Eigen::MatrixXd J = model_.calcMobilizerTipPoseJacobian(q);
    const Eigen::MatrixXd JbInverse = J.leftCols(nb).inverse();
    Eigen::VectorXd pdot = toEigen(tip_.getUAsVector(state));
    const Eigen::VectorXd qbdot = JbInverse * (pdot - J.rightCols(k) * z.tail(k));
    pdot(axial) -= qbdot(0) / JbInverse(0, axial);
    SimTK::Vector pS(nb), pdotS(nb);
    for (int i = 0; i < nb; ++i) pS[i] = p(i), pdotS[i] = pdot(i);
    tip_.setQFromVector(state, pS);
    tip_.setUFromVector(state, pdotS);
}

std::vector<const SimTK::MobilizedBody*> BeamElement::getShareBodies() const {
    std::vector<const SimTK::MobilizedBody*> bodies;
    if (frameBodyIsShare_) bodies.push_back(&frame_);
    if (hasTip_) bodies.push_back(&tip_);
    return bodies;
}

void BeamElement::addMassShares(const SimTK::State& state, const ElementContext& context,
                                InterfaceLinearization& lin) const {
    // Each Simbody body the beam created carries a spherical share (m_S, j_S); the element
    // applies M_S A_S - m_S g to it, cancelling its inertia and its Force::Gravity weight.
    // The frame body's A_F is interface; the tip body's A_T = G_T acc + b_T exactly (T rides on
    // F through its mobilizer): G_T = [I 0 H_w; -p_FT_G~ I H_v], H_T = (H_w; H_v) T's velocity
    // per unit tip mobility, b_T = (Jdot u)_T - shift of (Jdot u)_F. Its force maps back with
    // G_T^T (virtual work).
    const SimTK::SimbodyMatterSubsystem& matter = frame_.getMatterSubsystem();
    const int nb = model_.getNumBoundaryCoordinates(), N = 6 + nb;
    const Eigen::Vector3d g = toEigen(context.gravity);
    if (frameBodyIsShare_) {
        lin.inertia.topLeftCorner<3, 3>().diagonal().array() -= shareInertia_;
        lin.inertia.block<3, 3>(3, 3).diagonal().array() -= shareMass_;
        lin.rhs.segment<3>(3) -= shareMass_ * g;
    }
    if (!hasTip_) return;
    const SimTK::MobilizedBodyIndex tip = tip_.getMobilizedBodyIndex();
    const Eigen::Vector3d p_FT_G =
        toEigen(tip_.getBodyOriginLocation(state) - frame_.getBodyOriginLocation(state));
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 12> G_T = Eigen::MatrixXd::Zero(6, N);
    G_T.topLeftCorner<3, 3>().setIdentity();
    G_T.block<3, 3>(3, 0) = -skew(p_FT_G);
    G_T.block<3, 3>(3, 3).setIdentity();
    for (int j = 0; j < nb; ++j) {  // T's hinge columns, in Ground, at T's origin
        const SimTK::SpatialVec H = tip_.getHCol(state, SimTK::MobilizerUIndex(j));
        G_T.block<3, 1>(0, 6 + j) = toEigen(H[0]);
        G_T.block<3, 1>(3, 6 + j) = toEigen(H[1]);
    }
    // Jdot u of T and of F (Simbody's total Coriolis accelerations, Velocity stage).
    const SimTK::SpatialVec& biasT = matter.getTotalCoriolisAcceleration(state, tip);
    const SimTK::SpatialVec& biasF =
        matter.getTotalCoriolisAcceleration(state, frame_.getMobilizedBodyIndex());
    Eigen::Matrix<double, 6, 1> b_T, shareForce;  // shareForce = S_T b_T - (0, m_S g)
    b_T << toEigen(biasT[0] - biasF[0]), toEigen(biasT[1] - biasF[1] - biasF[0] % toVec3(p_FT_G));
    Eigen::Matrix<double, 6, 1> S_T;
    S_T << Eigen::Vector3d::Constant(shareInertia_), Eigen::Vector3d::Constant(shareMass_);
    shareForce = S_T.cwiseProduct(b_T);
    shareForce.tail<3>() -= shareMass_ * g;
    const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 12> SG = S_T.asDiagonal() * G_T;
    lin.inertia.noalias() -= G_T.transpose().lazyProduct(SG);
    lin.rhs.noalias() += G_T.transpose() * shareForce;
}

SimTK::Real BeamElement::calcKineticEnergy(const SimTK::State& state,
                                           const Eigen::VectorXd& z) const {
    const Elastic& e = calcElastic(state, z, SimTK::Stage::Velocity);
    const Eigen::VectorXd w = calcGeneralizedVelocity(state, e);
    SimTK::Real energy = 0.5 * w.dot(model_.calcMassMatrix(e.q) * w);
    for (const SimTK::MobilizedBody* body : getShareBodies()) {  // what Simbody already reports
        const SimTK::SpatialVec& V = body->getBodyVelocity(state);
        energy -= 0.5 * (shareInertia_ * V[0].normSqr() + shareMass_ * V[1].normSqr());
    }
    return energy;
}

SimTK::SpatialVec BeamElement::calcMomentum(const SimTK::State& state,
                                            const Eigen::VectorXd& z) const {
    const Elastic& e = calcElastic(state, z, SimTK::Stage::Velocity);
    const SimTK::Transform X_GB = calcBeamFrame(state);
    // (about B's origin, linear), in B
    const Eigen::VectorXd h = model_.calcMassMatrix(e.q) * calcGeneralizedVelocity(state, e);
    const Vec3 linear = X_GB.R() * toVec3(h.segment<3>(3));
    const Vec3 angular = X_GB.R() * toVec3(h.head<3>()) + X_GB.p() % linear;
    return SimTK::SpatialVec(angular, linear);
}

SimTK::Real BeamElement::calcPotentialEnergy(const SimTK::State& state,
                                             const ElementContext& context,
                                             const Eigen::VectorXd& z) const {
    const Elastic& e = calcElastic(state, z, SimTK::Stage::Position);
    const SimTK::Transform X_GB = calcBeamFrame(state);
    const Eigen::Vector3d g = toEigen(context.gravity);
    const Eigen::Vector3d firstMoment = toEigen(X_GB.R() * toVec3(
        model_.calcFirstMassMoment(e.q)));
    SimTK::Real energy = 0.5 * e.q.dot(model_.getStiffnessMatrix() * e.q) -
                         g.dot(model_.getMass() * toEigen(X_GB.p()) + firstMoment);
    if (uniformLoad_ != Vec3(0))  // -f . ∫ p dx over the axis
        energy -= ~uniformLoad_ * (model_.getLength() * X_GB.p() +
                                   X_GB.R() * toVec3(model_.calcAxisFirstMoment(e.q)));
    for (const SimTK::MobilizedBody* body : getShareBodies())  // Force::Gravity's: -m_S g . p_S
        energy += shareMass_ * g.dot(toEigen(body->getBodyOriginLocation(state)));
    return energy;
}

bool BeamElement::calcStaticForces(const SimTK::State& state, const ElementContext& context,
                                   const Eigen::VectorXd& z, StaticForces& forces) const {
    // -dV of calcPotentialEnergy as virtual work. At rest the model's generalized forces are
    // those of its potential: calcDynamics at zero velocity gives (m c x g, m g, (f S)^T g - K q)
    // in the beam frame (theory §6.1), the uniform load its own; the frame part acts on the
    // frame body, the qbar part maps to (tip mobilities, modes) with Gamma^T, and each Simbody
    // body's share gets back the weight Force::Gravity gave it (its -m_S g . p_S term in V).
    const int nb = model_.getNumBoundaryCoordinates(), k = model_.getNumNormalModes(), n = nb + k;
    const Eigen::VectorXd& q = calcElastic(state, z, SimTK::Stage::Position).q;
    Eigen::MatrixXd Gamma;
    SmallMatrix JbInverse;
    calcCoordinateJacobian(q, Gamma, JbInverse);
    const SimTK::Transform X_GB = calcBeamFrame(state);
    const Eigen::Matrix3d R_BG = toEigen(X_GB.R()).transpose();
    FrameMotion rest;
    rest.gravity = R_BG * toEigen(context.gravity);
    Eigen::VectorXd Q = model_.calcDynamics(q, Eigen::VectorXd::Zero(n), rest).force;
    if (uniformLoad_ != Vec3(0)) Q += model_.calcUniformLoadForces(q, R_BG * toEigen(uniformLoad_));

    const Vec3 force_G = X_GB.R() * toVec3(Q.segment<3>(3));
    const Vec3 p_FB_G = frame_.getBodyTransform(state).R() * X_FB_.p();
    const Vec3 moment_G = X_GB.R() * toVec3(Q.head<3>()) + p_FB_G % force_G;  // about F's origin
    forces.bodies.push_back({frame_.getMobilizedBodyIndex(), SimTK::SpatialVec(moment_G, force_G)});
    for (const SimTK::MobilizedBody* body : getShareBodies())
        forces.bodies.push_back({body->getMobilizedBodyIndex(),
                                 SimTK::SpatialVec(Vec3(0), -shareMass_ * context.gravity)});
    const Eigen::VectorXd Qy = Gamma.transpose() * Q.tail(n);
    if (hasTip_) {
        const SimTK::UIndex firstU = tip_.getFirstUIndex(state);
        for (int i = 0; i < nb; ++i)
            forces.mobilities.push_back({SimTK::UIndex(firstU + i), Qy(i)});
    }
    forces.zPositions = Qy.tail(k);
    if (axialConstraint_) {
        // ubar_b(p, qbar_n) = 0 fixes the axial mobility p_a: dp_a = -(c_j dp_j + c_n dqbar_n)/c_a
        // with c = d ubar_b / d(p, qbar_n), Gamma's first row.
        const int a = getAxialMobility();
        const Eigen::RowVectorXd c = Gamma.row(0);
        StaticForces::Dependence d;
        const SimTK::QIndex firstQ = tip_.getFirstQIndex(state);
        for (int j = 0; j < nb; ++j)
            if (j != a) d.q.push_back({SimTK::QIndex(firstQ + j), -c(j) / c(a)});
        d.zPositions = -c.tail(k).transpose() / c(a);
        forces.dependents.push_back(d);
    }
    return true;
}

void BeamElement::appendDecorations(const SimTK::State& state, const Eigen::VectorXd& z,
                                    SimTK::Array_<SimTK::DecorativeGeometry>& geometry) const {
    const Elastic& e = calcElastic(state, z, SimTK::Stage::Position);
    const SimTK::Transform X_GB = calcBeamFrame(state);
    const int segments = 24;
    Vec3 previous = X_GB.p();
    for (int i = 1; i <= segments; ++i) {
        const double x = model_.getLength() * i / segments;
        const Vec3 point = X_GB * toVec3(model_.calcSectionPose(x, e.q).position);
        geometry.push_back(SimTK::DecorativeLine(previous, point)
                               .setColor(SimTK::Orange)
                               .setLineThickness(4));
        previous = point;
    }
}

}  // namespace internal
}  // namespace flexbeam
