#ifndef FLEXBEAM_SIMBODY_BEAM_ELEMENT_H_
#define FLEXBEAM_SIMBODY_BEAM_ELEMENT_H_

/** @file
The reduced beam as a FlexibleElement (docs/simbody.md §3).

Coordinates. The reduced model lives in qbar = (qbar_b, qbar_n). Simbody integrates the tip
mobilities p (the physical tip pose in the tip mobilizer's coordinates) and the Z state
(qbar_n, qbar_n dot); qbar_b = P^-1(p; qbar_n) solves p = P(qbar) (TipPoseMap). With
y = (p, qbar_n):  qbar dot = Gamma ydot,  qbar ddot = Gamma yddot + gamma,
  Gamma = [Jb^-1, -Jb^-1 Jn; 0, I],  gamma = (-Jb^-1 (qbar dot^T H_j qbar dot)_j, 0).
The model's equations M [alpha; a; qbar ddot] = f + Q become, with Lambda = diag(I6, Gamma),
  Lambda^T M Lambda [alpha; a; yddot] = Lambda^T (f - M_q gamma) + Lambda^T Q,
the same physics in other coordinates (energy still conserved).

Interface. F's spatial acceleration and T's mobilities p (T's own acceleration, needed to cancel
its mass share, is expressed through them: BeamElement::addMassShares). The beam frame's
(alpha_B, a_B) follow from F's spatial acceleration, x_I = E acc + e0; the normal modes are
eliminated (Schur complement), so the beam's force on Simbody is E^T (b - dI (E acc + e0)).
Every Simbody body the beam created (the tip body, and the frame body if it made it) carries a
spherical mass share centred at its origin; the element applies M_S A_S - m_S g to it,
cancelling exactly the inertia and the gravity weight Simbody gives that share. An inextensible
beam adds one constraint, ubar_b = 0 (BeamElement::addAxialConstraint, theory §9). */

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "FlexibleElement.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace internal {

class BeamElement : public FlexibleElement {
public:
    BeamElement(const ReducedBeam& model, const SimTK::MobilizedBody& frameBody,
                const SimTK::Transform& X_FB, bool frameBodyIsShare, double shareMass,
                double shareInertia);
    /** Called once the tip body exists (a model with boundary coordinates). */
    void setTipBody(const SimTK::MobilizedBody& tip);
    /** Instead, for a model without boundary coordinates (ReductionBasis::CantileverModes): its
    interface is the frame body's acceleration alone and its Z all of its coordinates. Each
    throws std::logic_error for the other kind of model. */
    void setWithoutTipBody();
    bool hasTipBody() const { return hasTip_; }

    std::string getName() const override { return "FlexibleBeam"; }
    /** "FlexibleBeam on frame body MobilizedBodyIndex f, tip body t" (", without tip body" for
    a beam in cantilever modes). */
    std::string describe() const override;
    void checkTopology(const SimTK::MultibodySystem& system) const override;
    void resolveInterface(const SimTK::State& state) override;
    const ElementInterface& getInterface() const override { return interface_; }
    int getNumZ() const override { return 2 * model_.getNumNormalModes(); }
    /** Inextensible: one constraint, the axial boundary coordinate ubar_b = 0 (theory §9). */
    int getNumConstraints() const override { return axialConstraint_ ? 1 : 0; }
    std::vector<SimTK::QIndex> getDependentQ(const SimTK::State& state) const override;
    std::vector<SimTK::UIndex> getDependentU(const SimTK::State& state) const override;
    void projectConstraints(SimTK::State& state, const Eigen::VectorXd& z) const override;

    InterfaceLinearization linearize(const SimTK::State& state, const ElementContext& context,
                                     const Eigen::VectorXd& z) const override;
    bool calcStaticForces(const SimTK::State& state, const ElementContext& context,
                          const Eigen::VectorXd& z, StaticForces& forces) const override;
    SimTK::Real calcKineticEnergy(const SimTK::State& state, const Eigen::VectorXd& z) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& state, const ElementContext& context,
                                    const Eigen::VectorXd& z) const override;
    void appendDecorations(const SimTK::State& state, const Eigen::VectorXd& z,
                           SimTK::Array_<SimTK::DecorativeGeometry>& geometry) const override;

    void setUniformLoad(const SimTK::Vec3& f) { uniformLoad_ = f; }
    void setDistributedLoad(const std::function<SimTK::Vec3(double, double)>& f) { load_ = f; }

    const ReducedBeam& getModel() const { return model_; }
    const SimTK::MobilizedBody& getFrameBody() const { return frame_; }
    /** Throws std::invalid_argument, saying why, for a beam without tip body. */
    const SimTK::MobilizedBody& getTipBody() const;
    const SimTK::Transform& getX_FB() const { return X_FB_; }

    /** Elastic coordinates and rates from the Simbody state and z. */
    struct Elastic {
        Eigen::VectorXd q, qdot;
        Eigen::MatrixXd Gamma;  // qdot = Gamma ydot
        Eigen::VectorXd gamma;  // qddot = Gamma yddot + gamma
    };
    /** Solved once per state (Newton through the tip map) and kept in a lazy cache entry,
    Position or Velocity stage, that every accessor reads; recomputed when what it is computed
    from changed: this element's z (a z change invalidates only Dynamics in Simbody) and the
    tip mobilities' q (and u), which the entry records with z. Stage validity alone is not
    enough: Simbody 3.7 copies a State's cache with its stage versions, so a copy of a state
    whose q changed since its last realization takes the old entries for current. */
    const Elastic& calcElastic(const SimTK::State& state, const Eigen::VectorXd& z,
                               SimTK::Stage stage) const;
    void allocateCache(SimTK::State& state, SimTK::SubsystemIndex subsystem) const override;
    /** Tip mobilities and z that give elastic coordinates q, rates qdot. */
    void calcMobilities(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot, SimTK::Vector& p,
                        SimTK::Vector& pdot, Eigen::VectorXd& z) const;
    /** |vartheta(L)| (the in-plane angle for the planar beam). */
    double calcTipRotation(const Eigen::VectorXd& q) const;
    /** vartheta(L) ((0, 0, angle) for the planar beam). */
    Eigen::Vector3d calcTipRotationVector(const SimTK::State& state,
                                          const Eigen::VectorXd& z) const override;
    /** Warns once on stderr, naming the beam, its largest tip rotation and the time, when the
    beam has left its validity range: at once for an accepted (Report-stage) state; for states
    realized only to Acceleration, once the excursion has outlasted any single integrator step
    (RangeWatch), so that a rejected trial step does not raise it. */
    void checkValidity(const SimTK::State& state, const Eigen::VectorXd& z,
                       bool accepted) const override;

    /** The beam's momentum about the Ground origin, in Ground. */
    SimTK::SpatialVec calcMomentum(const SimTK::State& state, const Eigen::VectorXd& z) const;
    /** X_GB of the beam frame. */
    SimTK::Transform calcBeamFrame(const SimTK::State& state) const;
    /** The beam frame's angular velocity and origin velocity, in B (gravity left zero). */
    FrameMotion calcFrameMotion(const SimTK::State& state) const;
    /** w = (omega, v, qbar dot) of the reduced model. */
    Eigen::VectorXd calcGeneralizedVelocity(const SimTK::State& state, const Elastic& e) const;

private:
    struct CondensedEquations;  // the beam's equations with its modes eliminated (a Schur
                                // complement), at one state
    /** Cancels the mass shares of the Simbody bodies the beam created (simbody.md §3.4). */
    void addMassShares(const SimTK::State& state, const ElementContext& context,
                       InterfaceLinearization& lin) const;
    /** The Simbody bodies carrying a mass share: the tip body, and the frame body if the beam
    created it. */
    std::vector<const SimTK::MobilizedBody*> getShareBodies() const;
    /** The inextensibility constraint's terms of `lin`, on the interface (A_F, pddot). */
    void addAxialConstraint(const CondensedEquations& r, InterfaceLinearization& lin) const;
    /** Index, among the tip mobilities, of the translation along the beam axis. */
    int getAxialMobility() const;
    /** The beam's equations at this state in (frame acceleration, tip mobilities) with the
    modes eliminated: the interface inertia and right-hand side of docs/simbody.md §3.3. */
    CondensedEquations condenseModes(const SimTK::State& state, const ElementContext& context,
                                     const Eigen::VectorXd& z) const;

    ReducedBeam model_;
    SimTK::MobilizedBody frame_, tip_;
    SimTK::Transform X_FB_;
    double shareMass_, shareInertia_;
    bool frameBodyIsShare_;
    SimTK::Vec3 uniformLoad_{0};
    std::function<SimTK::Vec3(double, double)> load_;
    /** Out-of-range states seen at Acceleration stage, not yet known to be accepted. An
    integrator never goes back in time except to retry a rejected step, so an in-range state
    at or before the first bad time discards them; out-of-range states at more distinct,
    increasing times than one step has stages (kConfirmingTimes) confirm the excursion. */
    struct RangeWatch {
        static constexpr int kConfirmingTimes = 8;
        double firstTime = 0, lastTime = 0, largestRotation = 0;
        int distinctTimes = 0;  // 0: nothing pending
    };
    void warnOutOfRange(double rotation, double time) const;
    /** What carries loads on the tip body besides this beam (a body mobilized from it, or a
    Constraint on it), described for a message; empty if nothing. Topology stage. */
    std::string describeTipAttachment(const SimTK::SimbodyMatterSubsystem& matter) const;
    /** Warns once on stderr when the beam is reduced in the free-tip basis (theory §11) but its
    tip carries something that can load it with a moment, which that basis resists too stiffly
    (a tip moment's static rotation comes out about 10 % short). */
    void warnIfFreeTipIsLoaded(const SimTK::SimbodyMatterSubsystem& matter) const;
    mutable std::atomic<bool> warnedLoadedFreeTip_{false};
    mutable std::mutex rangeWatchMutex_;  // States may be realized in several threads
    mutable RangeWatch rangeWatch_;
    mutable std::atomic<bool> warnedOutOfRange_{false};
    /** The axial boundary coordinate is held by a constraint (ReducedBeam::
    holdsAxialBoundaryCoordinate: inextensible, with a tip). */
    bool axialConstraint_;
    /** The model has boundary coordinates (not CantileverModes), so the beam has a tip body:
    set by setTipBody, which the constructor's caller must then call. */
    bool hasTip_;
    struct ElasticCache {
        Elastic elastic;
        Eigen::VectorXd inputs;  // the z, tip q (and u) the entry was computed from
    };
    /** What calcElastic is computed from, into `inputs` (its storage reused): z's modes
    (Position) or all of z (Velocity), then the tip mobilities' q, then (Velocity) their u. */
    void recordElasticInputs(const SimTK::State& state, const Eigen::VectorXd& z, bool velocity,
                             Eigen::VectorXd& inputs) const;
    /** Whether `inputs` (recordElasticInputs) are this state's: compared in place, since every
    accessor of every evaluation asks. */
    bool areElasticInputs(const Eigen::VectorXd& inputs, const SimTK::State& state,
                          const Eigen::VectorXd& z, bool velocity) const;
    /** Into `e`, whose storage is reused: the cache entries keep theirs between states. */
    void computeElastic(const SimTK::State& state, const Eigen::VectorXd& z, SimTK::Stage stage,
                        Elastic& e) const;
    using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
    /** Gamma = d qbar / d(p, qbar_n), p the tip mobilizer's q, and Jb^-1 (nb x nb). */
    void calcCoordinateJacobian(const Eigen::VectorXd& q, Eigen::MatrixXd& Gamma,
                                SmallMatrix& JbInverse) const;
    SimTK::QIndex tipFirstQ_;  // Model stage (resolveInterface)
    mutable SimTK::SubsystemIndex cacheSubsystem_;
    mutable SimTK::CacheEntryIndex positionCache_, velocityCache_;  // Topology stage
    /** alpha of the constraint's drift stabilization Cddot + 3 alpha Cdot + 2 alpha^2 C = 0. */
    double stabilizationRate_ = 0;
    ElementInterface interface_;
};

}  // namespace internal
}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_BEAM_ELEMENT_H_
