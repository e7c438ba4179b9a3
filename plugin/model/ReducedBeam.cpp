#include "flexbeam/ReducedBeam.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "CantileverModes.h"
#include "FreeTipModes.h"
#include "InertiaEvaluation.h"
#include "GaussQuadrature.h"
#include "ModalAnalysis.h"
#include "NumberText.h"
#include "PlanarHigherOrderField.h"
#include "ReducedBeamImpl.h"
#include "ReferenceSection.h"
#include "SecondOrderKinematics.h"

namespace flexbeam {
namespace {

model::BoundaryFirstBasis reduce(const model::FiniteElementMesh& mesh,
                                 const ReductionOptions& options) {
    switch (options.basis) {
        case ReductionBasis::FreeTipModes: return model::reduceFreeTipModes(mesh, options);
        case ReductionBasis::CantileverModes: return model::reduceCantileverModes(mesh, options);
        default: return model::reduceCraigBampton(mesh, options);
    }
}

/** The field of `order` (ReductionOptions::fieldOrder) over the beam's second-order field. */
std::unique_ptr<const model::FieldKinematics> makeKinematics(
    int order, const model::FiniteElementMesh& mesh, const model::SecondOrderField& field,
    const model::MonomialBasis& monomials, const model::TipPoseMap& tipPose) {
    if (order > 2) return std::make_unique<model::PlanarHigherOrderField>(mesh, field, monomials);
    return std::make_unique<model::SecondOrderKinematics>(mesh, field, monomials, tipPose);
}

/** A beam reduced with ReductionBasis::CantileverModes has no boundary coordinates to solve
for. */
void requireBoundary(const ReducedBeam& beam, const char* call) {
    if (beam.getNumBoundaryCoordinates() == 0)
        throw std::invalid_argument(std::string(call) +
                                    ": the beam has no boundary coordinates (it is reduced with "
                                    "ReductionBasis::CantileverModes); its tip pose follows "
                                    "from its modes alone (calcTipPose)");
}

/** The tip map's Hessians and its mobilizer form exist for the second-order field only (and are
used by beams with a tip body, which a higher-order field never has). */
void requireSecondOrderTip(const ReducedBeam& beam, const char* call) {
    if (beam.getOptions().fieldOrder > 2)
        throw std::invalid_argument(std::string(call) +
                                    ": the beam's field is of order " +
                                    std::to_string(beam.getOptions().fieldOrder) +
                                    " (ReductionOptions::fieldOrder), whose tip pose is not "
                                    "quadratic and which has no tip coordinates; use calcTipPose "
                                    "and calcTipPoseJacobian");
}

/** Every number given to a ReducedBeam call: finite and within +-kMaxMagnitude. */
template <class Derived>
bool isBounded(const Eigen::MatrixBase<Derived>& x) {
    for (Eigen::Index i = 0; i < x.size(); ++i)
        if (!ReducedBeam::isWithinMagnitude(x(i))) return false;
    return true;
}

template <class Derived>
void requireBounded(const Eigen::MatrixBase<Derived>& x, const char* name) {
    if (!isBounded(x))
        throw std::invalid_argument(std::string(name) + " must be finite, each entry within +-" +
                                    toText(ReducedBeam::kMaxMagnitude));
}

void requireBounded(double x, const char* name) {
    if (!ReducedBeam::isWithinMagnitude(x))
        throw std::invalid_argument(std::string(name) + " must be finite, within +-" +
                                    toText(ReducedBeam::kMaxMagnitude) + "; got " + toText(x));
}

void requireSize(const Eigen::VectorXd& x, int n, const char* name) {
    if (x.size() != n)
        throw std::invalid_argument(std::string(name) + " must have " + std::to_string(n) +
                                    " entries; got " + std::to_string(x.size()));
    if (n > 0) requireBounded(x, name);
}

/** A result that overflowed although its inputs were in range (a beam whose properties are
near BeamSection's limits). */
template <class Derived>
void requireFiniteResult(const Eigen::MatrixBase<Derived>& x, const char* name) {
    // The sum is not finite if an entry is not (or if finite entries overflow it, which is as
    // much an overflow); one pass of additions instead of allFinite's comparisons.
    if (!std::isfinite(x.sum()))
        throw std::runtime_error(std::string(name) +
                                 ": the result overflowed double precision (the beam's "
                                 "properties and this state are too far apart in scale)");
}

}  // namespace

ReducedBeam::Impl::Impl(const BeamDefinition& beam, const ReductionOptions& opts)
    : options(opts.resolved()),
      definition(beam),
      mesh(beam, opts.elements, opts.variant),
      basis(reduce(mesh, options)),
      field(mesh, basis.transformation, options.fieldOrder >= 2),
      monomials(int(basis.mass.rows()), std::max(1, options.fieldOrder)),
      tipPose(field, mesh.getLength(), options.variant),
      mobilizerTipPose(tipPose.inMobilizerCoordinates(options.variant)),
      kinematics(makeKinematics(options.fieldOrder, mesh, field, monomials, tipPose)),
      invariants(kinematics->computeInvariants()) {
    axisIntegral.setZero(3, monomials.size());
    const std::vector<model::GaussPoint> loadRule = kinematics->loadRule();
    for (int e = 0; e < mesh.getNumElements(); ++e)
        for (const model::GaussPoint& g : loadRule) {
            const double h = mesh.getElementLength(e), x = mesh.getElementStart(e) + g.xi * h;
            axisSamples.push_back({x, g.weight * h, kinematics->axisCoefficients(x)});
            axisIntegral += axisSamples.back().weight * axisSamples.back().Phi;
        }
    const int n = int(basis.mass.rows());
    modalMass = model::InertiaEvaluation(invariants, monomials, Eigen::VectorXd::Zero(n),
                                         Eigen::VectorXd::Zero(n))
                    .massMatrix()
                    .bottomRightCorner(n, n);
    // D = beta K + 2 zeta omega_i on each (mass-normalized) normal mode (theory §6).
    damping = beam.damping.stiffnessProportional * basis.stiffness;
    for (int i = 0; i < int(basis.normalModeFrequencies.size()); ++i)
        damping(basis.numBoundary + i, basis.numBoundary + i) +=
            2 * beam.damping.modalDampingRatio * basis.normalModeFrequencies(i);
    undamped = damping.isZero(0);
}

ReducedBeam::ReducedBeam(const BeamDefinition& beam, const ReductionOptions& options)
    : impl_(std::make_shared<const Impl>(beam, options)) {}

ReducedBeam::ReducedBeam(double length, const BeamSection& section,
                         const ReductionOptions& options, const BeamDamping& damping)
    : ReducedBeam(BeamDefinition::uniform(length, section, damping), options) {}

const ReductionOptions& ReducedBeam::getOptions() const { return impl_->options; }
double ReducedBeam::getLength() const { return impl_->mesh.getLength(); }
double ReducedBeam::getMass() const { return impl_->invariants.mass; }
int ReducedBeam::getNumCoordinates() const { return int(impl_->basis.mass.rows()); }
int ReducedBeam::getNumBoundaryCoordinates() const { return impl_->basis.numBoundary; }
int ReducedBeam::getNumNormalModes() const {
    return getNumCoordinates() - getNumBoundaryCoordinates();
}
const Eigen::MatrixXd& ReducedBeam::getStiffnessMatrix() const { return impl_->basis.stiffness; }
const Eigen::MatrixXd& ReducedBeam::getModalMassMatrix() const {
    return impl_->modalMass;
}
const Eigen::MatrixXd& ReducedBeam::getDampingMatrix() const { return impl_->damping; }
const std::vector<ModeFamily>& ReducedBeam::getNormalModeFamilies() const {
    return impl_->basis.normalModeFamilies;
}

const Eigen::VectorXd& ReducedBeam::getNormalModeFrequencies() const {
    return impl_->basis.normalModeFrequencies;
}

int ReducedBeam::getNumClampedFrequencies() const {
    return getNumCoordinates() - (holdsAxialBoundaryCoordinate() ? 1 : 0);
}

bool ReducedBeam::holdsAxialBoundaryCoordinate() const {
    return getOptions().axial == AxialModel::Inextensible && getNumBoundaryCoordinates() > 0;
}

Eigen::VectorXd ReducedBeam::calcClampedFrequencies(int count) const {
    const int available = getNumClampedFrequencies();
    if (count < 0 || count > available)
        throw std::invalid_argument("calcClampedFrequencies: count must be in [0, " +
                                    std::to_string(available) +
                                    "] (the reduced coordinates free to vibrate); got " +
                                    std::to_string(count));
    // An inextensible beam holds its axial boundary coordinate (qbar_b's first, theory §9) at
    // zero, which removes that coordinate from the clamped vibrations (a cantilever-mode beam
    // has none: its modes have no axial content).
    return model::lowestModes(getModalMassMatrix().bottomRightCorner(available, available),
                              getStiffnessMatrix().bottomRightCorner(available, available),
                              count, "calcClampedFrequencies count")
        .frequencies;
}

SectionPose ReducedBeam::calcSectionPose(double x, const Eigen::VectorXd& q) const {
    if (!(x >= 0 && x <= getLength()))
        throw std::invalid_argument("calcSectionPose: x must be in [0, " + toText(getLength()) +
                                    "]; got " + toText(x));
    requireSize(q, getNumCoordinates(), "calcSectionPose: q");
    return impl_->kinematics->sectionPose(x, q);
}

Eigen::Matrix<double, 6, Eigen::Dynamic> ReducedBeam::calcSectionPoseJacobian(
    double x, const Eigen::VectorXd& q) const {
    if (!(x >= 0 && x <= getLength()))
        throw std::invalid_argument("calcSectionPoseJacobian: x must be in [0, " +
                                    toText(getLength()) + "]; got " + toText(x));
    requireSize(q, getNumCoordinates(), "calcSectionPoseJacobian: q");
    return impl_->kinematics->sectionPoseJacobian(x, q);
}

Eigen::Matrix<double, 6, 1> ReducedBeam::calcSectionLoads(double x,
                                                          const Eigen::VectorXd& q) const {
    if (!(x >= 0 && x <= getLength()))
        throw std::invalid_argument("calcSectionLoads: x must be in [0, L]; got " + toText(x));
    requireSize(q, getNumCoordinates(), "calcSectionLoads: q");
    const model::FiniteElementMesh& mesh = impl_->mesh;
    const BeamSection section = mesh.sectionAt(x);
    const model::ReferenceSection s = model::toReferenceAxes(section);
    const model::DeformationRows r = impl_->field.rowsAt(x);
    // (M2, M3) = D kappa with kappa = (-w'', v''); the shears are V2 = -M3', V3 = M2' with
    // M' = D' kappa + D kappa' (D' from a tapered or twisted segment, theory §10.4).
    const Eigen::Vector2d kappa(-r.ddw.dot(q), r.ddv.dot(q));
    const Eigen::Vector2d kappaRate(-r.dddw.dot(q), r.dddv.dot(q));
    const Eigen::Vector2d moment = s.bendingStiffness * kappa;
    const Eigen::Vector2d momentRate =
        model::bendingStiffnessRate(section, mesh.sectionRateAt(x)) * kappa +
        s.bendingStiffness * kappaRate;
    Eigen::Matrix<double, 6, 1> loads;
    loads << s.torsionalStiffness * r.dphi.dot(q), moment(0), moment(1),
        s.axialStiffness * r.du.dot(q), -momentRate(1), momentRate(0);
    return loads;
}

Eigen::Vector3d ReducedBeam::calcMaterialPoint(double x, double y, double z,
                                               const Eigen::VectorXd& q) const {
    if (!(x >= 0 && x <= getLength()))
        throw std::invalid_argument("calcMaterialPoint: x must be in [0, L]; got " + toText(x));
    requireBounded(y, "calcMaterialPoint: y");
    requireBounded(z, "calcMaterialPoint: z");
    requireSize(q, getNumCoordinates(), "calcMaterialPoint: q");
    return impl_->kinematics->materialPoint(x, y, z, q);
}

Eigen::VectorXd ReducedBeam::calcTipPose(const Eigen::VectorXd& q) const {
    requireSize(q, getNumCoordinates(), "calcTipPose: q");
    return impl_->kinematics->tipPose(q);
}

Eigen::MatrixXd ReducedBeam::calcTipPoseJacobian(const Eigen::VectorXd& q) const {
    requireSize(q, getNumCoordinates(), "calcTipPoseJacobian: q");
    return impl_->kinematics->tipPoseJacobian(q);
}

Eigen::MatrixXd ReducedBeam::getTipPoseHessian(int j) const {
    requireSecondOrderTip(*this, "getTipPoseHessian");
    const int components = impl_->tipPose.getNumBoundary();
    if (j < 0 || j >= components)
        throw std::invalid_argument("getTipPoseHessian: j must be in [0, " +
                                    std::to_string(components) + ")");
    return impl_->tipPose.hessian(j);
}

Eigen::VectorXd ReducedBeam::solveBoundaryCoordinates(const Eigen::VectorXd& tipPose,
                                                      const Eigen::VectorXd& normalModes) const {
    requireBoundary(*this, "solveBoundaryCoordinates");
    requireSize(tipPose, getNumBoundaryCoordinates(), "solveBoundaryCoordinates: tipPose");
    requireSize(normalModes, getNumNormalModes(), "solveBoundaryCoordinates: normalModes");
    return impl_->tipPose.solveBoundary(tipPose, normalModes);
}

Eigen::VectorXd ReducedBeam::calcMobilizerTipPose(const Eigen::VectorXd& q) const {
    requireSecondOrderTip(*this, "calcMobilizerTipPose");
    requireSize(q, getNumCoordinates(), "calcMobilizerTipPose: q");
    return impl_->mobilizerTipPose.evaluate(q);
}

Eigen::MatrixXd ReducedBeam::calcMobilizerTipPoseJacobian(const Eigen::VectorXd& q) const {
    requireSecondOrderTip(*this, "calcMobilizerTipPoseJacobian");
    requireSize(q, getNumCoordinates(), "calcMobilizerTipPoseJacobian: q");
    return impl_->mobilizerTipPose.jacobian(q);
}

Eigen::MatrixXd ReducedBeam::getMobilizerTipPoseHessian(int j) const {
    requireSecondOrderTip(*this, "getMobilizerTipPoseHessian");
    const int components = impl_->tipPose.getNumBoundary();
    if (j < 0 || j >= components)
        throw std::invalid_argument("getMobilizerTipPoseHessian: j must be in [0, " +
                                    std::to_string(components) + ")");
    return impl_->mobilizerTipPose.hessian(j);
}

Eigen::VectorXd ReducedBeam::calcMobilizerTipPoseCurvature(const Eigen::VectorXd& qdot) const {
    requireSecondOrderTip(*this, "calcMobilizerTipPoseCurvature");
    requireSize(qdot, getNumCoordinates(), "calcMobilizerTipPoseCurvature: qdot");
    return impl_->mobilizerTipPose.curvature(qdot);
}

Eigen::VectorXd ReducedBeam::solveBoundaryFromMobilizerTipPose(
    const Eigen::VectorXd& mobilizerPose, const Eigen::VectorXd& normalModes) const {
    requireBoundary(*this, "solveBoundaryFromMobilizerTipPose");
    requireSize(mobilizerPose, getNumBoundaryCoordinates(),
                "solveBoundaryFromMobilizerTipPose: mobilizerPose");
    requireSize(normalModes, getNumNormalModes(), "solveBoundaryFromMobilizerTipPose: normalModes");
    return impl_->mobilizerTipPose.solveBoundary(mobilizerPose, normalModes);
}

Eigen::Vector3d ReducedBeam::calcFirstMassMoment(const Eigen::VectorXd& q) const {
    requireSize(q, getNumCoordinates(), "calcFirstMassMoment: q");
    return impl_->invariants.firstMoment * impl_->monomials.value(q);
}

const BeamDefinition& ReducedBeam::getDefinition() const { return impl_->definition; }

namespace {

/** (r x f, f, (dr/dq)^T f) for a force f at a point r = Phi s(q). */
Eigen::VectorXd pointForce(const Eigen::Matrix<double, 3, Eigen::Dynamic>& Phi,
                           const Eigen::VectorXd& s, const Eigen::MatrixXd& dsdq,
                           const Eigen::Vector3d& f) {
    Eigen::VectorXd Q(6 + dsdq.cols());
    Q << Eigen::Vector3d(Phi * s).cross(f), f, (Phi * dsdq).transpose() * f;
    return Q;
}

}  // namespace

Eigen::VectorXd ReducedBeam::calcUniformLoadForces(const Eigen::VectorXd& q,
                                                   const Eigen::Vector3d& f) const {
    requireSize(q, getNumCoordinates(), "calcUniformLoadForces: q");
    requireBounded(f, "calcUniformLoadForces: the load per length");
    const model::MonomialBasis& basis = impl_->monomials;
    // The invariant integrates r_a, hence the moment ∫ r_a x f and the generalized forces; the
    // resultant is ∫ f dx = L f (pointForce's resultant is that of a single point's force).
    Eigen::VectorXd Q = pointForce(impl_->axisIntegral, basis.value(q), basis.jacobian(q), f);
    Q.segment<3>(3) = getLength() * f;
    return Q;
}

Eigen::VectorXd ReducedBeam::calcDistributedLoadForces(
    const Eigen::VectorXd& q, const std::function<Eigen::Vector3d(double)>& f) const {
    requireSize(q, getNumCoordinates(), "calcDistributedLoadForces: q");
    const model::MonomialBasis& basis = impl_->monomials;
    const Eigen::VectorXd s = basis.value(q);
    const Eigen::MatrixXd dsdq = basis.jacobian(q);
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(6 + getNumCoordinates());
    for (const Impl::AxisSample& p : impl_->axisSamples) {
        const Eigen::Vector3d load = f(p.x);
        if (!isBounded(load))
            throw std::invalid_argument(
                "calcDistributedLoadForces: the load function returned a non-finite force per "
                "length (or one beyond +-" + toText(kMaxMagnitude) + ") at x = " + toText(p.x) +
                " m");
        Q += p.weight * pointForce(p.Phi, s, dsdq, load);
    }
    return Q;
}

Eigen::Vector3d ReducedBeam::calcAxisFirstMoment(const Eigen::VectorXd& q) const {
    requireSize(q, getNumCoordinates(), "calcAxisFirstMoment: q");
    return impl_->axisIntegral * impl_->monomials.value(q);
}

Eigen::MatrixXd ReducedBeam::calcMassMatrix(const Eigen::VectorXd& q) const {
    requireSize(q, getNumCoordinates(), "calcMassMatrix: q");
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
    Eigen::MatrixXd M =
        model::InertiaEvaluation(impl_->invariants, impl_->monomials, q, zero).massMatrix();
    requireFiniteResult(M, "calcMassMatrix");
    return M;
}

BeamDynamics ReducedBeam::calcDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                                       const FrameMotion& frame) const {
    const int n = getNumCoordinates();
    requireSize(q, n, "calcDynamics: q");
    requireSize(qdot, n, "calcDynamics: qdot");
    requireBounded(frame.angularVelocity, "calcDynamics: frame.angularVelocity");
    requireBounded(frame.linearVelocity, "calcDynamics: frame.linearVelocity");
    requireBounded(frame.gravity, "calcDynamics: frame.gravity");
    const model::InertiaEvaluation inertia(impl_->invariants, impl_->monomials, q, qdot);

    BeamDynamics out;
    out.massMatrix = inertia.massMatrix();
    const Eigen::MatrixXd& M = out.massMatrix;
    // M [alpha; a; qddot] + velocity forces = gravity + elastic + damping (+ applied).
    out.force = -inertia.velocityForces(frame.angularVelocity);
    out.force.tail(n).noalias() -= getStiffnessMatrix() * q;
    if (!impl_->undamped) out.force.tail(n).noalias() -= getDampingMatrix() * qdot;
    // Uniform gravity is an inertial field: ∫rho L^T g = M(:, v) g.
    out.force += M.middleCols<3>(3) * frame.gravity;

    Eigen::VectorXd w(6 + n);
    w << frame.angularVelocity, frame.linearVelocity, qdot;
    out.kineticEnergy = 0.5 * w.dot(M.lazyProduct(w));
    out.strainEnergy = 0.5 * q.dot(getStiffnessMatrix() * q);
    out.gravityEnergy = -frame.gravity.dot(inertia.firstMoment());
    requireFiniteResult(out.massMatrix, "calcDynamics");
    requireFiniteResult(out.force, "calcDynamics");
    requireFiniteResult(Eigen::Vector3d(out.kineticEnergy, out.strainEnergy, out.gravityEnergy),
                        "calcDynamics");
    return out;
}

}  // namespace flexbeam
