#include "TreeJointSolve.h"

#include "EigenSimTK.h"

namespace flexbeam {
namespace internal {

using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex;

bool TreeJointSolve::plan(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
                          const std::vector<const ElementInterface*>& interfaces,
                          const std::vector<int>& numConstraints,
                          const std::vector<int>& interfaceStart,
                          const std::vector<int>& constraintStart) {
    planned_ = false;
    const int numBodies = matter.getNumBodies();
    numMobilities_ = matter.getNumMobilities();
    bodies_.assign(numBodies, BodyPlan());
    std::vector<int> ownerOfU(numMobilities_, 0);
    for (MobilizedBodyIndex b(1); b < numBodies; ++b) {
        const MobilizedBody& body = matter.getMobilizedBody(b);
        BodyPlan& p = bodies_[b];
        p.parent = int(body.getParentMobilizedBody().getMobilizedBodyIndex());
        p.firstU = int(body.getFirstUIndex(state));
        p.numU = body.getNumU(state);
        for (int u = p.firstU; u < p.firstU + p.numU; ++u) ownerOfU[u] = b;
    }
    elements_.assign(interfaces.size(), ElementPlan());
    for (std::size_t e = 0; e < interfaces.size(); ++e) {
        const ElementInterface& in = *interfaces[e];
        ElementPlan& p = elements_[e];
        p.interfaceStart = interfaceStart[e];
        p.constraintStart = constraintStart[e];
        p.numConstraints = numConstraints[e];
        if (in.bodies.size() > 1) return false;
        if (in.bodies.size() == 1) p.body = int(in.bodies[0]);
        if (in.mobilities.empty()) {
            // Its multipliers would have no joint to be solved at.
            if (p.numConstraints > 0) return false;
            if (p.body > 0) bodies_[p.body].bodyElements.push_back(int(e));
            continue;
        }
        for (SimTK::UIndex u : in.mobilities)
            if (int(u) < 0 || int(u) >= numMobilities_) return false;  // not of this tree
        p.joint = ownerOfU[in.mobilities[0]];
        BodyPlan& joint = bodies_[p.joint];
        for (SimTK::UIndex u : in.mobilities) {
            if (ownerOfU[u] != p.joint) return false;
            p.jointMobility.push_back(int(u) - joint.firstU);
        }
        if (p.body >= 0 && p.body != joint.parent) return false;
        if (joint.jointElement >= 0) return false;
        if (joint.numU + p.numConstraints > kMaxJointUnknowns) return false;
        joint.jointElement = int(e);
    }
    planned_ = true;
    return true;
}

namespace {

/** The spatial inertia about the body origin, (angular, linear) in Ground:
[m G, m [p]x; -m [p]x, m 1], p the mass centre and G the unit inertia about the origin. */
TreeJointSolve::Mat6 toEigen6(const SimTK::SpatialInertia& inertia) {
    const double m = inertia.getMass();
    const Eigen::Vector3d p = toEigen(inertia.getMassCenter());
    const SimTK::Mat33 G = inertia.getUnitInertia().toMat33();
    TreeJointSolve::Mat6 out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out(i, j) = m * G(i, j);
    out.block<3, 3>(0, 3) = m * skew(p);
    out.block<3, 3>(3, 0) = -m * skew(p);
    out.block<3, 3>(3, 3) = m * Eigen::Matrix3d::Identity();
    return out;
}

}  // namespace

bool TreeJointSolve::solve(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
                           const std::vector<InterfaceLinearization>& lins,
                           const Eigen::VectorXd& acc0, Work& work, Eigen::VectorXd& predicted,
                           Eigen::VectorXd& forces, Eigen::VectorXd& multipliers) const {
    // Notation of docs/simbody.md §2.4: everything is a change from acc0, of a tree at rest
    // under the elements' forces F_e = f_e - D_e x_e + B_e mu_e (f_e = rhs_e - D_e acc0_e) and
    // constraints 0 = C_e x_e + S_e mu_e + k_e (k_e = c_e + C_e acc0_e), x_e the change of
    // element e's interface accelerations. Spatial vectors are (angular, linear) in Ground, at
    // body origins.
    const int numBodies = int(bodies_.size());
    work.bodies.resize(numBodies);
    work.udot.setZero(numMobilities_);
    work.force0.resize(elements_.size());
    work.bias0.resize(elements_.size());
    for (std::size_t e = 0; e < elements_.size(); ++e) {
        const InterfaceLinearization& lin = lins[e];
        const ElementPlan& p = elements_[e];
        const auto a0 = acc0.segment(p.interfaceStart, lin.rhs.size());
        work.force0[e] = lin.rhs;
        work.force0[e].noalias() -= lin.inertia * a0;
        if (p.numConstraints == 0) continue;
        work.bias0[e] = lin.constraintBias;
        work.bias0[e].noalias() += lin.constraintRow * a0;
    }

    // Each body's own inertia about its origin, its shift from the parent and its hinge. A body
    // is anchored when its acceleration cannot change (Ground, and prescribed or locked joints
    // down from it): it needs no articulated inertia, and nothing below it reaches past it.
    Work::Body& ground = work.bodies[0];
    ground.A.setZero();
    ground.anchored = true;
    for (MobilizedBodyIndex b(1); b < numBodies; ++b) {
        const MobilizedBody& body = matter.getMobilizedBody(b);
        Work::Body& w = work.bodies[b];
        const BodyPlan& p = bodies_[b];
        w.free = body.getUDotMotionMethod(state) == SimTK::Motion::Free;
        w.anchored = !w.free && work.bodies[p.parent].anchored;
        w.A.setZero();
        if (w.anchored) continue;
        w.P = toEigen6(body.getBodySpatialInertiaInGround(state));
        w.z.setZero();
        const Eigen::Vector3d r = toEigen(
            body.getBodyOriginLocation(state) -
            matter.getMobilizedBody(MobilizedBodyIndex(p.parent)).getBodyOriginLocation(state));
        w.X.setIdentity();
        w.X.block<3, 3>(3, 0) = -skew(r);  // a_B = a_P + alpha x r
        w.H.resize(6, p.numU);
        for (int ux = 0; ux < p.numU; ++ux) {
            const SimTK::SpatialVec H = body.getHCol(state, SimTK::MobilizerUIndex(ux));
            for (int i = 0; i < 3; ++i) w.H(i, ux) = H[0][i], w.H(3 + i, ux) = H[1][i];
        }
        for (int e : p.bodyElements) {
            // F = f - D A on the body: its joint must transmit (M + D) A - f.
            w.P += lins[e].inertia.topLeftCorner<6, 6>();
            w.z -= work.force0[e].head<6>();
        }
    }

    // Tip to base: eliminate each joint's unknowns w = (udot, mu) = bias - gain A_P and add what
    // the subtree then needs from the parent, P A_P + z, to the parent's articulated inertia.
    // A held joint (prescribed or locked) has no udot unknowns, but its element's multipliers
    // still are (they act on the parent); an anchored body's need only K and g.
    for (int b = numBodies - 1; b >= 1; --b) {
        Work::Body& w = work.bodies[b];
        const BodyPlan& p = bodies_[b];
        const int je = p.jointElement;
        const ElementPlan* element = je >= 0 ? &elements_[je] : nullptr;
        const int mc = element ? element->numConstraints : 0;
        if (w.anchored && mc == 0) continue;
        Work::Body& parent = work.bodies[p.parent];
        const bool reachesParent = !parent.anchored;  // false for an anchored body
        if (reachesParent && element && element->body >= 0) {
            // The element's force on the parent: F_P = f_P - D_PP A_P - D_Pm udot + B_P mu.
            parent.P += lins[je].inertia.topLeftCorner<6, 6>();
            parent.z -= work.force0[je].head<6>();
        }
        Mat6 PX;
        if (reachesParent) {
            PX.noalias() = w.P * w.X;
            parent.P.noalias() += w.X.transpose() * PX;
            parent.z.noalias() += w.X.transpose() * w.z;
        }
        const int nu = w.free ? p.numU : 0, n = nu + mc;
        if (n == 0) continue;  // a held joint: the subtree moves rigidly with the parent

        JointMatrix K = JointMatrix::Zero(n, n);
        JointByFrame G = JointByFrame::Zero(n, 6);
        FrameByJoint L = FrameByJoint::Zero(6, n);
        JointVector g = JointVector::Zero(n);
        if (nu > 0) {
            // The joint's own equation H^T (P A_B + z) = tau with A_B = X A_P + H udot.
            const Hinge PH = w.P * w.H;
            K.topLeftCorner(nu, nu).noalias() = w.H.transpose() * PH;
            g.head(nu).noalias() = -w.H.transpose() * w.z;
            if (reachesParent) {
                G.topRows(nu).noalias() = w.H.transpose() * PX;
                L.leftCols(nu).noalias() = w.X.transpose() * PH;
            }
        }
        if (element) {
            // tau = Sel^T (f_m - D_mP A_P - D_mm Sel udot + B_m mu), and the constraints
            // C_P A_P + C_m Sel udot + S mu = -k.
            const InterfaceLinearization& lin = lins[je];
            const Eigen::VectorXd& f = work.force0[je];
            const std::vector<int>& sel = element->jointMobility;
            const int o = element->bodySize(), nm = nu > 0 ? int(sel.size()) : 0;
            const bool coupled = reachesParent && o > 0;
            for (int i = 0; i < nm; ++i) {
                g(sel[i]) += f(o + i);
                for (int j = 0; j < nm; ++j) K(sel[i], sel[j]) += lin.inertia(o + i, o + j);
                for (int k = 0; k < mc; ++k) {
                    K(sel[i], nu + k) -= lin.constraintForce(o + i, k);
                    K(nu + k, sel[i]) += lin.constraintRow(k, o + i);
                }
                if (coupled) {
                    G.row(sel[i]) += lin.inertia.block<1, 6>(o + i, 0);
                    L.col(sel[i]) += lin.inertia.block<6, 1>(0, o + i);
                }
            }
            if (mc > 0) {
                K.bottomRightCorner(mc, mc) = lin.constraintSelf;
                g.tail(mc) = -work.bias0[je];
                if (coupled) {
                    G.bottomRows(mc) = lin.constraintRow.leftCols<6>();
                    L.rightCols(mc) = -lin.constraintForce.topRows<6>();
                }
            }
        }
        w.lu.compute(K);
        // A joint system can be singular where the whole system is not (an element constraint
        // that does not involve the joint's motion): leave it to the mobility-space solve.
        const auto pivots = w.lu.matrixLU().diagonal().cwiseAbs();
        if (!(pivots.minCoeff() > kSingularPivot * pivots.maxCoeff())) return false;
        w.bias = w.lu.solve(g);
        if (!reachesParent) continue;  // A_P = 0: the unknowns are the bias
        w.gain = w.lu.solve(G);
        parent.P.noalias() -= L * w.gain;
        parent.z.noalias() += L * w.bias;
    }

    // Base to tip: the accelerations and multipliers.
    multipliers.setZero(multipliers.size());
    for (int b = 1; b < numBodies; ++b) {
        Work::Body& w = work.bodies[b];
        const BodyPlan& p = bodies_[b];
        const Work::Body& parent = work.bodies[p.parent];
        const int mc = p.jointElement >= 0 ? elements_[p.jointElement].numConstraints : 0;
        if (!parent.anchored) w.A.noalias() = w.X * parent.A;  // an anchored body's stays 0
        const int nu = w.free ? p.numU : 0;
        if (nu + mc == 0) continue;
        JointVector unknowns = w.bias;
        if (!parent.anchored) unknowns.noalias() -= w.gain * parent.A;
        if (nu > 0) {
            w.A.noalias() += w.H * unknowns.head(nu);
            work.udot.segment(p.firstU, nu) = unknowns.head(nu);
        }
        if (mc > 0)
            multipliers.segment(elements_[p.jointElement].constraintStart, mc) = unknowns.tail(mc);
    }

    // The interface accelerations and the elements' forces.
    predicted = acc0;
    for (std::size_t e = 0; e < elements_.size(); ++e) {
        const ElementPlan& p = elements_[e];
        const InterfaceLinearization& lin = lins[e];
        const int k = p.interfaceStart, n = int(lin.rhs.size());
        if (p.body >= 0) predicted.segment<6>(k) += work.bodies[p.body].A;
        for (std::size_t i = 0; i < p.jointMobility.size(); ++i)
            predicted(k + p.bodySize() + int(i)) +=
                work.udot(bodies_[p.joint].firstU + p.jointMobility[i]);
        auto F = forces.segment(k, n);
        F = lin.rhs;
        F.noalias() -= lin.inertia * predicted.segment(k, n);
        if (p.numConstraints > 0)
            F.noalias() +=
                lin.constraintForce * multipliers.segment(p.constraintStart, p.numConstraints);
    }
    return true;
}

}  // namespace internal
}  // namespace flexbeam
