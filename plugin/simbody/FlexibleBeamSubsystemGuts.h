#ifndef FLEXBEAM_SIMBODY_FLEXIBLE_BEAM_SUBSYSTEM_GUTS_H_
#define FLEXBEAM_SIMBODY_FLEXIBLE_BEAM_SUBSYSTEM_GUTS_H_

/** @file
Implementation of FlexibleBeamSubsystem: Z state of all elements, the joint pre-solve at
Dynamics stage and the zdot refresh at Acceleration stage (docs/simbody.md §2). */

#include <simbody/internal/ForceSubsystemGuts.h>

#include <memory>
#include <vector>

#include "FlexibleElement.h"
#include "TreeJointSolve.h"
#include "flexbeam/FlexibleBeamSubsystem.h"

namespace flexbeam {

class FlexibleBeamSubsystem::Guts : public SimTK::ForceSubsystem::Guts {
public:
    Guts();
    Guts* cloneImpl() const override { return new Guts(*this); }

    internal::FlexibleElementIndex adoptElement(std::shared_ptr<internal::FlexibleElement> element);
    int getNumElements() const { return int(elements_.size()); }
    const internal::FlexibleElement& getElement(internal::FlexibleElementIndex e) const {
        return *elements_[e];
    }

    /** The element's slice of this subsystem's Z. */
    Eigen::VectorXd getElementZ(const SimTK::State& s, internal::FlexibleElementIndex e) const;
    internal::ElementContext makeContext(const SimTK::State& s) const;

    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
    SimTK::Real calcElementKineticEnergy(const SimTK::State& s) const;
    SimTK::Real getCouplingResidual(const SimTK::State& s) const;
    /** How the joint solve of a system without enabled constraints is done: on the tree in
    O(bodies) when every element's interface is local to one joint (TreeJointSolve), else in
    mobility space. The tests force the mobility-space solve to check one against the other. */
    enum class JointSolve { Automatic, MobilitySpace };
    void setJointSolve(JointSolve method) {
        jointSolve_ = method;
        invalidateSubsystemTopologyCache();
    }
    /** Whether the last evaluation of `s` used the tree solve (Dynamics stage). */
    bool solvedOnTree(const SimTK::State& s) const;
    /** Every element's dependent coordinates and rates set so its constraints hold. */
    void projectConstraints(SimTK::State& s) const;

    int realizeSubsystemTopologyImpl(SimTK::State& s) const override;
    int realizeSubsystemModelImpl(SimTK::State& s) const override;
    int realizeSubsystemDynamicsImpl(const SimTK::State& s) const override;
    int realizeSubsystemAccelerationImpl(const SimTK::State& s) const override;
    int realizeSubsystemReportImpl(const SimTK::State& s) const override;
    int calcDecorativeGeometryAndAppendImpl(
        const SimTK::State& s, SimTK::Stage stage,
        SimTK::Array_<SimTK::DecorativeGeometry>& geometry) const override;

private:
    /** Element e's linearization; its failure is re-thrown naming the element and the time,
    and said once on stderr (an integrator would report only that it cannot advance). */
    internal::InterfaceLinearization linearizeElement(const SimTK::State& s,
                                                      const internal::ElementContext& context,
                                                      internal::FlexibleElementIndex e) const;
    /** Interface accelerations of every element, stacked, from Simbody's results. */
    Eigen::VectorXd gatherAccelerations(const SimTK::Vector& udot,
                                        const SimTK::Vector_<SimTK::SpatialVec>& A_GB) const;
    void gatherAccelerations(const SimTK::Vector& udot,
                             const SimTK::Vector_<SimTK::SpatialVec>& A_GB,
                             Eigen::VectorXd& acc) const;
    /** The joint solve of every element's linearization with Simbody's accelerations: forces,
    multipliers and predicted interface accelerations into `work`. By probes of Simbody's
    constrained solve when constraints are enabled; otherwise on the tree in O(bodies) when the
    elements allow it (§2.4), else in mobility space from Simbody's operators (docs/simbody.md
    §2.2). */
    struct CouplingCache;
    bool hasEnabledConstraints(const SimTK::State& s) const;
    void solveByProbes(const SimTK::State& s, CouplingCache& work) const;
    void solveInMobilitySpace(const SimTK::State& s, CouplingCache& work) const;
    /** Both take work.acc0 from calcUnconstrainedAcc0. solveOnTree is false if the tree solve
    is not planned or a joint's system is singular. */
    bool solveOnTree(const SimTK::State& s, CouplingCache& work) const;
    /** acc0 of the tree solves: Simbody's accelerations under every other force, constraints
    ignored (there are none enabled). */
    void calcUnconstrainedAcc0(const SimTK::State& s, CouplingCache& work) const;
    /** Writes the frame Jacobian of `body` at its origin (6 x nu, (angular, linear) in
    Ground) into rows [row, row + 6) of J. */
    void addFrameJacobianRows(const SimTK::State& s, const SimTK::MobilizedBody& body,
                              Eigen::MatrixXd& J, int row) const;
    /** Adds stacked interface forces into Simbody's force arrays. */
    void scatterForces(const Eigen::VectorXd& forces, SimTK::Vector& mobilityForces,
                       SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const;
    /** zdot = bias + gain * acc of each element, from the Dynamics-stage linearizations. */
    void writeZDot(const SimTK::State& s, const CouplingCache& cache,
                   const Eigen::VectorXd& accelerations) const;

    /** Every Force::Gravity and Force::UniformGravity of the system's GeneralForceSubsystems
    (Topology stage). */
    void findGravityForces() const;
    struct GravityForce {
        SimTK::SubsystemIndex subsystem;  // a GeneralForceSubsystem
        SimTK::ForceIndex index;
        bool uniform;  // Force::UniformGravity (else Force::Gravity)
    };
    mutable std::vector<GravityForce> gravityForces_;

    std::vector<std::shared_ptr<internal::FlexibleElement>> elements_;
    // Model-stage results: where each element's interface accelerations and constraint
    // multipliers start (each element owns its Z slice, assigned at Topology stage).
    mutable std::vector<int> interfaceStart_;
    mutable int interfaceSize_ = 0;
    mutable std::vector<int> constraintStart_;
    mutable int numConstraints_ = 0;
    JointSolve jointSolve_ = JointSolve::Automatic;
    mutable internal::TreeJointSolve treeSolve_;  // planned at Model stage
    struct CouplingCache {  // Dynamics stage
        std::vector<internal::InterfaceLinearization> elements;
        Eigen::VectorXd predicted;  // interface accelerations the coupling predicts
        Eigen::VectorXd multipliers;  // of the elements' constraints, stacked
        // Work arrays of the joint solve, kept so that evaluations reuse their storage.
        Eigen::VectorXd acc0, b, solution, forces;
        Eigen::MatrixXd Psi, J, MInv, JMInv, A;
        Eigen::PartialPivLU<Eigen::MatrixXd> lu;
        internal::TreeJointSolve::Work tree;
        SimTK::Vector udot0;  // Simbody's accelerations under the other forces
        SimTK::Vector_<SimTK::SpatialVec> A_GB0;
        bool onTree = false;  // which solve produced the results
        // Acceleration stage: Simbody's accelerations, read back for zdot and the residual.
        SimTK::Vector_<SimTK::SpatialVec> A_GBActual;
        Eigen::VectorXd actual;
    };
    mutable SimTK::CacheEntryIndex couplingIndex_, residualIndex_;
};

}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_FLEXIBLE_BEAM_SUBSYSTEM_GUTS_H_
