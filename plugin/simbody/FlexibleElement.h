#ifndef FLEXBEAM_SIMBODY_FLEXIBLE_ELEMENT_H_
#define FLEXBEAM_SIMBODY_FLEXIBLE_ELEMENT_H_

/** @file
The small internal interface through which FlexibleBeamSubsystem couples an element with extra
(Z) state to Simbody exactly (docs/simbody.md §2). An element names its interface: Simbody
bodies (spatial acceleration A_GB, spatial force at the body origin, both in Ground) and
mobilities (udot, mobility force). At Dynamics stage it states the forces it applies to its
interface as an affine function of the interface accelerations,
    forces = rhs - inertia * accelerations,
having eliminated its own internal accelerations (the Schur complement of its modes). The
subsystem solves all elements and Simbody jointly; zdot is affine in the same accelerations.
Elements simpler than a beam (a point mass sliding on a spring
inside a body) test the coupling against native Simbody models. */

#include <Eigen/Dense>
#include <Simbody.h>

#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include "FailureWatch.h"
#include "flexbeam/BuildCheck.h"

namespace flexbeam {
namespace internal {

/** The position of an element in its FlexibleBeamSubsystem, in the order elements were added
(as a MobilizedBodyIndex is a body's in its matter subsystem). */
SimTK_DEFINE_UNIQUE_INDEX_TYPE(FlexibleElementIndex);

struct ElementInterface {
    std::vector<SimTK::MobilizedBodyIndex> bodies;
    std::vector<SimTK::UIndex> mobilities;
    int size() const { return 6 * int(bodies.size()) + int(mobilities.size()); }
};

/** What the subsystem tells an element at Dynamics stage. */
struct ElementContext {
    const SimTK::MultibodySystem& system;
    SimTK::Vec3 gravity;  ///< sum of the enabled Force::Gravity vectors, in Ground
};

/** An element's coupling at one state, affine in the interface accelerations `acc` and in the
multipliers `mu` of the element's own constraints (none for most elements):
    forces on the interface = rhs - inertia acc + constraintForce mu,
    0 = constraintRow acc + constraintSelf mu + constraintBias   (one row per constraint),
    zdot = zdotBias + zdotGain acc + zdotConstraintGain mu. */
struct InterfaceLinearization {
    Eigen::MatrixXd inertia;
    Eigen::VectorXd rhs;
    Eigen::VectorXd zdotBias;
    Eigen::MatrixXd zdotGain;
    Eigen::MatrixXd constraintForce;     ///< interface size x constraints
    Eigen::MatrixXd constraintRow;       ///< constraints x interface size
    Eigen::MatrixXd constraintSelf;      ///< constraints x constraints
    Eigen::VectorXd constraintBias;      ///< constraints
    Eigen::MatrixXd zdotConstraintGain;  ///< numZ x constraints
};

/** What an element's potential energy V exerts at rest, -dV (the exact gradient statics
Newton-steps on, docs/simbody.md §5): spatial forces on bodies (at the body origin, in Ground),
forces on mobilities, and forces on the element's Z positions. For each of the element's
dependent coordinates (getDependentQ order) its constraint gives the derivatives of that
coordinate along the others it depends on: Simbody coordinates and the element's Z positions. */
struct StaticForces {
    std::vector<std::pair<SimTK::MobilizedBodyIndex, SimTK::SpatialVec>> bodies;
    std::vector<std::pair<SimTK::UIndex, SimTK::Real>> mobilities;
    Eigen::VectorXd zPositions;
    struct Dependence {
        std::vector<std::pair<SimTK::QIndex, SimTK::Real>> q;
        Eigen::VectorXd zPositions;
    };
    std::vector<Dependence> dependents;
};

class FlexibleElement {
public:
    virtual ~FlexibleElement() = default;

    virtual std::string getName() const = 0;
    /** The element as a message names it, e.g. its type and bodies (Model stage on). */
    virtual std::string describe() const { return getName(); }
    /** Throws if the element does not fit `system` (e.g. a body of another system). */
    virtual void checkTopology(const SimTK::MultibodySystem& system) const = 0;
    /** Called at Model stage, once Simbody has assigned its q and u indices. */
    virtual void resolveInterface(const SimTK::State& /*state*/) {}
    /** Valid from Model stage on. */
    virtual const ElementInterface& getInterface() const = 0;
    /** The element's Z state is (positions, rates): getNumZPositions() coordinates, then their
    time derivatives (statics varies the positions and zeroes the rates). */
    virtual int getNumZ() const = 0;
    int getNumZPositions() const { return getNumZ() / 2; }
    /** Where the element's Z lives in the State: set by its subsystem at Topology stage. */
    void assignZ(SimTK::SubsystemIndex subsystem, SimTK::ZIndex start) const {
        zSubsystem_ = subsystem, zStart_ = start;
    }
    SimTK::ZIndex getZStart() const { return zStart_; }
    /** The element's slice of its subsystem's Z (any stage from Model on). */
    Eigen::VectorXd getZ(const SimTK::State& state) const {
        const SimTK::Vector& all = state.getZ(zSubsystem_);
        Eigen::VectorXd z(getNumZ());
        for (int i = 0; i < z.size(); ++i) z(i) = all[zStart_ + i];
        return z;
    }
    void setZ(SimTK::State& state, const Eigen::VectorXd& z) const {
        SimTK::Vector& all = state.updZ(zSubsystem_);
        for (int i = 0; i < z.size(); ++i) all[zStart_ + i] = z(i);
    }
    /** Called at Topology stage: the element may allocate cache entries of its own in
    `subsystem` (e.g. lazily computed coordinates). */
    virtual void allocateCache(SimTK::State& /*state*/, SimTK::SubsystemIndex /*subsystem*/) const {}
    virtual Eigen::VectorXd getDefaultZ() const { return Eigen::VectorXd::Zero(getNumZ()); }
    /** Constraints the element imposes between its interface and its Z (e.g. an inextensible
    beam's axis); their multipliers are solved jointly with Simbody's accelerations. */
    virtual int getNumConstraints() const { return 0; }
    /** Simbody coordinates the element's constraints determine from the others and Z (Model
    stage). */
    virtual std::vector<SimTK::QIndex> getDependentQ(const SimTK::State&) const { return {}; }
    /** The rates of the dependent coordinates, in the same order (Model stage). */
    virtual std::vector<SimTK::UIndex> getDependentU(const SimTK::State&) const { return {}; }
    /** Sets the dependent coordinates and their rates so the constraints hold exactly. */
    virtual void projectConstraints(SimTK::State&, const Eigen::VectorXd& /*z*/) const {}

    /** The element's coupling at this state (Velocity stage): forces on the interface =
    rhs - inertia * accelerations, and zdot = zdotBias + zdotGain * accelerations, with the
    accelerations ordered as the interface (A_GB of each body as (angular, linear), then each
    udot). */
    virtual InterfaceLinearization linearize(const SimTK::State& state,
                                             const ElementContext& context,
                                             const Eigen::VectorXd& z) const = 0;

    /** -dV of calcPotentialEnergy at this configuration (Position stage); false if the
    element does not provide it (statics then differences the energy). */
    virtual bool calcStaticForces(const SimTK::State& /*state*/, const ElementContext& /*context*/,
                                  const Eigen::VectorXd& /*z*/, StaticForces& /*forces*/) const {
        return false;
    }

    /** Kinetic energy the element adds to what Simbody's matter reports (Velocity stage). */
    virtual SimTK::Real calcKineticEnergy(const SimTK::State& state,
                                          const Eigen::VectorXd& z) const = 0;
    /** Potential energy the element adds to what Simbody's other forces report. */
    virtual SimTK::Real calcPotentialEnergy(const SimTK::State& state,
                                            const ElementContext& context,
                                            const Eigen::VectorXd& z) const = 0;

    /** A place to check the element's validity range. Called at Acceleration stage for every
    state realized that far, trial states of the integrators included (`accepted` false: the
    state may belong to a step the integrator will reject), and at Report stage (`accepted`
    true: a state the caller kept). It runs on every evaluation, so it must be cheap. */
    virtual void checkValidity(const SimTK::State&, const Eigen::VectorXd& /*z*/,
                               bool /*accepted*/) const {}

    /** The rotation vector of the element's tip section relative to its root frame, what its
    validity range bounds (Position stage); zero for an element without such a range. */
    virtual Eigen::Vector3d calcTipRotationVector(const SimTK::State& /*state*/,
                                                  const Eigen::VectorXd& /*z*/) const {
        return Eigen::Vector3d::Zero();
    }

    virtual void appendDecorations(const SimTK::State&, const Eigen::VectorXd& /*z*/,
                                   SimTK::Array_<SimTK::DecorativeGeometry>&) const {}

    /** The subsystem's record of this element's evaluation failures: what it says on stderr,
    and when (FailureWatch). */
    mutable FailureWatch evaluationFailures;

private:
    mutable SimTK::SubsystemIndex zSubsystem_;
    mutable SimTK::ZIndex zStart_;
};

}  // namespace internal
}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_FLEXIBLE_ELEMENT_H_
