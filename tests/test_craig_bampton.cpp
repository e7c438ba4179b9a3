// The Craig-Bampton model against the full finite-element model it reduces: it is a
// Rayleigh-Ritz approximation (frequencies from above, converging as modes are added, exact
// with all interior modes), its static tip response is exact, and its blocks have the
// textbook structure.

#include <gtest/gtest.h>

#include "CraigBampton.h"
#include "ModalAnalysis.h"
#include "ReducedBeamImpl.h"
#include "TestBeams.h"

namespace flexbeam {
namespace {

BeamDefinition steppedBeam() {
    BeamDefinition beam;
    BeamSection tip = test::distinctSection();
    tip.bendingStiffness2 *= 0.4, tip.bendingStiffness3 *= 0.5, tip.massPerLength *= 0.6;
    beam.segments = {{0.7, test::distinctSection()}, {0.6, tip}};
    return beam;
}

TEST(CraigBampton, FrequenciesConvergeFromAboveToTheFullModel) {
    const model::FiniteElementMesh mesh(steppedBeam(), 12, BeamVariant::Spatial);
    const int count = 6;
    const Eigen::VectorXd full =
        model::lowestModes(mesh.getMassMatrix(), mesh.getStiffnessMatrix(), count, "full").frequencies;
    double previousError = 1e300;
    for (int modes : {2, 4, 8, 16}) {
        const model::CraigBamptonBasis cb = model::reduceCraigBampton(mesh, modes);
        const Eigen::VectorXd reduced =
            model::lowestModes(cb.mass, cb.stiffness, count, "cb").frequencies;
        for (int i = 0; i < count; ++i) EXPECT_GE(reduced(i), full(i) * (1 - 1e-12));
        const double error = ((reduced - full).array() / full.array()).abs().maxCoeff();
        EXPECT_LT(error, previousError);
        previousError = error;
    }
    // Few modes already give the lowest frequencies closely: 4 modes (10 coordinates) for the
    // lowest 4 clamped-free frequencies of this stepped beam, within 0.5 %.
    const model::CraigBamptonBasis cb = model::reduceCraigBampton(mesh, 4);
    const Eigen::VectorXd reduced = model::lowestModes(cb.mass, cb.stiffness, 4, "cb").frequencies;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(reduced(i) / full(i), 1, 5e-3) << "mode " << i;
}

TEST(CraigBampton, AllInteriorModesReproduceTheFullModelExactly) {
    const model::FiniteElementMesh mesh(steppedBeam(), 4, BeamVariant::Planar);
    const int interior = mesh.getNumFreeDofs() - 3;
    const model::CraigBamptonBasis cb = model::reduceCraigBampton(mesh, interior);
    const Eigen::VectorXd full =
        model::lowestModes(mesh.getMassMatrix(), mesh.getStiffnessMatrix(), 8, "full").frequencies;
    const Eigen::VectorXd reduced = model::lowestModes(cb.mass, cb.stiffness, 8, "cb").frequencies;
    EXPECT_LT(((reduced - full).array() / full.array()).abs().maxCoeff(), 1e-9);
}

TEST(CraigBampton, StaticTipResponseIsExact) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        const model::FiniteElementMesh mesh(steppedBeam(), 10, variant);
        const model::CraigBamptonBasis cb = model::reduceCraigBampton(mesh, 2);
        const int nb = cb.numBoundary, N = mesh.getNumFreeDofs();
        const Eigen::VectorXd tipLoad = test::randomVector(nb, 10.0, 7);
        Eigen::VectorXd fullLoad = Eigen::VectorXd::Zero(N);
        fullLoad.tail(nb) = tipLoad;  // the tip node is the last block
        const Eigen::VectorXd fullTip = mesh.getStiffnessMatrix().ldlt().solve(fullLoad).tail(nb);
        Eigen::VectorXd reducedLoad = Eigen::VectorXd::Zero(cb.stiffness.rows());
        reducedLoad.head(nb) = tipLoad;
        const Eigen::VectorXd q = cb.stiffness.ldlt().solve(reducedLoad);
        EXPECT_LT((q.head(nb) - fullTip).norm(), 1e-10 * fullTip.norm());
        EXPECT_LT(q.tail(2).norm(), 1e-10 * fullTip.norm());  // modes are not loaded statically
    }
}

TEST(CraigBampton, BlockStructure) {
    const model::FiniteElementMesh mesh(steppedBeam(), 8, BeamVariant::Spatial);
    const int k = 3;
    const model::CraigBamptonBasis cb = model::reduceCraigBampton(mesh, k);
    const int nb = cb.numBoundary;
    // Normal modes are mass-normalized and stiffness-orthogonal to the constraint modes.
    EXPECT_LT((cb.mass.bottomRightCorner(k, k) - Eigen::MatrixXd::Identity(k, k)).norm(), 1e-10);
    const Eigen::MatrixXd omega2 = cb.normalModeFrequencies.array().square().matrix().asDiagonal();
    EXPECT_LT((cb.stiffness.bottomRightCorner(k, k) - omega2).norm(), 1e-8 * omega2.norm());
    EXPECT_LT(cb.stiffness.topRightCorner(nb, k).norm(), 1e-8 * cb.stiffness.norm());
    // Fixed-interface modes vanish at the tip.
    EXPECT_EQ(cb.transformation.bottomRightCorner(nb, k).norm(), 0.0);
}

TEST(CraigBampton, InvariantModalMassEqualsProjectedFiniteElementMass) {
    // Two independent code paths: T^T M_FE T (mesh assembly) and ∫rho S^T S from the field.
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        ReductionOptions o;
        o.elements = 7, o.normalModes = 3, o.variant = variant;
        const ReducedBeam beam(steppedBeam(), o);
        const Eigen::MatrixXd& projected = beam.getImpl().basis.mass;
        EXPECT_LT((beam.getModalMassMatrix() - projected).norm(), 1e-12 * projected.norm());
    }
}

}  // namespace
}  // namespace flexbeam
