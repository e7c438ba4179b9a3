#ifndef FLEXBEAM_FLEXIBLE_BEAM_H_
#define FLEXBEAM_FLEXIBLE_BEAM_H_

/** @file
A reduced nonlinear beam in a Simbody tree (docs/simbody.md §3).

The beam's frame B is fixed to a frame body F at X_FB: the root section is clamped there. F is
either a body of yours (a hub, a link: the beam is clamped to it) or a body the beam creates
and carries on a mobilizer you choose (a Free mobilizer for a floating beam, a Pin, ...). The
tip is a real MobilizedBody, child of F, whose pose is the deformed tip section: rigid bodies,
joints, constraints, forces and further beams attach to it (unless the beam is reduced with
ReductionBasis::CantileverModes, which has no tip coordinates and so no tip body). Its
mobilities are the physical tip pose (MobilizedBody::Bushing for the spatial beam,
MobilizedBody::Planar for the planar one); the beam's normal modes are Z state of the FlexibleBeamSubsystem. The tip body's frame
is the deformed tip section's: origin on its axis point, x along the section's normal (the
deformed axis' tangent: no shear), y and z along b2 and b3 carried by the deformation
(the section's principal axes when it has no twist).

Any body can be the frame body, Ground included (a cantilever clamped to the world). Gravity on
the beam's own distributed mass comes from the system's Force::Gravity or Force::UniformGravity
(docs/simbody.md §3.4); distributed loads are set on the beam (setUniformLoad,
setDistributedLoad); anything else acts through the frame and tip bodies. For N beams in series
see FlexibleBeamSeries.h; flexbeam/FlexBeam.h includes every public header.

@code
  MobilizedBody::Pin hub(matter.Ground(), Transform(), hubBody, Transform());
  flexbeam::FlexibleBeam blade(beams, hub, Transform(), model);       // clamped to the hub
  MobilizedBody::Pin elbow(blade.updTipBody(), Transform(), linkBody, Transform());
  flexbeam::FlexibleBeam floating(beams, model, [&](const Body& b) {  // frame on a Free joint
      return MobilizedBody::Free(matter.Ground(), Transform(), b, Transform()); });
@endcode */

#include <Eigen/Dense>
#include <Simbody.h>

#include <array>
#include <complex>
#include <functional>
#include <memory>
#include <vector>

#include "flexbeam/FlexibleBeamSubsystem.h"
#include "flexbeam/Linearization.h"
#include "flexbeam/ReducedBeam.h"

// The fixed-size Eigen type FlexibleBeam returns, completed here before any client code, as
// ReducedBeam.h completes its own (why: there).
static_assert(sizeof(Eigen::Matrix<std::complex<double>, 6, 1>) > 0,
              "FlexibleBeam::calcModeDeflection");

namespace flexbeam {

namespace internal {
class BeamElement;
}

struct FlexibleBeamOptions {
    /** Share of the beam's mass given to each Simbody body the beam creates (the tip body, and
    the frame body when the beam creates it). Simbody needs them to have mass; the element
    removes exactly what they carry, so results do not depend on it (within
    [kMinBodyMassFraction, 1]). */
    double bodyMassFraction = 0.05;
    /** Below it the bodies' inertias approach underflow and Simbody's solve loses meaning. */
    static constexpr double kMinBodyMassFraction = 1e-6;
};

/** The family holding the largest of `energies` (indexed by int(ModeFamily), e.g. from
FlexibleBeam::calcModeFamilyEnergies). */
ModeFamily dominantFamily(const std::array<double, 4>& energies);

class FlexibleBeam {
public:
    /** Root clamped to the existing body `frameBody` at X_FB. */
    FlexibleBeam(FlexibleBeamSubsystem& beams, SimTK::MobilizedBody& frameBody,
                 const SimTK::Transform& X_FB, const ReducedBeam& model,
                 const FlexibleBeamOptions& options = FlexibleBeamOptions());
    /** The beam creates its frame body (beam frame = body frame) and `makeMobilizer` puts it on
    the mobilizer of your choice, e.g. a Free one from Ground for a floating beam. */
    FlexibleBeam(FlexibleBeamSubsystem& beams, const ReducedBeam& model,
                 const std::function<SimTK::MobilizedBody(const SimTK::Body&)>& makeMobilizer,
                 const FlexibleBeamOptions& options = FlexibleBeamOptions());

    const ReducedBeam& getModel() const;
    const SimTK::MobilizedBody& getFrameBody() const;
    SimTK::MobilizedBody& updFrameBody();
    const SimTK::Transform& getBeamFrameInFrameBody() const;  ///< X_FB
    /** The tip body; throws std::invalid_argument for a beam without one (hasTipBody()). */
    const SimTK::MobilizedBody& getTipBody() const;
    SimTK::MobilizedBody& updTipBody();
    /** False for a beam reduced with ReductionBasis::CantileverModes: its coordinates are its
    modes alone (all Z state), so it has no tip body and nothing can be joined to its tip. */
    bool hasTipBody() const;

    /** A uniform load per unit length on the axis, constant in Ground [N/m]. It is
    conservative: its potential is part of the subsystem's energy. Set before realizeTopology. */
    void setUniformLoad(const SimTK::Vec3& forcePerLengthInGround);
    /** A load per unit length f(x, t) on the axis, in Ground [N/m], x in [0, L]; it has no
    potential. Set before realizeTopology. */
    void setDistributedLoad(const std::function<SimTK::Vec3(double x, double t)>& forcePerLength);

    /** qbar = (boundary, normal modes) of the reduced model (Position stage). */
    Eigen::VectorXd calcElasticCoordinates(const SimTK::State& state) const;
    /** d/dt qbar (Velocity stage). */
    Eigen::VectorXd calcElasticRates(const SimTK::State& state) const;
    /** Sets the tip mobilities (if it has a tip body) and the normal modes so that the beam has
    elastic coordinates q and rates qdot. */
    void setElasticState(SimTK::State& state, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& qdot) const;

    /** X_GB: the beam frame B in Ground (the root section: origin on the axis, b1 along the
    undeformed axis, b2 and b3 the reference axes; Position stage). */
    SimTK::Transform calcBeamFrameInGround(const SimTK::State& state) const;
    /** The tip body's pose in the beam frame B: the deformed tip section relative to the root
    (Position stage). The tip body's frame is the tip section's, origin on its axis point; its
    pose in Ground is getTipBody().getBodyTransform(). Without a tip body, the tip section's
    pose (calcSectionTransformInGround at x = L, relative to B). */
    SimTK::Transform calcTipTransformInBeamFrame(const SimTK::State& state) const;
    /** The tip body's rotation relative to the beam frame B as a rotation vector (angle times
    unit axis, the log map), in B (Position stage). It is the model's vartheta(L) to third order
    in the deformation (the tip mobilizer's angles are second-order exact, docs/theory.md
    §4.4). */
    SimTK::Vec3 calcTipRotationVector(const SimTK::State& state) const;
    /** Its component along the beam axis b1: the tip twist [rad] (0 for a planar beam). */
    SimTK::Real calcTipTwist(const SimTK::State& state) const;
    /** Deformed section at x in [0, L]: axis point and orientation, in Ground. */
    SimTK::Transform calcSectionTransformInGround(const SimTK::State& state, double x) const;
    /** Velocity in Ground of the deformed section's axis point at x in [0, L] (Velocity stage):
    the frame's motion carried to the point plus the elastic rate. */
    SimTK::Vec3 calcSectionVelocityInGround(const SimTK::State& state, double x) const;
    SimTK::Real calcStrainEnergy(const SimTK::State& state) const;
    /** Internal loads at station x in [0, L] from the elastic strains
    (ReducedBeam::calcSectionLoads): what the part beyond x exerts on the part before it,
    moment then force, in the deformed section's axes (x along its normal, y and z along b2
    and b3 carried by the deformation; Position stage). Exact for tip loads; under distributed and inertial loads
    they carry the modal truncation and converge with modes and beams in series. */
    SimTK::SpatialVec calcSectionLoads(const SimTK::State& state, double x) const;
    /** The same loads resolved in Ground. */
    SimTK::SpatialVec calcSectionLoadsInGround(const SimTK::State& state, double x) const;
    /** What the beam exerts on its frame body at the root section: calcSectionLoadsInGround at
    x = 0 (Position stage). */
    SimTK::SpatialVec calcRootSectionLoadsInGround(const SimTK::State& state) const;

    /** A mode of `linearization` (of this beam's system) as this beam's deflected shape at x in
    [0, L]: the change of the section's rotation vector and position relative to the beam
    frame B per unit modal amplitude, (rotation, displacement) in B. The section moves as
    Re(deflection e^(eigenvalue t)); the motion of B itself (a hub's, a floating frame's) is
    not part of it. */
    Eigen::Matrix<std::complex<double>, 6, 1> calcModeDeflection(
        const SystemLinearization& linearization, const SystemMode& mode, double x) const;
    /** Where the mode's motion of this beam lies: the kinetic energy of its deflection moving
    at unit rate, (1/2) integral over the span, split by ModeFamily (indexed by
    int(ModeFamily)): axial rho A |du|^2, bending along b2 rho A |dv|^2 + rho I3 |dtheta3|^2,
    along b3 rho A |dw|^2 + rho I2 |dtheta2|^2, torsion rho (I2 + I3) |dphi|^2 [kg m^2 per
    unit modal amplitude squared]. Energies of beams in series add up. */
    std::array<double, 4> calcModeFamilyEnergies(const SystemLinearization& linearization,
                                                 const SystemMode& mode) const;
    /** The same for several modes at once (the section geometry is evaluated once for all:
    what a Campbell diagram labelling every mode wants). */
    std::vector<std::array<double, 4>> calcModeFamilyEnergies(
        const SystemLinearization& linearization, const std::vector<SystemMode>& modes) const;
    /** The family of the largest energy: how a Campbell diagram labels a mode flap, lag or
    torsion. */
    ModeFamily classifyMode(const SystemLinearization& linearization, const SystemMode& mode) const;
    std::vector<ModeFamily> classifyModes(const SystemLinearization& linearization,
                                          const std::vector<SystemMode>& modes) const;

    /** The model's validity range, ReducedBeam::kMaxTipRotation: the tip section's rotation
    relative to the beam frame, |vartheta(L)| (docs/simbody.md §5). */
    static constexpr double kMaxTipRotation = ReducedBeam::kMaxTipRotation;
    /** |vartheta(L)|: the magnitude of the tip rotation vector [rad] (Position stage). */
    double calcTipRotation(const SimTK::State& state) const;
    bool isWithinValidityRange(const SimTK::State& state) const;
    /** The beam's own momentum (its true distributed mass; the Simbody bodies' mass shares are
    not part of it): angular about the Ground origin, then linear, in Ground (Velocity stage). */
    SimTK::SpatialVec calcMomentumInGround(const SimTK::State& state) const;

private:
    std::shared_ptr<internal::BeamElement> element_;
};

}  // namespace flexbeam

#endif  // FLEXBEAM_FLEXIBLE_BEAM_H_
