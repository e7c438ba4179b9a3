// The joint solve on the tree (TreeJointSolve, docs/simbody.md §2.4) against the mobility-space
// solve it replaces: the same accelerations and zdot, to round-off, on trees that exercise each
// part of the recursion (floating roots, prescribed and locked joints, beams in series and as
// branches, inextensible beams with and without modes, a rigid body on a tip, an element acting
// on one body only). Both solves are also checked by Simbody itself: the accelerations it
// computes with the forces applied equal the predicted ones (the coupling residual).

#include <gtest/gtest.h>

#include <Simbody.h>

#include <functional>
#include <memory>

#include "SimbodyTestSupport.h"
#include "SliderElement.h"
#include "SubsystemAccess.h"
#include "TestBeams.h"
#include "TreeJointSolve.h"
#include "flexbeam/FlexibleBeamSeries.h"

namespace flexbeam {
namespace {

using namespace SimTK;
using JointSolve = internal::SubsystemAccess::JointSolve;

struct Evaluation {
    Vector udot, zdot;
    double residual = 0;
    bool onTree = false;
};

/** `state`'s variables realized to Acceleration with the joint solve `method`. */
Evaluation evaluate(test::BeamTestSystem& t, const State& state, JointSolve method) {
    auto& guts = internal::SubsystemAccess::updGuts(t.beams);
    guts.setJointSolve(method);
    State s = t.system.realizeTopology();
    t.system.realizeModel(s);
    s.updQ() = state.getQ();
    s.updU() = state.getU();
    s.updZ() = state.getZ();
    s.setTime(state.getTime());
    t.system.realize(s, Stage::Acceleration);
    return {s.getUDot(), s.getZDot(), t.beams.getCouplingResidual(s), guts.solvedOnTree(s)};
}

double maxAbs(const Vector& v) { return v.size() ? max(abs(v)) : 0.0; }

/** Sets every q, u and z of `t` to small pseudo-random values (a state in the beams' range),
projects the beams' constraints, and compares both solves there. */
void expectBothSolvesAgree(test::BeamTestSystem& t, unsigned seed) {
    State s = t.system.realizeTopology();
    t.system.realizeModel(s);
    const Eigen::VectorXd q = test::randomVector(s.getNQ(), 0.05, seed);
    const Eigen::VectorXd u = test::randomVector(s.getNU(), 0.5, seed + 1);
    const Eigen::VectorXd z = test::randomVector(s.getNZ(), 0.01, seed + 2);
    for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] += q(i);
    for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = u(i);
    for (int i = 0; i < s.getNZ(); ++i) s.updZ()[i] += z(i);
    s.setTime(0.3);
    t.system.realize(s, Stage::Position);
    t.system.projectQ(s, 1e-12);  // unit quaternions of free and ball joints
    t.beams.projectConstraints(s);

    const Evaluation tree = evaluate(t, s, JointSolve::Automatic);
    const Evaluation dense = evaluate(t, s, JointSolve::MobilitySpace);
    EXPECT_TRUE(tree.onTree);
    EXPECT_FALSE(dense.onTree);
    const double scale = std::max(1.0, maxAbs(dense.udot));
    EXPECT_LT(maxAbs(tree.udot - dense.udot), 1e-10 * scale);
    EXPECT_LT(maxAbs(tree.zdot - dense.zdot), 1e-10 * std::max(1.0, maxAbs(dense.zdot)));
    EXPECT_LT(tree.residual, 1e-10 * scale);
    EXPECT_LT(dense.residual, 1e-10 * scale);
    EXPECT_GT(maxAbs(dense.udot), 1e-3);  // something moves
}

ReductionOptions options(BeamVariant variant, int modes, AxialModel axial) {
    ReductionOptions o;
    o.elements = 6, o.normalModes = modes, o.variant = variant, o.axial = axial;
    return o;
}

TEST(TreeJointSolve, FloatingSpatialSeriesWithARigidBodyOnItsTip) {
    test::BeamTestSystem t;
    Force::Gravity(t.forces, t.matter, -YAxis, 9.81);
    FlexibleBeamSeries series(
        t.beams, BeamDefinition::uniform(1.5, test::distinctSection()), 3,
        options(BeamVariant::Spatial, 2, AxialModel::Dynamic), [&](const Body& body) {
            return MobilizedBody::Free(t.matter.Ground(), Transform(), body, Transform());
        });
    const Body::Rigid payload(MassProperties(0.4, Vec3(0.1, 0, 0), Inertia(0.01, 0.02, 0.03)));
    MobilizedBody::Ball(series.updTipBody(), Transform(), payload, Transform(Vec3(-0.1, 0, 0)));
    expectBothSolvesAgree(t, 11);
}

TEST(TreeJointSolve, InextensiblePlanarSeriesOnAPrescribedHub) {
    for (int modes : {0, 1}) {  // without modes the constraint's own term S is zero
        SCOPED_TRACE(modes);
        test::BeamTestSystem t;
        const Body::Rigid hubBody(MassProperties(2.0, Vec3(0), Inertia(0.5)));
        MobilizedBody::Pin hub(t.matter.Ground(), Transform(), hubBody, Transform());
        Motion::Sinusoid(hub, Motion::Position, 0.8, 3.0, 0.2);
        FlexibleBeamSeries series(t.beams, hub, Transform(Vec3(0.2, 0, 0)),
                                  BeamDefinition::uniform(4.0, test::distinctSection()), 4,
                                  options(BeamVariant::Planar, modes, AxialModel::Inextensible));
        expectBothSolvesAgree(t, 21 + modes);
    }
}

TEST(TreeJointSolve, BranchesLockedJointsAndAnElementOnOneBody) {
    test::BeamTestSystem t;
    Force::Gravity(t.forces, t.matter, -YAxis, 9.81);
    const Body::Rigid link(MassProperties(0.8, Vec3(0.3, 0, 0), Inertia(0.01, 0.08, 0.08)));
    MobilizedBody::Pin shoulder(t.matter.Ground(), Transform(Rotation(0.3, XAxis)), link,
                                Transform());
    const ReducedBeam upper(1.0, test::distinctSection(),
                            options(BeamVariant::Spatial, 2, AxialModel::Inextensible));
    FlexibleBeam arm(t.beams, shoulder, Transform(Vec3(0.4, 0, 0)), upper);
    // A second beam on a pin at the first one's tip, a rigid branch on the shoulder, and a
    // locked joint (its subtree moves rigidly with its parent).
    const ReducedBeam lower(0.8, test::distinctSection(),
                            options(BeamVariant::Spatial, 1, AxialModel::Dynamic));
    FlexibleBeam forearm(t.beams, lower, [&](const Body& body) {
        return MobilizedBody::Pin(arm.updTipBody(), Transform(), body, Transform());
    });
    MobilizedBody::Pin branch(shoulder, Transform(Vec3(-0.2, 0, 0)), link, Transform());
    MobilizedBody::Slider locked(forearm.updTipBody(), Transform(), link, Transform());
    Motion::Steady(locked, 0);
    internal::SubsystemAccess::updGuts(t.beams).adoptElement(std::make_shared<test::SliderElement>(
        branch, Vec3(0.5, 0.1, -0.2), UnitVec3(1, 1, 0.5), 0.7, 40, 0.3, 0.1, -0.2));
    expectBothSolvesAgree(t, 31);
}

TEST(TreeJointSolve, PlansOnlyInterfacesLocalToOneJoint) {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    const Body::Rigid body(MassProperties(1, Vec3(0), Inertia(1)));
    MobilizedBody::Pin a(matter.Ground(), Transform(), body, Transform());
    MobilizedBody::Pin b(a, Transform(), body, Transform());
    MobilizedBody::Pin c(b, Transform(), body, Transform());
    State s = system.realizeTopology();
    system.realizeModel(s);
    auto canPlan = [&](const std::vector<internal::ElementInterface>& interfaces,
                       const std::vector<int>& constraints) {
        std::vector<const internal::ElementInterface*> pointers;
        std::vector<int> starts, constraintStarts;
        int start = 0, constraintStart = 0;
        for (std::size_t e = 0; e < interfaces.size(); ++e) {
            pointers.push_back(&interfaces[e]);
            starts.push_back(start), start += interfaces[e].size();
            constraintStarts.push_back(constraintStart), constraintStart += constraints[e];
        }
        internal::TreeJointSolve solve;
        return solve.plan(matter, s, pointers, constraints, starts, constraintStarts);
    };
    const MobilizedBodyIndex ia = a.getMobilizedBodyIndex(), ib = b.getMobilizedBodyIndex();
    const UIndex ub = b.getFirstUIndex(s), uc = c.getFirstUIndex(s);
    EXPECT_TRUE(canPlan({{{ia}, {ub}}}, {1}));       // a beam: frame body and its child's u
    EXPECT_TRUE(canPlan({{{ib}, {}}, {{}, {uc}}}, {0, 0}));
    EXPECT_FALSE(canPlan({{{ia}, {uc}}}, {0}));      // c's parent is b, not a
    EXPECT_FALSE(canPlan({{{ia, ib}, {}}}, {0}));    // two bodies
    EXPECT_FALSE(canPlan({{{ia}, {}}}, {1}));        // a multiplier without a joint
    EXPECT_FALSE(canPlan({{{ia}, {ub}}, {{}, {ub}}}, {0, 0}));  // two elements on b's u
    EXPECT_FALSE(canPlan({{{ia}, {ub, uc}}}, {0}));  // u of two joints
}

TEST(TreeJointSolve, ConstrainedElementOnAPrescribedJointIsSolvedInMobilitySpace) {
    // An inextensible beam whose tip mobilities are all prescribed: the tree solve does not
    // apply (its multiplier has no free motion to act on) and the subsystem says so.
    test::BeamTestSystem t;
    const Body::Rigid link(MassProperties(0.8, Vec3(0.3, 0, 0), Inertia(0.01, 0.08, 0.08)));
    MobilizedBody::Pin hub(t.matter.Ground(), Transform(), link, Transform());
    const ReducedBeam model(1.0, test::distinctSection(),
                            options(BeamVariant::Planar, 1, AxialModel::Inextensible));
    FlexibleBeam beam(t.beams, hub, Transform(), model);
    Motion::Steady(beam.updTipBody(), 0);
    State s = t.system.realizeTopology();
    t.system.realize(s, Stage::Instance);
    const auto& guts = internal::SubsystemAccess::getGuts(t.beams);
    internal::TreeJointSolve solve;
    std::vector<const internal::ElementInterface*> interfaces{&guts.getElement(
        internal::FlexibleElementIndex(0)).getInterface()};
    ASSERT_TRUE(solve.plan(t.matter, s, interfaces, {1}, {0}, {0}));
    EXPECT_FALSE(solve.appliesAt(t.matter, s));
}

}  // namespace
}  // namespace flexbeam
