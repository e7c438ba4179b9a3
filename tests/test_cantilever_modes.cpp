// The cantilever-mode reduction (ReductionBasis::CantileverModes, docs/theory.md §12) against the
// finite-element model it reduces and against the free-tip reduction:
//  - its coordinates are the tip-free beam's lowest modes themselves (frequencies exact,
//    mass-normalized, no boundary coordinate, no axial content when inextensible);
//  - planar and inextensible, m of them span the free-tip subspace of m - 2 normal modes, so
//    the reduced beam has the same frequencies and static response;
//  - per-family selection, the tip pose from the modes alone, and clear errors.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "CantileverModes.h"
#include "ModalAnalysis.h"
#include "TestBeams.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

using test::steppedBeam;

ReductionOptions cantilever(int modes, BeamVariant variant, AxialModel axial) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 12, o.normalModes = modes, o.variant = variant, o.axial = axial;
    o.basis = ReductionBasis::CantileverModes;
    return o;
}

/** The frequencies of the mesh with its root clamped and its tip free (its axial coordinates
held when `holdAxis`), ascending. */
Eigen::VectorXd tipFreeFrequencies(const model::FiniteElementMesh& mesh, bool holdAxis) {
    std::vector<int> kept;
    for (int i = 0; i < mesh.getNumFreeDofs(); ++i)
        if (!holdAxis || i % mesh.getNumDofsPerNode() != 0) kept.push_back(i);
    return model::allModesWithMass(model::principalSubmatrix(mesh.getMassMatrix(), kept),
                                   model::principalSubmatrix(mesh.getStiffnessMatrix(), kept),
                                   "test")
        .frequencies;
}

TEST(CantileverModes, CoordinatesAreTheTipFreeBeamsLowestModes) {
    for (BeamVariant variant : {BeamVariant::Planar, BeamVariant::Spatial})
        for (AxialModel axial : {AxialModel::Inextensible, AxialModel::Dynamic}) {
            const int k = 5;
            const ReductionOptions o = cantilever(k, variant, axial);
            const model::FiniteElementMesh mesh(steppedBeam(), o.elements, variant);
            const model::BoundaryFirstBasis basis = model::reduceCantileverModes(mesh, o);
            EXPECT_EQ(basis.numBoundary, 0);
            ASSERT_EQ(basis.mass.rows(), k);
            const Eigen::VectorXd exact =
                tipFreeFrequencies(mesh, axial == AxialModel::Inextensible);
            for (int i = 0; i < k; ++i)
                EXPECT_NEAR(basis.normalModeFrequencies(i) / exact(i), 1, 1e-12) << i;
            EXPECT_LT((basis.mass - Eigen::MatrixXd::Identity(k, k)).norm(), 1e-10);
            const Eigen::MatrixXd omega2 =
                basis.normalModeFrequencies.array().square().matrix().asDiagonal();
            EXPECT_LT((basis.stiffness - omega2).norm(), 1e-9 * omega2.norm());
            // The tip moves: no row of the tip node is zero, unlike Craig-Bampton's modes.
            EXPECT_GT(basis.transformation.bottomRows(mesh.getNumDofsPerNode()).norm(), 0.1);
            if (axial == AxialModel::Inextensible) {
                for (ModeFamily f : basis.normalModeFamilies) EXPECT_NE(f, ModeFamily::Axial);
                for (int i = 0; i < mesh.getNumFreeDofs(); i += mesh.getNumDofsPerNode())
                    EXPECT_EQ(basis.transformation.row(i).norm(), 0.0) << "axial row " << i;
            }
        }
}

TEST(CantileverModes, ReducedBeamHasNoBoundaryCoordinatesAndNothingHeld) {
    const ReducedBeam beam(steppedBeam(), cantilever(4, BeamVariant::Spatial,
                                                     AxialModel::Inextensible));
    EXPECT_EQ(beam.getNumBoundaryCoordinates(), 0);
    EXPECT_EQ(beam.getNumCoordinates(), 4);
    EXPECT_EQ(beam.getNumNormalModes(), 4);
    EXPECT_FALSE(beam.holdsAxialBoundaryCoordinate());
    EXPECT_EQ(beam.getNumClampedFrequencies(), 4);
    // Its clamped frequencies are its modes'.
    const Eigen::VectorXd clamped = beam.calcClampedFrequencies(4);
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(clamped(i) / beam.getNormalModeFrequencies()(i), 1, 1e-10) << i;
}

TEST(CantileverModes, TipPoseFollowsFromTheModesAlone) {
    for (BeamVariant variant : {BeamVariant::Planar, BeamVariant::Spatial}) {
        const ReducedBeam beam(steppedBeam(), cantilever(4, variant, AxialModel::Dynamic));
        const Eigen::VectorXd q = (Eigen::VectorXd(4) << 0.02, -0.015, 0.01, 0.004).finished();
        const double L = beam.getLength();
        const SectionPose tip = beam.calcSectionPose(L, q);
        const Eigen::VectorXd pose = beam.calcTipPose(q);
        const Eigen::Vector3d t = tip.position - Eigen::Vector3d(L, 0, 0);
        if (variant == BeamVariant::Planar) {
            ASSERT_EQ(pose.size(), 3);
            EXPECT_NEAR((pose - Eigen::Vector3d(t(0), t(1), tip.rotationVector(2))).norm(), 0,
                        1e-14);
        } else {
            ASSERT_EQ(pose.size(), 6);
            EXPECT_NEAR((pose.head<3>() - t).norm(), 0, 1e-14);
            EXPECT_NEAR((pose.tail<3>() - tip.rotationVector).norm(), 0, 1e-14);
        }
        // Its Jacobian is the exact derivative (the pose is quadratic: central differences are
        // exact up to round-off), and its Hessians exist for every pose component.
        const Eigen::MatrixXd J = beam.calcTipPoseJacobian(q);
        for (int j = 0; j < 4; ++j) {
            Eigen::VectorXd dq = Eigen::VectorXd::Zero(4);
            dq(j) = 1e-4;
            const Eigen::VectorXd difference =
                (beam.calcTipPose(q + dq) - beam.calcTipPose(q - dq)) / 2e-4;
            EXPECT_LT((J.col(j) - difference).norm(), 1e-9) << j;
        }
        EXPECT_EQ(beam.getTipPoseHessian(int(pose.size()) - 1).rows(), 4);
    }
}

TEST(CantileverModes, PlanarInextensibleSpansTheFreeTipSubspace) {
    // The free-tip subspace is the axial tip shape and the 2 + k lowest bending modes
    // (theory §11.2); the inextensible axis holds the axial coordinate at zero, which leaves
    // the bending modes: 2 + k cantilever modes. Same subspace, same reduced beam.
    for (int k : {0, 1, 2}) {
        ReductionOptions freeTip = cantilever(k, BeamVariant::Planar, AxialModel::Inextensible);
        freeTip.basis = ReductionBasis::FreeTipModes;
        const ReducedBeam free(steppedBeam(), freeTip);
        const ReducedBeam modes(steppedBeam(),
                                cantilever(2 + k, BeamVariant::Planar, AxialModel::Inextensible));
        const int n = free.getNumClampedFrequencies();
        ASSERT_EQ(modes.getNumClampedFrequencies(), n);
        const Eigen::VectorXd a = free.calcClampedFrequencies(n), b = modes.calcClampedFrequencies(n);
        for (int i = 0; i < n; ++i) EXPECT_NEAR(a(i) / b(i), 1, 1e-9) << "k=" << k << " " << i;
        // The static tip deflection under a uniform transverse load, K q = Q(0) (the free-tip
        // beam with its axial coordinate held).
        const Eigen::Vector3d load(0, -3.0, 0);
        const Eigen::VectorXd Qf = free.calcUniformLoadForces(
            Eigen::VectorXd::Zero(free.getNumCoordinates()), load).tail(free.getNumCoordinates());
        const int nf = free.getNumCoordinates() - 1;
        Eigen::VectorXd qf = Eigen::VectorXd::Zero(nf + 1);
        qf.tail(nf) = free.getStiffnessMatrix().bottomRightCorner(nf, nf).ldlt().solve(Qf.tail(nf));
        const Eigen::VectorXd Qm =
            modes.calcUniformLoadForces(Eigen::VectorXd::Zero(2 + k), load).tail(2 + k);
        const Eigen::VectorXd qm = modes.getStiffnessMatrix().ldlt().solve(Qm);
        const double tipFree = free.calcSectionPose(free.getLength(), qf).position(1);
        const double tipModes = modes.calcSectionPose(modes.getLength(), qm).position(1);
        EXPECT_NEAR(tipModes / tipFree, 1, 1e-9) << "k=" << k;
    }
}

TEST(CantileverModes, ModesPerFamilyAndBelowFrequency) {
    ReductionOptions o = cantilever(0, BeamVariant::Spatial, AxialModel::Inextensible);
    o.modeSelection = ModeSelection::PerFamily, o.normalModes = ReductionOptions::kAutomatic;
    o.modesPerFamily = {0, 2, 1, 1};  // axial, bending b2, bending b3, torsion
    const ReducedBeam perFamily(steppedBeam(), o);
    ASSERT_EQ(perFamily.getNumCoordinates(), 4);
    int count[4] = {0, 0, 0, 0};
    for (ModeFamily f : perFamily.getNormalModeFamilies()) ++count[int(f)];
    EXPECT_EQ(count[0], 0);
    EXPECT_EQ(count[1], 2);
    EXPECT_EQ(count[2], 1);
    EXPECT_EQ(count[3], 1);

    const ReducedBeam lowest(steppedBeam(), cantilever(6, BeamVariant::Spatial,
                                                       AxialModel::Inextensible));
    o.modeSelection = ModeSelection::BelowFrequency, o.modesPerFamily = {};
    o.frequencyCutoff = 0.5 * (lowest.getNormalModeFrequencies()(2) +
                               lowest.getNormalModeFrequencies()(3));
    const ReducedBeam below(steppedBeam(), o);
    ASSERT_EQ(below.getNumCoordinates(), 3);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(below.getNormalModeFrequencies()(i) / lowest.getNormalModeFrequencies()(i), 1,
                    1e-12);
}

TEST(CantileverModes, ClearErrors) {
    const auto message = test::reductionError;
    ReductionOptions o = cantilever(0, BeamVariant::Planar, AxialModel::Inextensible);
    EXPECT_NE(message(o).find("normalModes must be in [1, "), std::string::npos) << message(o);
    o = cantilever(100, BeamVariant::Planar, AxialModel::Inextensible);
    o.elements = 4;
    EXPECT_NE(message(o).find("normalModes must be in [1, 8]"), std::string::npos) << message(o);
    o.modeSelection = ModeSelection::PerFamily, o.normalModes = ReductionOptions::kAutomatic;
    o.modesPerFamily = {0, 0, 0, 0};
    EXPECT_NE(message(o).find("selects no mode"), std::string::npos) << message(o);
    o.modesPerFamily = {1, 0, 0, 0};
    EXPECT_NE(message(o).find("no axial modes"), std::string::npos) << message(o);

    const ReducedBeam beam(1.0, test::distinctSection(),
                           cantilever(2, BeamVariant::Planar, AxialModel::Inextensible));
    try {
        beam.solveBoundaryCoordinates(Eigen::VectorXd(), Eigen::VectorXd::Zero(2));
        ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("CantileverModes"), std::string::npos) << e.what();
    }
    EXPECT_THROW(beam.solveBoundaryFromMobilizerTipPose(Eigen::VectorXd(), Eigen::VectorXd::Zero(2)),
                 std::invalid_argument);
}

}  // namespace
}  // namespace flexbeam
