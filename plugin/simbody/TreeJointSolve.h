#ifndef FLEXBEAM_SIMBODY_TREE_JOINT_SOLVE_H_
#define FLEXBEAM_SIMBODY_TREE_JOINT_SOLVE_H_

/** @file
The joint solve of FlexibleBeamSubsystem on a tree in O(bodies): an articulated-body recursion
that carries the elements' interface inertias (docs/simbody.md §2.4).

Simbody's response to the elements' forces F is linear: with acc0 the accelerations under every
other force, the change of the accelerations is that of the same tree at rest, without gravity,
under F alone, its prescribed and locked mobilities held. The elements state
F = rhs - D acc + B mu and 0 = C acc + S mu + c. When each element's interface is one body P and
mobilities of one mobilizer B whose parent is P (a beam: its frame body and its tip mobilities),
D couples only a body and its child, and the recursion of Featherstone's articulated-body
algorithm eliminates it exactly: at B's joint the unknowns are B's udot and the element's
multipliers, solved in terms of A_P. Each body then costs a few 6x6 products, whatever the number
of beams in series, instead of the nu columns of M^-1 and the dense (nu + constraints)^2 system of
the mobility-space solve. */

#include <Eigen/Dense>
#include <Simbody.h>

#include <vector>

#include "FlexibleElement.h"

namespace flexbeam {
namespace internal {

class TreeJointSolve {
public:
    /** Model stage. False, and nothing planned, if an element's interface is not local to one
    joint (more than one body; mobilities of several mobilizers, or of a mobilizer whose parent
    is not the element's body; constraints without mobilities; two elements on one joint's
    mobilities): the subsystem then solves densely. */
    bool plan(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
              const std::vector<const ElementInterface*>& interfaces,
              const std::vector<int>& numConstraints, const std::vector<int>& interfaceStart,
              const std::vector<int>& constraintStart);
    bool isPlanned() const { return planned_; }

    using Vec6 = Eigen::Matrix<double, 6, 1>;
    using Mat6 = Eigen::Matrix<double, 6, 6>;
    static constexpr int kMaxJointUnknowns = 12;  // a joint's mobilities + its element's multipliers
    static constexpr double kSingularPivot = 1e-14;  // smallest |pivot| / largest of a joint's LU
    using JointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJointUnknowns,
                                      kMaxJointUnknowns>;
    using JointByFrame = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxJointUnknowns, 6>;
    using FrameByJoint = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJointUnknowns>;
    using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJointUnknowns, 1>;
    using Hinge = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;

    /** Per-evaluation storage, kept in the subsystem's Dynamics cache entry (no allocation once
    sized). */
    struct Work {
        struct Body {
            Mat6 P;       // articulated inertia of the body's subtree with the elements in it
            Vec6 z;       // its bias force: P A + z is what the inboard joint must transmit
            Vec6 A;       // change of the spatial acceleration (angular, linear) in Ground
            Mat6 X;       // A_B = X A_P + H udot (at rest)
            Hinge H;      // H_PB_G
            bool free = true;       // udot free (not prescribed or locked)
            bool anchored = false;  // A cannot change: Ground, or held joints from Ground on
            JointByFrame gain;  // joint unknowns w = bias - gain A_P
            JointVector bias;
            Eigen::PartialPivLU<JointMatrix> lu;
        };
        std::vector<Body> bodies;
        Eigen::VectorXd udot;  // change of udot
        std::vector<Eigen::VectorXd> force0;  // rhs - D acc0, per element
        std::vector<Eigen::VectorXd> bias0;   // k = c + C acc0, per element (constrained ones)
    };

    /** The forces, multipliers and predicted interface accelerations (stacked as the
    subsystem stacks them) for the linearizations `elements` and Simbody's accelerations
    `acc0` under every other force. Position-stage quantities of `state` only. False, with the
    outputs unspecified, if a joint's system is singular (pivot ratio below kSingularPivot)
    although the whole may not be (an element constraint that does not involve the joint's
    motion): the subsystem then solves in mobility space. */
    bool solve(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
               const std::vector<InterfaceLinearization>& elements, const Eigen::VectorXd& acc0,
               Work& work, Eigen::VectorXd& predicted, Eigen::VectorXd& forces,
               Eigen::VectorXd& multipliers) const;

private:
    struct ElementPlan {
        int body = -1;   // the interface body (MobilizedBodyIndex), -1 if none
        int joint = -1;  // the mobilizer whose mobilities are in the interface, -1 if none
        std::vector<int> jointMobility;  // each interface mobility's index among the joint's u
        int interfaceStart = 0, constraintStart = 0, numConstraints = 0;
        int bodySize() const { return body >= 0 ? 6 : 0; }
    };
    struct BodyPlan {
        int parent = 0;
        int firstU = 0, numU = 0;
        int jointElement = -1;             // the element acting on this body's mobilities
        std::vector<int> bodyElements;     // elements on this body only (no mobilities)
    };
    bool planned_ = false;
    int numMobilities_ = 0;
    std::vector<ElementPlan> elements_;
    std::vector<BodyPlan> bodies_;  // by MobilizedBodyIndex; 0 is Ground
};

}  // namespace internal
}  // namespace flexbeam

#endif  // FLEXBEAM_SIMBODY_TREE_JOINT_SOLVE_H_
