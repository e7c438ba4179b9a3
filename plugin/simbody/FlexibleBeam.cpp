#include "flexbeam/FlexibleBeam.h"

#include <cmath>
#include <stdexcept>

#include "BeamElement.h"
#include "EigenSimTK.h"
#include "InputBounds.h"
#include "NumberText.h"
#include "SubsystemAccess.h"

namespace flexbeam {
namespace {

/** A spatial beam's twist needs inertia: without it the tip twist coordinate is massless and the
beam's mass matrix singular (docs/theory.md §8). */
void validate(const ReducedBeam& model) {
    if (model.getOptions().variant != BeamVariant::Spatial) return;
    for (const BeamSegment& segment : model.getDefinition().segments)
        if (!(segment.section.getPolarRotaryInertia() > 0))
            throw std::invalid_argument(
                "FlexibleBeam: a spatial beam needs torsional inertia; BeamSection.rotaryInertia2 "
                "+ rotaryInertia3 must be > 0 (BeamSection::rectangle provides it), or use "
                "BeamVariant::Planar");
}

void validate(const FlexibleBeamOptions& options) {
    if (!(options.bodyMassFraction >= FlexibleBeamOptions::kMinBodyMassFraction &&
          options.bodyMassFraction <= 1))
        throw std::invalid_argument("FlexibleBeamOptions.bodyMassFraction must be in [" +
                                    toText(FlexibleBeamOptions::kMinBodyMassFraction) +
                                    ", 1]; got " + toText(options.bodyMassFraction));
}

/** Spherical mass share centred at the body origin: no velocity-dependent inertial force, so
the element can cancel it exactly with M_S A_S - m_S g. */
SimTK::Body::Rigid shareBody(double mass, double inertia) {
    return SimTK::Body::Rigid(SimTK::MassProperties(mass, SimTK::Vec3(0), SimTK::Inertia(inertia)));
}

double shareMass(const ReducedBeam& model, const FlexibleBeamOptions& o) {
    return o.bodyMassFraction * model.getMass();
}
double shareInertia(const ReducedBeam& model, const FlexibleBeamOptions& o) {
    return shareMass(model, o) * model.getLength() * model.getLength() / 12;
}

SimTK::MobilizedBody makeTipBody(SimTK::MobilizedBody& frame, const SimTK::Transform& X_FB,
                                 const ReducedBeam& model, const FlexibleBeamOptions& o) {
    // The tip mobilizer's F frame is the undeformed tip section: X_FB * (L, 0, 0).
    const SimTK::Transform X_FT0 = X_FB * SimTK::Transform(SimTK::Vec3(model.getLength(), 0, 0));
    const SimTK::Body::Rigid body = shareBody(shareMass(model, o), shareInertia(model, o));
    if (model.getOptions().variant == BeamVariant::Planar)
        return SimTK::MobilizedBody::Planar(frame, X_FT0, body, SimTK::Transform());
    return SimTK::MobilizedBody::Bushing(frame, X_FT0, body, SimTK::Transform());
}

/** The tip body on `frame`, or none for a model without boundary coordinates (CantileverModes). */
void attachTip(internal::BeamElement& element, SimTK::MobilizedBody& frame,
               const SimTK::Transform& X_FB, const ReducedBeam& model,
               const FlexibleBeamOptions& o) {
    if (model.getNumBoundaryCoordinates() == 0) element.setWithoutTipBody();
    else element.setTipBody(makeTipBody(frame, X_FB, model, o));
}

/** The deformed section at x in the beam frame B: its axis point and its exact rotation
exp(vartheta~) (Rodrigues), consistent with the field's R to its order (second, or fieldOrder). */
SimTK::Transform sectionInBeamFrame(const ReducedBeam& model, double x, const Eigen::VectorXd& q) {
    const SectionPose pose = model.calcSectionPose(x, q);
    const Eigen::Vector3d& v = pose.rotationVector;
    const double angle = v.norm();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    if (angle > 0) R = Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
    SimTK::Mat33 M;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M(i, j) = R(i, j);
    SimTK::Transform X_BS;
    X_BS.updR().setRotationFromMat33TrustMe(M);
    X_BS.updP() = internal::toVec3(pose.position);
    return X_BS;
}

}  // namespace

FlexibleBeam::FlexibleBeam(FlexibleBeamSubsystem& beams, SimTK::MobilizedBody& frameBody,
                           const SimTK::Transform& X_FB, const ReducedBeam& model,
                           const FlexibleBeamOptions& options)
{
    validate(options), validate(model);
    if (!internal::isBounded(X_FB.p()) || !X_FB.R().asMat33().isFinite())
        throw std::invalid_argument("FlexibleBeam: X_FB must be finite, its translation within +-" +
                                    toText(ReducedBeam::kMaxMagnitude) + " m");
    if (!frameBody.isInSubsystem())
        throw std::invalid_argument("FlexibleBeam: frameBody is not part of a matter subsystem");
    if (&frameBody.getMatterSubsystem().getSystem() != &beams.getMultibodySystem())
        throw std::invalid_argument(
            "FlexibleBeam: frameBody belongs to another MultibodySystem than the "
            "FlexibleBeamSubsystem; build the beam on a body of the subsystem's system");
    element_ = std::make_shared<internal::BeamElement>(
        model, frameBody, X_FB, false, shareMass(model, options), shareInertia(model, options));
    attachTip(*element_, frameBody, X_FB, model, options);
    internal::SubsystemAccess::updGuts(beams).adoptElement(element_);
}

FlexibleBeam::FlexibleBeam(FlexibleBeamSubsystem& beams, const ReducedBeam& model,
                           const std::function<SimTK::MobilizedBody(const SimTK::Body&)>& makeMobilizer,
                           const FlexibleBeamOptions& options)
{
    validate(options), validate(model);
    SimTK::MobilizedBody frame =
        makeMobilizer(shareBody(shareMass(model, options), shareInertia(model, options)));
    if (!frame.isInSubsystem() ||
        &frame.getMatterSubsystem().getSystem() != &beams.getMultibodySystem())
        throw std::invalid_argument(
            "FlexibleBeam: makeMobilizer must return a mobilized body of the "
            "FlexibleBeamSubsystem's system");
    element_ = std::make_shared<internal::BeamElement>(model, frame, SimTK::Transform(), true,
                                                       shareMass(model, options),
                                                       shareInertia(model, options));
    attachTip(*element_, frame, SimTK::Transform(), model, options);
    internal::SubsystemAccess::updGuts(beams).adoptElement(element_);
}

void FlexibleBeam::setUniformLoad(const SimTK::Vec3& f) {
    if (!internal::isBounded(f))
        throw std::invalid_argument("FlexibleBeam::setUniformLoad: load must be finite, each "
                                    "entry within +-" + toText(ReducedBeam::kMaxMagnitude));
    element_->setUniformLoad(f);
}
void FlexibleBeam::setDistributedLoad(const std::function<SimTK::Vec3(double, double)>& f) {
    // A load that is not finite at t = 0 is refused here, where the mistake is, rather than at
    // an integrator step (whose failure message would not name it). Later values are checked
    // at each evaluation.
    if (f)
        for (double x : {0.0, 0.5 * getModel().getLength(), getModel().getLength()})
            if (!internal::isBounded(f(x, 0)))
                throw std::invalid_argument(
                    "FlexibleBeam::setDistributedLoad: the load function returned a non-finite "
                    "force per length (or one beyond +-" + toText(ReducedBeam::kMaxMagnitude) +
                    ") at x = " + toText(x) + " m, t = 0");
    element_->setDistributedLoad(f);
}

const ReducedBeam& FlexibleBeam::getModel() const { return element_->getModel(); }
const SimTK::MobilizedBody& FlexibleBeam::getFrameBody() const { return element_->getFrameBody(); }
SimTK::MobilizedBody& FlexibleBeam::updFrameBody() {
    return const_cast<SimTK::MobilizedBody&>(element_->getFrameBody());
}
const SimTK::Transform& FlexibleBeam::getBeamFrameInFrameBody() const { return element_->getX_FB(); }
const SimTK::MobilizedBody& FlexibleBeam::getTipBody() const { return element_->getTipBody(); }
SimTK::MobilizedBody& FlexibleBeam::updTipBody() {
    return const_cast<SimTK::MobilizedBody&>(element_->getTipBody());
}

Eigen::VectorXd FlexibleBeam::calcElasticCoordinates(const SimTK::State& state) const {
    return element_->calcElastic(state, element_->getZ(state),
                                 SimTK::Stage::Position).q;
}

Eigen::VectorXd FlexibleBeam::calcElasticRates(const SimTK::State& state) const {
    return element_->calcElastic(state, element_->getZ(state),
                                 SimTK::Stage::Velocity).qdot;
}

void FlexibleBeam::setElasticState(SimTK::State& state, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qdot) const {
    const int n = getModel().getNumCoordinates();
    if (q.size() != n || qdot.size() != n)
        throw std::invalid_argument("FlexibleBeam::setElasticState: q and qdot must have " +
                                    std::to_string(n) + " entries");
    if (!q.allFinite() || !qdot.allFinite())
        throw std::invalid_argument("FlexibleBeam::setElasticState: q and qdot must be finite");
    if (getModel().holdsAxialBoundaryCoordinate() && (q(0) != 0 || qdot(0) != 0))
        throw std::invalid_argument(
            "FlexibleBeam::setElasticState: the beam is inextensible (AxialModel::Inextensible), "
            "so its axial boundary coordinate q(0) and rate qdot(0) must be 0");
    SimTK::Vector p, pdot;
    Eigen::VectorXd z;
    element_->calcMobilities(q, qdot, p, pdot, z);
    if (element_->hasTipBody()) {
        element_->getTipBody().setQFromVector(state, p);
        element_->getTipBody().setUFromVector(state, pdot);
    }
    element_->setZ(state, z);
}

SimTK::Transform FlexibleBeam::calcBeamFrameInGround(const SimTK::State& state) const {
    return element_->calcBeamFrame(state);
}

SimTK::Transform FlexibleBeam::calcTipTransformInBeamFrame(const SimTK::State& state) const {
    if (!element_->hasTipBody())  // the deformed tip section itself
        return sectionInBeamFrame(getModel(), getModel().getLength(),
                                  calcElasticCoordinates(state));
    return ~element_->calcBeamFrame(state) * element_->getTipBody().getBodyTransform(state);
}

bool FlexibleBeam::hasTipBody() const { return element_->hasTipBody(); }

SimTK::Vec3 FlexibleBeam::calcTipRotationVector(const SimTK::State& state) const {
    return internal::toRotationVector(calcTipTransformInBeamFrame(state).R());
}

SimTK::Real FlexibleBeam::calcTipTwist(const SimTK::State& state) const {
    return calcTipRotationVector(state)[0];
}

SimTK::Transform FlexibleBeam::calcSectionTransformInGround(const SimTK::State& state,
                                                            double x) const {
    return element_->calcBeamFrame(state) *
           sectionInBeamFrame(getModel(), x, calcElasticCoordinates(state));
}

SimTK::Vec3 FlexibleBeam::calcSectionVelocityInGround(const SimTK::State& state, double x) const {
    const ReducedBeam& model = getModel();
    const Eigen::VectorXd q = calcElasticCoordinates(state), qdot = calcElasticRates(state);
    const SimTK::Vec3 r_B = internal::toVec3(model.calcSectionPose(x, q).position);
    const SimTK::Vec3 rdot_B =
        internal::toVec3(model.calcSectionPoseJacobian(x, q).bottomRows<3>() * qdot);
    const SimTK::MobilizedBody& frame = element_->getFrameBody();
    return frame.findStationVelocityInGround(state, element_->getX_FB() * r_B) +
           element_->calcBeamFrame(state).R() * rdot_B;
}

SimTK::SpatialVec FlexibleBeam::calcMomentumInGround(const SimTK::State& state) const {
    return element_->calcMomentum(state, element_->getZ(state));
}

SimTK::SpatialVec FlexibleBeam::calcSectionLoads(const SimTK::State& state, double x) const {
    const Eigen::Matrix<double, 6, 1> loads =
        getModel().calcSectionLoads(x, calcElasticCoordinates(state));
    return SimTK::SpatialVec(internal::toVec3(loads.head<3>()), internal::toVec3(loads.tail<3>()));
}

SimTK::SpatialVec FlexibleBeam::calcSectionLoadsInGround(const SimTK::State& state,
                                                         double x) const {
    const SimTK::SpatialVec inSection = calcSectionLoads(state, x);
    const SimTK::Rotation R_GS = calcSectionTransformInGround(state, x).R();  // a copy
    return SimTK::SpatialVec(R_GS * inSection[0], R_GS * inSection[1]);
}

SimTK::SpatialVec FlexibleBeam::calcRootSectionLoadsInGround(const SimTK::State& state) const {
    return calcSectionLoadsInGround(state, 0);
}

double FlexibleBeam::calcTipRotation(const SimTK::State& state) const {
    return element_->calcTipRotation(calcElasticCoordinates(state));
}

bool FlexibleBeam::isWithinValidityRange(const SimTK::State& state) const {
    return calcTipRotation(state) <= kMaxTipRotation;
}

SimTK::Real FlexibleBeam::calcStrainEnergy(const SimTK::State& state) const {
    const Eigen::VectorXd q = calcElasticCoordinates(state);
    return 0.5 * q.dot(getModel().getStiffnessMatrix() * q);
}

}  // namespace flexbeam
