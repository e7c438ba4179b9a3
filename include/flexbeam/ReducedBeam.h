#ifndef FLEXBEAM_REDUCED_BEAM_H_
#define FLEXBEAM_REDUCED_BEAM_H_

/** @file
The reduced geometrically nonlinear beam, free of Simbody (docs/theory.md).

A beam of length L is described in its frame B: origin on the axis at the root section, b1
along the undeformed axis, b2 and b3 the reference axes (the principal axes of an untwisted
section; docs/theory.md §10). Its elastic coordinates are
qbar = (qbar_b, qbar_n): the tip node's boundary coordinates (Spatial: u, v, w, phi, theta2,
theta3 = translation and small-rotation vector of the tip section; Planar: u, v, theta3) and k
normal coordinates (Craig-Bampton's fixed-interface modes, or those of the free-tip basis,
ReductionBasis); in the cantilever-mode basis the k normal coordinates alone (no qbar_b). The
root is clamped to B.

The only approximation beyond the finite-element discretization and its reduction is the field's:
the displacement of every material point is the paper's second-order expansion (eq. 14),
r = r0 + S qbar + G(qbar) qbar, or with ReductionOptions::fieldOrder p > 2 (planar, inextensible,
cantilever modes) the expansion to order p (docs/theory.md §14). The energies are exact
functionals of that field:
  T = 1/2 ∫rho |pdot|^2 dV = 1/2 w^T M(qbar) w,   V = 1/2 qbar^T K qbar - g . (m c(qbar))
with generalized velocities w = (omega, v, qbardot) (frame angular velocity and frame-origin
velocity, both resolved in B, then the elastic rates). M(qbar) is a Gram matrix, positive
semi-definite for every qbar. The equations of motion, for frame acceleration alpha (angular) and
a (absolute acceleration of the frame origin), both resolved in B, are
  M(qbar) [alpha; a; qbarddot] = f(qbar, qbardot, omega, g) + Q_applied
with f from calcDynamics(); T + V is an exact integral of them when Q_applied = 0 and there is
no damping. Run-time cost depends only on the number of coordinates, never on the mesh used to
build the model. Copies share one immutable model. */

#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <vector>

#include "flexbeam/BeamSection.h"
#include "flexbeam/ReductionOptions.h"

// The fixed-size Eigen types the API returns, completed here, before any client code: GCC
// instantiates a class template's member declarations looking operators up where it is first
// completed, so in a Simbody client with `using namespace SimTK;` at file scope Eigen's own
// `SizeAtCompileTime != 2` would find SimTK's catch-all operator!= (SimTKcommon's common.h) and
// fail to compile. Every other Eigen type of the API is already a member of one of its structs.
static_assert(sizeof(Eigen::Matrix<double, 6, 1>) == 6 * sizeof(double),
              "ReducedBeam::calcSectionLoads");
static_assert(sizeof(Eigen::Matrix<double, 6, Eigen::Dynamic>) > 0,
              "ReducedBeam::calcSectionPoseJacobian");

namespace flexbeam {

/** Rigid motion of the beam frame, resolved in the beam frame B. */
struct FrameMotion {
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();  ///< omega_GB in B
    Eigen::Vector3d linearVelocity = Eigen::Vector3d::Zero();   ///< velocity of B's origin in B
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();          ///< gravity acceleration in B
};

/** M and f of the beam's equations at one instant; coordinates ordered (omega, v, qbar). */
struct BeamDynamics {
    Eigen::MatrixXd massMatrix;  ///< (6+n) x (6+n), symmetric
    Eigen::VectorXd force;       ///< 6+n: minus velocity, elastic and damping terms, plus gravity
    double kineticEnergy = 0;
    double strainEnergy = 0;
    /** -g . (m c): gravity potential relative to the frame origin (add -m g . p_GB). */
    double gravityEnergy = 0;
};

/** Deformed section at a station x along the beam, in the beam frame. */
struct SectionPose {
    Eigen::Vector3d position;        ///< deformed axis point, from the frame origin
    Eigen::Vector3d rotationVector;  ///< vartheta of the section (exact rotation exp(vartheta~))
    /** The field's R: second order, I + vartheta~ + theta~theta~/2; with
    ReductionOptions::fieldOrder p > 2 (planar), cos and sin of the angle to order p. */
    Eigen::Matrix3d directionCosines;
};

/** Every number passed to a ReducedBeam call (coordinates, rates, tip poses, frame motion,
loads, section offsets) must be finite and within +-kMaxMagnitude, and every vector must have
the documented size; otherwise the call throws std::invalid_argument naming the argument. A
result that would still overflow (a beam whose properties sit near BeamSection's limits) throws
std::runtime_error instead of returning inf or NaN. */
class ReducedBeam {
public:
    /** The largest magnitude of any number a call accepts: far beyond any physical coordinate,
    rate or load, and small enough that their squares stay finite. */
    static constexpr double kMaxMagnitude = 1e50;
    /** Whether x is a number a call accepts: finite and within +-kMaxMagnitude. */
    static bool isWithinMagnitude(double x) { return x >= -kMaxMagnitude && x <= kMaxMagnitude; }
    /** Validity range of the second-order field (docs/simbody.md §5): the tip section's
    rotation relative to the beam frame, |vartheta(L)|, at most this [rad]. Beyond it the
    field's third-order error exceeds about 1 % of the deflection: put more beams in series. */
    static constexpr double kMaxTipRotation = 0.3;

    /** Discretizes `beam` with `options.elements` elements, reduces it in `options.basis` with
    `options.normalModes` normal modes and computes every invariant. Throws
    std::invalid_argument naming the parameter for invalid input. */
    ReducedBeam(const BeamDefinition& beam, const ReductionOptions& options);
    /** A uniform beam. */
    ReducedBeam(double length, const BeamSection& section, const ReductionOptions& options,
                const BeamDamping& damping = BeamDamping());

    const ReductionOptions& getOptions() const;
    double getLength() const;
    double getMass() const;
    int getNumCoordinates() const;          ///< n = boundary + normal modes
    /** 6 (Spatial) or 3 (Planar); 0 in ReductionBasis::CantileverModes. */
    int getNumBoundaryCoordinates() const;
    int getNumNormalModes() const;

    /** Reduced elastic stiffness K, modal mass M_e = ∫rho S^T S and damping D (n x n). */
    const Eigen::MatrixXd& getStiffnessMatrix() const;
    const Eigen::MatrixXd& getModalMassMatrix() const;
    const Eigen::MatrixXd& getDampingMatrix() const;
    /** Circular frequencies of the normal coordinates [rad/s]: Craig-Bampton's fixed-interface
    modes, or the free-tip subspace's with its tip clamped (docs/theory.md §11.2). */
    const Eigen::VectorXd& getNormalModeFrequencies() const;
    /** The family of each normal mode kept, in the order of getNormalModeFrequencies(). */
    const std::vector<ModeFamily>& getNormalModeFamilies() const;
    /** Lowest `count` clamped-free circular frequencies of the reduced model [rad/s], `count`
    in [0, getNumClampedFrequencies()]. An inextensible beam's are those with its axial
    boundary coordinate held, as its constraint holds it. The last is the fastest vibration of
    the model, which bounds an explicit integrator's step (docs/simbody.md §8): in Craig-Bampton's
    basis the top Ritz value of its subspace, far above the beam's own and rising steeply with
    every mode kept; in the free-tip basis the beam's own (docs/theory.md §11). */
    Eigen::VectorXd calcClampedFrequencies(int count) const;
    /** The coordinates free to vibrate: getNumCoordinates(), less the axial boundary coordinate
    if holdsAxialBoundaryCoordinate(). */
    int getNumClampedFrequencies() const;
    /** Inextensible with boundary coordinates: the axial one, qbar_b's first, is held at zero
    (by the FlexibleBeam's constraint, theory §9). A cantilever-mode beam has no such coordinate
    (its modes have no axial content), so nothing is held. */
    bool holdsAxialBoundaryCoordinate() const;

    /** Deformed section at x in [0, L]. */
    SectionPose calcSectionPose(double x, const Eigen::VectorXd& q) const;
    /** d(rotationVector, position)/dq of calcSectionPose (6 x n): how the section moves for a
    small change of q (exact: the pose is a polynomial in q, of degree fieldOrder). */
    Eigen::Matrix<double, 6, Eigen::Dynamic> calcSectionPoseJacobian(double x,
                                                                     const Eigen::VectorXd& q) const;
    /** Internal loads at station x from the generalized strains (theory §10.4): what the part
    beyond x exerts on the part before it, in the section's reference axes: moments
    (M1 = GJ phi', (M2, M3) = D (-w'', v''), D the bending tensor turned by the twist), then
    forces (N = EA u', V2 = -M3', V3 = M2'). Exact for tip loads; under distributed or inertial
    loads they carry the modal truncation. */
    Eigen::Matrix<double, 6, 1> calcSectionLoads(double x, const Eigen::VectorXd& q) const;
    /** Place of material point (x, y, z) in the beam frame, by the beam's field (eq. 14, or of
    order fieldOrder). */
    Eigen::Vector3d calcMaterialPoint(double x, double y, double z, const Eigen::VectorXd& q) const;

    /** Physical tip pose P(qbar) = qbar_b + h(qbar) (theory §4.3): Spatial (translation of the
    tip section centroid, rotation vector vartheta(L)); Planar (t_x, t_y, vartheta_3). In the
    cantilever-mode basis P is the modes' tip displacement, linear part included. */
    Eigen::VectorXd calcTipPose(const Eigen::VectorXd& q) const;
    /** dP/dqbar (6 or 3 x n). */
    Eigen::MatrixXd calcTipPoseJacobian(const Eigen::VectorXd& q) const;
    /** d^2 P_j / dqbar^2 (n x n, constant: P is quadratic). With fieldOrder > 2 P is not
    quadratic, and this and the mobilizer calls below throw std::invalid_argument (such a beam
    has no tip body to carry). */
    Eigen::MatrixXd getTipPoseHessian(int j) const;
    /** Solves P(qbar_b, qbar_n) = tipPose for qbar_b by Newton's method to round-off. Throws
    std::runtime_error if the deformation is too large for the map to be inverted, and
    std::invalid_argument for a beam without boundary coordinates (CantileverModes). */
    Eigen::VectorXd solveBoundaryCoordinates(const Eigen::VectorXd& tipPose,
                                             const Eigen::VectorXd& normalModes) const;

    /** The tip pose in the coordinates of the Simbody mobilizer that carries a tip body
    (theory §4.4): Planar (vartheta3, t1, t2) for MobilizedBody::Planar; Spatial body-fixed
    X-Y-Z angles then translation for MobilizedBody::Bushing. Quadratic in q. */
    Eigen::VectorXd calcMobilizerTipPose(const Eigen::VectorXd& q) const;
    /** Its Jacobian (6 or 3 x n). */
    Eigen::MatrixXd calcMobilizerTipPoseJacobian(const Eigen::VectorXd& q) const;
    /** Its Hessian d^2 p_j / dq^2 (n x n, constant). */
    Eigen::MatrixXd getMobilizerTipPoseHessian(int j) const;
    /** (qdot^T H_j qdot)_j: d^2 p/dt^2 along a motion with qddot = 0. */
    Eigen::VectorXd calcMobilizerTipPoseCurvature(const Eigen::VectorXd& qdot) const;
    /** Solves calcMobilizerTipPose(qbar_b, qbar_n) = mobilizerPose for qbar_b (Newton, to
    round-off); throws std::runtime_error when the deformation is too large to invert, and
    std::invalid_argument for a beam without boundary coordinates (CantileverModes). */
    Eigen::VectorXd solveBoundaryFromMobilizerTipPose(const Eigen::VectorXd& mobilizerPose,
                                                      const Eigen::VectorXd& normalModes) const;
    /** m c(q): the first mass moment about the beam frame's origin, in the beam frame. */
    Eigen::Vector3d calcFirstMassMoment(const Eigen::VectorXd& q) const;
    /** The beam this model was reduced from. */
    const BeamDefinition& getDefinition() const;

    /** M(q) only (cheaper than calcDynamics). */
    Eigen::MatrixXd calcMassMatrix(const Eigen::VectorXd& q) const;
    /** M and f (see file comment) with energies. */
    BeamDynamics calcDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                              const FrameMotion& frame) const;

    /** Generalized forces (omega, v, qbar ordering) of a load per unit length acting on the
    axis, f(x) resolved in the beam frame: ∫ (r_a x f, f, (dr_a/dq)^T f) dx. A uniform load uses
    the exact invariant ∫ Phi_a dx; a varying one is integrated with 5 Gauss points per finite
    element (exact for loads polynomial of degree <= 4 in x; with fieldOrder p > 2, max(5, p + 2)
    points, exact to degree 2 at least). */
    Eigen::VectorXd calcUniformLoadForces(const Eigen::VectorXd& q,
                                          const Eigen::Vector3d& forcePerLength) const;
    Eigen::VectorXd calcDistributedLoadForces(
        const Eigen::VectorXd& q,
        const std::function<Eigen::Vector3d(double x)>& forcePerLength) const;
    /** ∫ r_a dx: the axis line's first moment, for the potential of a uniform load. */
    Eigen::Vector3d calcAxisFirstMoment(const Eigen::VectorXd& q) const;

    class Impl;
    const Impl& getImpl() const { return *impl_; }

private:
    std::shared_ptr<const Impl> impl_;
};

}  // namespace flexbeam

#endif  // FLEXBEAM_REDUCED_BEAM_H_
