// The free-tip reduction (ReductionBasis::FreeTipModes, docs/theory.md §11) against the
// finite-element model it reduces and against Craig-Bampton:
//  - its subspace holds the tip-free beam's lowest bending modes exactly, so its frequencies are
//    the beam's own and its highest one lies at half Craig-Bampton's or below;
//  - it is written in Craig-Bampton's layout (tip rows [I 0], mass-normalized normal
//    coordinates that vanish at the tip, block-diagonal stiffness);
//  - a tip force or moment is represented closely but not exactly (a free tip has no curvature);
//  - impossible requests are refused with the parameter named.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "CraigBampton.h"
#include "FreeTipModes.h"
#include "ModalAnalysis.h"
#include "TestBeams.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

using test::steppedBeam;

ReductionOptions freeTip(int modes, AxialModel axial = AxialModel::Inextensible) {
    ReductionOptions o = ReductionOptions::paper();
    o.normalModes = modes, o.axial = axial, o.basis = ReductionBasis::FreeTipModes;
    return o;
}

/** The tip-free mesh's modes, over all free coordinates, and their families; with
`holdAxis` its axial coordinates are held (the tip-free beam of an inextensible axis). */
struct TipFreeModes {
    model::Modes modes;
    std::vector<ModeFamily> families;
};

TipFreeModes tipFreeModes(const model::FiniteElementMesh& mesh, bool holdAxis = true) {
    const int N = mesh.getNumFreeDofs(), d = mesh.getNumDofsPerNode();
    std::vector<int> kept;
    for (int i = 0; i < N; ++i)
        if (!holdAxis || i % d != 0) kept.push_back(i);
    const int n = int(kept.size());
    Eigen::MatrixXd M(n, n), K(n, n);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            M(a, b) = mesh.getMassMatrix()(kept[a], kept[b]);
            K(a, b) = mesh.getStiffnessMatrix()(kept[a], kept[b]);
        }
    const model::Modes held = model::allModesWithMass(M, K, "test");
    TipFreeModes result;
    result.modes.frequencies = held.frequencies;
    result.modes.shapes = Eigen::MatrixXd::Zero(N, held.shapes.cols());
    for (int a = 0; a < n; ++a) result.modes.shapes.row(kept[a]) = held.shapes.row(a);
    for (int c = 0; c < held.shapes.cols(); ++c)
        result.families.push_back(model::classifyModeFamily(mesh, result.modes.shapes.col(c)));
    return result;
}

/** The reduced frequencies without the axial boundary coordinate (an inextensible axis holds
it at zero). */
Eigen::VectorXd heldAxisFrequencies(const model::BoundaryFirstBasis& basis) {
    const int n = int(basis.mass.rows()) - 1;
    return model::lowestModes(basis.mass.bottomRightCorner(n, n),
                              basis.stiffness.bottomRightCorner(n, n), n, "reduced")
        .frequencies;
}

TEST(FreeTipModes, SubspaceHoldsTheTipFreeBeamsLowestBendingModesExactly) {
    for (BeamVariant variant : {BeamVariant::Planar, BeamVariant::Spatial})
      for (AxialModel axial : {AxialModel::Inextensible, AxialModel::Dynamic}) {
        const model::FiniteElementMesh mesh(steppedBeam(), 12, variant);
        const int k = 2, bendingTip = variant == BeamVariant::Planar ? 2 : 4;
        const model::BoundaryFirstBasis basis = model::reduceFreeTipModes(mesh, freeTip(k, axial));
        const Eigen::MatrixXd& T = basis.transformation;
        const Eigen::MatrixXd& M = mesh.getMassMatrix();
        const TipFreeModes full = tipFreeModes(mesh, axial == AxialModel::Inextensible);
        int bending = 0;
        for (int c = 0; c < full.modes.frequencies.size() && bending < bendingTip + k; ++c) {
            if (full.families[c] != ModeFamily::BendingB2 &&
                full.families[c] != ModeFamily::BendingB3)
                continue;
            ++bending;
            // The mass-orthogonal projection of the mode onto span T leaves nothing out.
            const Eigen::VectorXd x = full.modes.shapes.col(c);
            const Eigen::VectorXd q = basis.mass.ldlt().solve(T.transpose() * M * x);
            const Eigen::VectorXd rest = x - T * q;
            EXPECT_LT(std::sqrt(rest.dot(M * rest)), 1e-9) << "mode " << c;  // x^T M x = 1
        }
        EXPECT_EQ(bending, bendingTip + k);
      }
    // So the planar beam's reduced frequencies are the tip-free beam's lowest ones.
    const model::FiniteElementMesh planar(steppedBeam(), 12, BeamVariant::Planar);
    const Eigen::VectorXd reduced =
        heldAxisFrequencies(model::reduceFreeTipModes(planar, freeTip(2)));
    const Eigen::VectorXd exact = tipFreeModes(planar).modes.frequencies;
    ASSERT_EQ(reduced.size(), 4);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(reduced(i) / exact(i), 1, 1e-9) << "frequency " << i;
}

TEST(FreeTipModes, HasCraigBamptonsLayout) {
    for (AxialModel axial : {AxialModel::Inextensible, AxialModel::Dynamic}) {
        const model::FiniteElementMesh mesh(steppedBeam(), 10, BeamVariant::Spatial);
        const int k = 3;
        const model::BoundaryFirstBasis basis = model::reduceFreeTipModes(mesh, freeTip(k, axial));
        const int nb = basis.numBoundary;
        ASSERT_EQ(nb, 6);
        ASSERT_EQ(basis.mass.rows(), nb + k);
        // The first nb reduced coordinates are the tip node's, the others vanish there (set
        // exactly by the reduction after checking the residual; that the span is still the
        // intended one is the test above).
        const Eigen::MatrixXd tipRows = basis.transformation.bottomRows(nb);
        EXPECT_EQ((tipRows.leftCols(nb) - Eigen::MatrixXd::Identity(nb, nb)).norm(), 0.0);
        EXPECT_EQ(tipRows.rightCols(k).norm(), 0.0);
        EXPECT_LT((basis.mass.bottomRightCorner(k, k) - Eigen::MatrixXd::Identity(k, k)).norm(),
                  1e-10);
        const Eigen::MatrixXd omega2 =
            basis.normalModeFrequencies.array().square().matrix().asDiagonal();
        EXPECT_LT((basis.stiffness.bottomRightCorner(k, k) - omega2).norm(), 1e-8 * omega2.norm());
        // K_bn = 0, each entry against its own diagonal (the axial entries are far larger).
        for (int i = 0; i < nb; ++i)
            for (int j = nb; j < nb + k; ++j)
                EXPECT_LT(std::abs(basis.stiffness(i, j)),
                          1e-9 * std::sqrt(basis.stiffness(i, i) * basis.stiffness(j, j)))
                    << i << ", " << j;
        for (int i = 1; i < k; ++i)
            EXPECT_LE(basis.normalModeFrequencies(i - 1), basis.normalModeFrequencies(i));
        for (ModeFamily f : basis.normalModeFamilies)
            EXPECT_TRUE(f == ModeFamily::BendingB2 || f == ModeFamily::BendingB3);
    }
}

TEST(FreeTipModes, HighestFrequencyIsTheBeamsOwnFarBelowCraigBamptons) {
    // A uniform planar beam with an inextensible axis, as the spin-up's: with k normal modes the
    // free-tip subspace's highest frequency is the beam's (2 + k)-th; Craig-Bampton's, from the
    // same number of coordinates, lies 1.9-2.2 times higher for k = 1-3 (theory §11.1).
    const model::FiniteElementMesh mesh(BeamDefinition::uniform(1.3, test::distinctSection()), 12,
                                        BeamVariant::Planar);
    const Eigen::VectorXd exact = tipFreeModes(mesh).modes.frequencies;
    for (int k : {1, 2, 3}) {
        const Eigen::VectorXd free = heldAxisFrequencies(model::reduceFreeTipModes(mesh, freeTip(k)));
        ReductionOptions cb = freeTip(k);
        cb.basis = ReductionBasis::CraigBampton;
        const Eigen::VectorXd craigBampton = heldAxisFrequencies(model::reduceCraigBampton(mesh, cb));
        ASSERT_EQ(free.size(), 2 + k);
        EXPECT_NEAR(free(1 + k) / exact(1 + k), 1, 1e-9) << "k=" << k;
        EXPECT_GT(craigBampton(1 + k) / free(1 + k), 1.8) << "k=" << k;
    }
}

TEST(FreeTipModes, TipLoadsAreRepresentedCloselyButNotExactly) {
    // Craig-Bampton's tip response is the finite-element one to round-off
    // (CraigBampton.StaticTipResponseIsExact); the free-tip subspace's is a modal truncation. A
    // tip force's deflection is within 0.1 %. A tip moment's rotation is about 10 % short: the
    // moment bends the tip, and a free tip has no curvature, so the curvature there comes only
    // from modes whose contributions to the rotation fall as 1/n^2 (theory §11.3).
    const model::FiniteElementMesh mesh(BeamDefinition::uniform(1.3, test::distinctSection()), 12,
                                        BeamVariant::Planar);
    const model::BoundaryFirstBasis basis = model::reduceFreeTipModes(mesh, freeTip(2));
    const int N = mesh.getNumFreeDofs(), nb = basis.numBoundary;
    for (int j : {1, 2}) {  // a transverse tip force, a tip moment
        Eigen::VectorXd load = Eigen::VectorXd::Zero(N);
        load(N - nb + j) = 1;
        const double exact = mesh.getStiffnessMatrix().ldlt().solve(load)(N - nb + j);
        // Axial coordinate held, as the inextensible axis holds it.
        const int n = int(basis.stiffness.rows()) - 1;
        const Eigen::VectorXd q = basis.stiffness.bottomRightCorner(n, n).ldlt().solve(
            basis.transformation.rightCols(n).transpose() * load);
        const double error = std::abs(q(j - 1) / exact - 1);
        if (j == 1) {
            EXPECT_LT(error, 1e-3);
            EXPECT_GT(error, 1e-6);  // not exact
        } else {
            EXPECT_GT(error, 0.05);
            EXPECT_LT(error, 0.15);
        }
        std::cout << "tip coordinate " << j << ": static response error " << error << "\n";
    }
}

TEST(FreeTipModes, ClearErrors) {
    const auto message = test::reductionError;
    ReductionOptions o = freeTip(2);
    o.modeSelection = ModeSelection::PerFamily;
    o.modesPerFamily = {0, 1, 1, 0};
    EXPECT_NE(message(o).find("modeSelection must be Lowest"), std::string::npos) << message(o);
    o = freeTip(40);
    o.elements = 4;
    EXPECT_NE(message(o).find("normalModes must be in [0, "), std::string::npos) << message(o);
    EXPECT_NE(message(o).find("FreeTipModes"), std::string::npos) << message(o);
    o = freeTip(2);
    o.basis = ReductionBasis(7);
    EXPECT_NE(message(o).find("ReductionOptions.basis"), std::string::npos) << message(o);
    EXPECT_NO_THROW(ReducedBeam(1.0, test::distinctSection(), freeTip(0)));
}

}  // namespace
}  // namespace flexbeam
