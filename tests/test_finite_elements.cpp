// Clamped-free frequencies of the finite-element mesh (before reduction) against the analytic
// Euler-Bernoulli, axial-bar and torsion-shaft solutions, and their convergence under
// refinement. The linear field's four generalized deformations are uncoupled, so each is
// checked on its own block of coordinates (and the coupling blocks are checked to vanish).

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "FiniteElementMesh.h"
#include "ModalAnalysis.h"
#include "TestBeams.h"

namespace flexbeam {
namespace {

const double kPi = 3.14159265358979323846;
const double kLength = 1.3;
const double kBetaL[] = {1.875104068711961, 4.694091132974175, 7.854757438237613};

// Nodal layout of the spatial mesh: (u, v, w, phi, theta2, theta3).
std::vector<int> dofsOfField(const model::FiniteElementMesh& mesh, std::vector<int> local) {
    std::vector<int> dofs;
    for (int node = 0; node < mesh.getNumElements(); ++node)
        for (int l : local) dofs.push_back(node * mesh.getNumDofsPerNode() + l);
    return dofs;
}

Eigen::MatrixXd block(const Eigen::MatrixXd& A, const std::vector<int>& rows,
                      const std::vector<int>& cols) {
    Eigen::MatrixXd B(rows.size(), cols.size());
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = 0; j < cols.size(); ++j) B(i, j) = A(rows[i], cols[j]);
    return B;
}

Eigen::VectorXd fieldFrequencies(const model::FiniteElementMesh& mesh, std::vector<int> local,
                                 int count) {
    const std::vector<int> d = dofsOfField(mesh, local);
    return model::lowestModes(block(mesh.getMassMatrix(), d, d),
                              block(mesh.getStiffnessMatrix(), d, d), count, "test")
        .frequencies;
}

const std::vector<int> kAxial = {0}, kLagBending = {1, 5}, kFlapBending = {2, 4}, kTwist = {3};

TEST(FiniteElements, FieldsAreUncoupledInTheLinearModel) {
    const model::FiniteElementMesh mesh(
        BeamDefinition::uniform(kLength, test::distinctSection()), 10, BeamVariant::Spatial);
    const std::vector<std::vector<int>> fields = {kAxial, kLagBending, kFlapBending, kTwist};
    for (std::size_t a = 0; a < fields.size(); ++a)
        for (std::size_t b = 0; b < fields.size(); ++b) {
            if (a == b) continue;
            const auto da = dofsOfField(mesh, fields[a]), db = dofsOfField(mesh, fields[b]);
            EXPECT_EQ(block(mesh.getMassMatrix(), da, db).norm(), 0.0);
            EXPECT_EQ(block(mesh.getStiffnessMatrix(), da, db).norm(), 0.0);
        }
}

TEST(FiniteElements, BendingFrequenciesInBothPlanes) {
    // Euler-Bernoulli: no rotary inertia.
    const BeamSection s = test::distinctSection(false);
    const model::FiniteElementMesh mesh(BeamDefinition::uniform(kLength, s), 100,
                                        BeamVariant::Spatial);
    const Eigen::VectorXd lag = fieldFrequencies(mesh, kLagBending, 3);
    const Eigen::VectorXd flap = fieldFrequencies(mesh, kFlapBending, 3);
    for (int i = 0; i < 3; ++i) {
        const double scale = kBetaL[i] * kBetaL[i] / (kLength * kLength);
        EXPECT_NEAR(lag(i) / (scale * std::sqrt(s.bendingStiffness3 / s.massPerLength)), 1, 1e-3);
        EXPECT_NEAR(flap(i) / (scale * std::sqrt(s.bendingStiffness2 / s.massPerLength)), 1, 1e-3);
    }
}

TEST(FiniteElements, AxialAndTorsionFrequencies) {
    const BeamSection s = test::distinctSection(true);
    const model::FiniteElementMesh mesh(BeamDefinition::uniform(kLength, s), 100,
                                        BeamVariant::Spatial);
    const Eigen::VectorXd axial = fieldFrequencies(mesh, kAxial, 3);
    const Eigen::VectorXd twist = fieldFrequencies(mesh, kTwist, 3);
    for (int n = 1; n <= 3; ++n) {
        const double k = (2 * n - 1) * kPi / (2 * kLength);
        EXPECT_NEAR(axial(n - 1) / (k * std::sqrt(s.axialStiffness / s.massPerLength)), 1, 1e-3);
        EXPECT_NEAR(twist(n - 1) /
                        (k * std::sqrt(s.torsionalStiffness / s.getPolarRotaryInertia())),
                    1, 1e-3);
    }
}

TEST(FiniteElements, PlanarMeshMatchesSpatialInPlaneBlock) {
    const BeamSection s = test::distinctSection(false);
    const model::FiniteElementMesh planar(BeamDefinition::uniform(kLength, s), 40,
                                          BeamVariant::Planar);
    const model::FiniteElementMesh spatial(BeamDefinition::uniform(kLength, s), 40,
                                           BeamVariant::Spatial);
    const Eigen::VectorXd a = fieldFrequencies(planar, {1, 2}, 3);
    const Eigen::VectorXd b = fieldFrequencies(spatial, kLagBending, 3);
    EXPECT_LT((a - b).norm(), 1e-9 * b.norm());
}

TEST(FiniteElements, ConvergenceUnderRefinement) {
    // Linear axial elements with consistent mass: error ~ h^2 (ratio 4 per halving);
    // Hermite bending: error ~ h^4 (ratio 16). Both from above (Rayleigh-Ritz).
    const BeamSection s = test::distinctSection(false);
    const double axialExact = 5 * kPi / (2 * kLength) * std::sqrt(s.axialStiffness / s.massPerLength);
    const double bendExact = kBetaL[2] * kBetaL[2] / (kLength * kLength) *
                             std::sqrt(s.bendingStiffness3 / s.massPerLength);
    double previousAxial = 0, previousBend = 0;
    for (int elements : {8, 16, 32}) {
        const model::FiniteElementMesh mesh(BeamDefinition::uniform(kLength, s), elements,
                                            BeamVariant::Spatial);
        const double axialError = fieldFrequencies(mesh, kAxial, 3)(2) / axialExact - 1;
        const double bendError = fieldFrequencies(mesh, kLagBending, 3)(2) / bendExact - 1;
        EXPECT_GT(axialError, 0);
        EXPECT_GT(bendError, 0);
        if (previousAxial > 0) {
            EXPECT_NEAR(previousAxial / axialError, 4, 0.3);
            EXPECT_NEAR(previousBend / bendError, 16, 2.0);
        }
        previousAxial = axialError, previousBend = bendError;
    }
}

TEST(FiniteElements, SegmentsAreMeshedProportionally) {
    BeamDefinition beam;
    beam.segments = {{0.3, test::distinctSection()}, {1.0, test::distinctSection(false)}};
    const model::FiniteElementMesh mesh(beam, 13, BeamVariant::Spatial);
    ASSERT_EQ(mesh.getNumElements(), 13);
    EXPECT_DOUBLE_EQ(mesh.getLength(), 1.3);
    int first = 0;
    for (int e = 0; e < 13; ++e)
        if (mesh.getElementStart(e) < 0.3 - 1e-12) ++first;
    EXPECT_EQ(first, 3);
    const auto middleOf = [&](int e) { return mesh.getElementStart(e) + 0.5 * mesh.getElementLength(e); };
    EXPECT_EQ(mesh.sectionAt(middleOf(2)).rotaryInertia2, test::distinctSection().rotaryInertia2);
    EXPECT_EQ(mesh.sectionAt(middleOf(3)).rotaryInertia2, 0.0);
}

}  // namespace
}  // namespace flexbeam
