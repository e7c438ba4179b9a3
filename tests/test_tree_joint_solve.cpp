// The joint solve on the tree (TreeJointSolve, docs/simbody.md §2.4) against the mobility-space
// solve it replaces: the same accelerations and zdot, to round-off, on trees that exercise each
// part of the recursion (floating roots, beams clamped to Ground, welds, prescribed and locked
// joints, beams in series, as branches and several on one body, inextensible beams with and
// without modes, a rigid body on a tip, elements acting on one body only, and synthetic
// elements whose inertia is not symmetric, whose constraint force is not the constraint row's
// transpose and whose mobilities are a permuted subset of a joint's). Both solves are also
// checked by Simbody itself: the accelerations it computes with the forces applied equal the
// predicted ones (the coupling residual).

#include <gtest/gtest.h>

#include <Simbody.h>

#include <functional>
#include <memory>
#include <random>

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

/** An element with no state whose linearization is random but fixed: an inertia that is
positive definite but not symmetric, a constraint force that is not the constraint row's
transpose, optionally a zero constraint self-term, on `bodies` (at most one for the tree
solve) and the mobilities `local` of `joint` in that order. */
class SyntheticElement : public internal::FlexibleElement {
public:
    SyntheticElement(std::vector<MobilizedBody> bodies, MobilizedBody joint, std::vector<int> local,
                     int constraints, bool zeroSelf, unsigned seed, bool constrainBodyOnly = false)
        : bodies_(std::move(bodies)), joint_(joint), local_(std::move(local)),
          constraints_(constraints), zeroSelf_(zeroSelf), constrainBodyOnly_(constrainBodyOnly),
          seed_(seed) {}
    std::string getName() const override { return "synthetic"; }
    void checkTopology(const MultibodySystem&) const override {}
    void resolveInterface(const State& s) override {
        interface_.bodies.clear(), interface_.mobilities.clear();
        for (const MobilizedBody& b : bodies_) interface_.bodies.push_back(b.getMobilizedBodyIndex());
        for (int i : local_) interface_.mobilities.push_back(UIndex(joint_.getFirstUIndex(s) + i));
    }
    const internal::ElementInterface& getInterface() const override { return interface_; }
    int getNumZ() const override { return 0; }
    int getNumConstraints() const override { return constraints_; }
    internal::InterfaceLinearization linearize(const State&, const internal::ElementContext&,
                                               const Eigen::VectorXd&) const override {
        const int n = interface_.size(), m = constraints_;
        std::mt19937 gen(seed_);
        std::uniform_real_distribution<double> uniform(-1, 1);
        const auto random = [&](int rows, int cols) {
            Eigen::MatrixXd r(rows, cols);
            for (int i = 0; i < rows; ++i)
                for (int j = 0; j < cols; ++j) r(i, j) = uniform(gen);
            return r;
        };
        internal::InterfaceLinearization lin;
        const Eigen::MatrixXd A = random(n, n);
        lin.inertia = 0.3 * A * A.transpose() + 0.05 * Eigen::MatrixXd::Identity(n, n) +
                      0.05 * random(n, n);
        lin.rhs = random(n, 1);
        lin.zdotBias.resize(0), lin.zdotGain.resize(0, n);
        lin.constraintRow = random(m, n);
        if (constrainBodyOnly_) lin.constraintRow.rightCols(n - 6).setZero();
        lin.constraintForce = lin.constraintRow.transpose() + 0.1 * random(n, m);
        lin.constraintSelf = zeroSelf_ ? Eigen::MatrixXd::Zero(m, m) : Eigen::MatrixXd(0.2 * random(m, m));
        lin.constraintBias = random(m, 1);
        lin.zdotConstraintGain.resize(0, m);
        return lin;
    }
    Real calcKineticEnergy(const State&, const Eigen::VectorXd&) const override { return 0; }
    Real calcPotentialEnergy(const State&, const internal::ElementContext&,
                             const Eigen::VectorXd&) const override {
        return 0;
    }

private:
    std::vector<MobilizedBody> bodies_;
    MobilizedBody joint_;
    std::vector<int> local_;
    int constraints_;
    bool zeroSelf_, constrainBodyOnly_;
    unsigned seed_;
    internal::ElementInterface interface_;
};

struct Evaluation {
    Vector udot, zdot;
    double residual = 0;
    bool onTree = false;
};

using InstanceSettings = std::function<void(State&)>;  // e.g. locks, applied after Model

/** `state`'s variables realized to Acceleration with the joint solve `method`. */
Evaluation evaluate(test::BeamTestSystem& t, const State& state, JointSolve method,
                    const InstanceSettings& instance) {
    auto& guts = internal::SubsystemAccess::updGuts(t.beams);
    guts.setJointSolve(method);
    State s = t.system.realizeTopology();
    t.system.realizeModel(s);
    if (instance) instance(s);
    s.updQ() = state.getQ();
    s.updU() = state.getU();
    s.updZ() = state.getZ();
    s.setTime(state.getTime());
    t.system.realize(s, Stage::Acceleration);
    return {s.getUDot(), s.getZDot(), t.beams.getCouplingResidual(s), guts.solvedOnTree(s)};
}

/** Each entry of `actual` within 1e-10 of `expected`'s, relative to the larger of 1 and that
entry, plus a round-off floor of 1e-13 of the largest entry; and every entry finite. */
void expectSame(const Vector& actual, const Vector& expected, const char* what) {
    ASSERT_EQ(actual.size(), expected.size()) << what;
    double largest = 0;
    for (int i = 0; i < expected.size(); ++i) largest = std::max(largest, std::abs(expected[i]));
    for (int i = 0; i < expected.size(); ++i) {
        ASSERT_TRUE(std::isfinite(actual[i]) && std::isfinite(expected[i])) << what << " " << i;
        EXPECT_NEAR(actual[i], expected[i],
                    1e-10 * std::max(1.0, std::abs(expected[i])) + 1e-13 * largest)
            << what << " " << i;
    }
}

/** Sets every q, u and z of `t` to small pseudo-random values (a state in the beams' range),
projects the beams' constraints, and compares both solves there. */
void expectBothSolvesAgree(test::BeamTestSystem& t, unsigned seed,
                           const InstanceSettings& instance = {}, bool expectTree = true) {
    State s = t.system.realizeTopology();
    t.system.realizeModel(s);
    if (instance) instance(s);
    const Eigen::VectorXd q = test::randomVector(s.getNQ(), 0.01, seed);
    const Eigen::VectorXd u = test::randomVector(s.getNU(), 0.5, seed + 1);
    const Eigen::VectorXd z = test::randomVector(s.getNZ(), 0.01, seed + 2);
    for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] += q(i);
    for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = u(i);
    for (int i = 0; i < s.getNZ(); ++i) s.updZ()[i] += z(i);
    s.setTime(0.3);
    t.system.realize(s, Stage::Position);
    t.system.projectQ(s, 1e-12);  // unit quaternions of free and ball joints
    t.beams.projectConstraints(s);

    const Evaluation tree = evaluate(t, s, JointSolve::Automatic, instance);
    const Evaluation dense = evaluate(t, s, JointSolve::MobilitySpace, instance);
    EXPECT_EQ(tree.onTree, expectTree);
    EXPECT_FALSE(dense.onTree);
    expectSame(tree.udot, dense.udot, "udot");
    expectSame(tree.zdot, dense.zdot, "zdot");
    double largest = 1;
    for (int i = 0; i < dense.udot.size(); ++i) largest = std::max(largest, std::abs(dense.udot[i]));
    EXPECT_LT(tree.residual, 1e-10 * largest);
    EXPECT_LT(dense.residual, 1e-10 * largest);
    EXPECT_GT(largest, 1e-2);  // something moves
}

ReductionOptions options(BeamVariant variant, int modes, AxialModel axial) {
    ReductionOptions o = ReductionOptions::paper();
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
    EXPECT_FALSE(canPlan({{{ia}, {ub}}}, {12}));     // 1 u + 12 multipliers: beyond 12 x 12
    EXPECT_FALSE(canPlan({{{ia}, {UIndex(99)}}}, {0}));  // a mobility the tree does not have
}

const Body::Rigid& link() {
    static const Body::Rigid body(MassProperties(0.8, Vec3(0.3, 0, 0), Inertia(0.01, 0.08, 0.08)));
    return body;
}

TEST(TreeJointSolve, BeamsClampedToGroundAndOnWeldsAndTwoBeamsOnOneBody) {
    test::BeamTestSystem t;
    Force::Gravity(t.forces, t.matter, -YAxis, 9.81);
    const ReducedBeam inextensible(1.0, test::distinctSection(),
                                   options(BeamVariant::Spatial, 2, AxialModel::Inextensible));
    const ReducedBeam dynamic(0.7, test::distinctSection(),
                              options(BeamVariant::Spatial, 1, AxialModel::Dynamic));
    FlexibleBeam clamped(t.beams, t.matter.updGround(), Transform(), inextensible);
    MobilizedBody::Weld welded(clamped.updTipBody(), Transform(Vec3(0.1, 0, 0)), link(),
                               Transform());
    FlexibleBeam onWeld(t.beams, welded, Transform(), dynamic);
    MobilizedBody::Free hub(t.matter.Ground(), Transform(Vec3(0, 1, 0)), link(), Transform());
    FlexibleBeam first(t.beams, hub, Transform(), inextensible);
    FlexibleBeam second(t.beams, hub, Transform(Rotation(1.0, ZAxis), Vec3(0, 0.1, 0)), dynamic);
    expectBothSolvesAgree(t, 41);
}

TEST(TreeJointSolve, HeldTipsMidChain) {
    // A prescribed tip, a locked one (an Instance-stage setting), and an inextensible beam
    // whose tip is held: at that joint only the beam's multiplier is unknown.
    test::BeamTestSystem t;
    Force::Gravity(t.forces, t.matter, -YAxis, 9.81);
    MobilizedBody::Pin shoulder(t.matter.Ground(), Transform(), link(), Transform());
    const ReducedBeam dynamic(1.0, test::distinctSection(),
                              options(BeamVariant::Spatial, 2, AxialModel::Dynamic));
    const ReducedBeam inextensible(1.0, test::distinctSection(),
                                   options(BeamVariant::Planar, 1, AxialModel::Inextensible));
    FlexibleBeam a(t.beams, shoulder, Transform(), dynamic);
    Motion::Steady(a.updTipBody(), 0.1);
    FlexibleBeam b(t.beams, a.updTipBody(), Transform(), dynamic);
    FlexibleBeam c(t.beams, b.updTipBody(), Transform(), inextensible);
    Motion::Steady(c.updTipBody(), 0);
    MobilizedBody::Pin elbow(c.updTipBody(), Transform(), link(), Transform());
    FlexibleBeam d(t.beams, elbow, Transform(), dynamic);
    MobilizedBody tip = b.updTipBody();
    expectBothSolvesAgree(t, 45, [tip](State& s) { tip.lock(s, Motion::Acceleration); });
}

TEST(TreeJointSolve, SlidersOnOneBodyOnAHeldHubAndOnGround) {
    test::BeamTestSystem t;
    Force::Gravity(t.forces, t.matter, -YAxis, 9.81);
    MobilizedBody::Pin hub(t.matter.Ground(), Transform(), link(), Transform());
    Motion::Sinusoid(hub, Motion::Position, 0.8, 3.0, 0.2);
    MobilizedBody::Ball arm(hub, Transform(Vec3(0.3, 0, 0)), link(), Transform());
    auto& guts = internal::SubsystemAccess::updGuts(t.beams);
    const auto slider = [&](const MobilizedBody& body, const Vec3& r0, const UnitVec3& d) {
        guts.adoptElement(std::make_shared<test::SliderElement>(body, r0, d, 0.5, 35, 0.2, 0.1, -0.2));
    };
    slider(arm, Vec3(0.5, 0.1, -0.2), UnitVec3(1, 1, 0.5));
    slider(arm, Vec3(-0.2, 0.3, 0.1), UnitVec3(0, 1, 0.5));
    slider(hub, Vec3(0.1, 0.3, 0.1), UnitVec3(0, 1, 0.5));
    slider(t.matter.Ground(), Vec3(0.1, 0.3, 0.1), UnitVec3(0, 1, 0.5));
    expectBothSolvesAgree(t, 46);
}

TEST(TreeJointSolve, SyntheticElementsOnPermutedMobilities) {
    for (bool zeroSelf : {false, true}) {
        SCOPED_TRACE(zeroSelf);
        test::BeamTestSystem t;
        Force::Gravity(t.forces, t.matter, -YAxis, 9.81);
        MobilizedBody::Free root(t.matter.Ground(), Transform(), link(), Transform());
        MobilizedBody::Free child(root, Transform(Vec3(0.3, 0.1, 0)), link(),
                                  Transform(Vec3(-0.1, 0, 0.05)));
        MobilizedBody::Ball grandchild(child, Transform(Vec3(0.3, 0, 0)), link(), Transform());
        MobilizedBody::Pin other(root, Transform(Vec3(0, 0.3, 0)), link(), Transform());
        auto& guts = internal::SubsystemAccess::updGuts(t.beams);
        const auto add = [&](std::vector<MobilizedBody> bodies, const MobilizedBody& joint,
                             std::vector<int> local, int constraints, unsigned seed) {
            guts.adoptElement(std::make_shared<SyntheticElement>(std::move(bodies), joint,
                                                                 std::move(local), constraints,
                                                                 zeroSelf, seed));
        };
        add({root}, child, {4, 1, 5}, 2, 7);      // a permuted subset of the child's u
        add({}, grandchild, {2, 0}, 1, 8);        // mobilities only
        add({child}, child, {}, 0, 9);            // two on one body
        add({child}, child, {}, 0, 10);
        add({t.matter.Ground()}, root, {0, 3}, 1, 11);  // on Ground and the root's u
        add({root}, other, {0}, 0, 12);
        expectBothSolvesAgree(t, 47);
    }
}

TEST(TreeJointSolve, ASingularJointSystemIsSolvedInMobilitySpace) {
    // A constraint on the parent's acceleration only, without a self-term: the joint's own
    // system is singular although the whole is not. The tree solve refuses at that state and
    // the subsystem solves in mobility space.
    test::BeamTestSystem t;
    MobilizedBody::Free root(t.matter.Ground(), Transform(), link(), Transform());
    MobilizedBody::Pin child(root, Transform(Vec3(0.3, 0.1, 0)), link(), Transform());
    internal::SubsystemAccess::updGuts(t.beams).adoptElement(std::make_shared<SyntheticElement>(
        std::vector<MobilizedBody>{root}, child, std::vector<int>{0}, 1, true, 7, true));
    expectBothSolvesAgree(t, 48, {}, /*expectTree*/ false);
}

}  // namespace
}  // namespace flexbeam
