// The Craig-Bampton model against the full finite-element model it reduces: it is a
// Rayleigh-Ritz approximation (frequencies from above, converging as modes are added, exact
// with all interior modes), its static tip response is exact, and its blocks have the
// textbook structure. Mode selection: a mode's family is where its kinetic energy lies; on a
// flat blade the lowest modes are all bending along the thickness, so keeping the lowest leaves
// torsion to the tip's boundary twist (about 10 % high), while one torsion mode per beam
// brings the first torsion frequency within 1 % of the exact clamped-free value.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "CraigBampton.h"
#include "ModalAnalysis.h"
#include "ReducedBeamImpl.h"
#include "TestBeams.h"

namespace flexbeam {
namespace {

using test::steppedBeam;

TEST(CraigBampton, FrequenciesConvergeFromAboveToTheFullModel) {
    const model::FiniteElementMesh mesh(steppedBeam(), 12, BeamVariant::Spatial);
    const int count = 6;
    const Eigen::VectorXd full =
        model::lowestModes(mesh.getMassMatrix(), mesh.getStiffnessMatrix(), count, "full").frequencies;
    double previousError = 1e300;
    for (int modes : {2, 4, 8, 16}) {
        const model::BoundaryFirstBasis cb = model::reduceCraigBampton(mesh, modes);
        const Eigen::VectorXd reduced =
            model::lowestModes(cb.mass, cb.stiffness, count, "cb").frequencies;
        for (int i = 0; i < count; ++i) EXPECT_GE(reduced(i), full(i) * (1 - 1e-12));
        const double error = ((reduced - full).array() / full.array()).abs().maxCoeff();
        EXPECT_LT(error, previousError);
        previousError = error;
    }
    // Few modes already give the lowest frequencies closely: 4 modes (10 coordinates) for the
    // lowest 4 clamped-free frequencies of this stepped beam, within 0.5 %.
    const model::BoundaryFirstBasis cb = model::reduceCraigBampton(mesh, 4);
    const Eigen::VectorXd reduced = model::lowestModes(cb.mass, cb.stiffness, 4, "cb").frequencies;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(reduced(i) / full(i), 1, 5e-3) << "mode " << i;
}

TEST(CraigBampton, AllInteriorModesReproduceTheFullModelExactly) {
    const model::FiniteElementMesh mesh(steppedBeam(), 4, BeamVariant::Planar);
    const int interior = mesh.getNumFreeDofs() - 3;
    const model::BoundaryFirstBasis cb = model::reduceCraigBampton(mesh, interior);
    const Eigen::VectorXd full =
        model::lowestModes(mesh.getMassMatrix(), mesh.getStiffnessMatrix(), 8, "full").frequencies;
    const Eigen::VectorXd reduced = model::lowestModes(cb.mass, cb.stiffness, 8, "cb").frequencies;
    EXPECT_LT(((reduced - full).array() / full.array()).abs().maxCoeff(), 1e-9);
}

TEST(CraigBampton, StaticTipResponseIsExact) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        const model::FiniteElementMesh mesh(steppedBeam(), 10, variant);
        const model::BoundaryFirstBasis cb = model::reduceCraigBampton(mesh, 2);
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
    const model::BoundaryFirstBasis cb = model::reduceCraigBampton(mesh, k);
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
        ReductionOptions o = ReductionOptions::paper();
        o.elements = 7, o.normalModes = 3, o.variant = variant;
        const ReducedBeam beam(steppedBeam(), o);
        const Eigen::MatrixXd& projected = beam.getImpl().basis.mass;
        EXPECT_LT((beam.getModalMassMatrix() - projected).norm(), 1e-12 * projected.norm());
    }
}

// A 1 m aluminium blade, chord 50 mm along b2, thickness 5 mm along b3.
BeamSection flatBlade() { return BeamSection::rectangle(7.0e10, 2.6e10, 2700, 0.05, 0.005); }

ReductionOptions bladeOptions(ModeSelection selection) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 16, o.variant = BeamVariant::Spatial, o.modeSelection = selection;
    if (selection != ModeSelection::Lowest) o.normalModes = ReductionOptions::kAutomatic;  // unread
    return o;
}

/** The reduced model's lowest clamped-free frequency whose mode shape is of `family`. */
double lowestOfFamily(const ReducedBeam& beam, ModeFamily family) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(beam.getStiffnessMatrix(),
                                                                    beam.getModalMassMatrix());
    for (int i = 0; i < modes.eigenvalues().size(); ++i) {
        const Eigen::VectorXd x = beam.getImpl().basis.transformation * modes.eigenvectors().col(i);
        if (model::classifyModeFamily(beam.getImpl().mesh, x) == family)
            return std::sqrt(modes.eigenvalues()(i));
    }
    return NAN;
}

// An inextensible beam's clamped frequencies hold its axial boundary coordinate. A straight planar
// beam's axial and bending motions decouple at rest, so they are the extensible beam's without
// its axial vibration, which (no axial normal mode kept) is the linear axial shape's: Rayleigh's
// quotient of u = t1 x / L, omega^2 = (EA / L) / (m L / 3). Fails if the axial coordinate is not
// removed, or another is.
TEST(ReducedBeam, InextensibleClampedFrequenciesHoldTheAxialCoordinate) {
    const BeamSection section = test::distinctSection(false);
    const double length = 1.3;
    ReductionOptions options = ReductionOptions::paper();
    options.variant = BeamVariant::Planar;
    options.elements = 8;
    options.normalModes = 2;
    const ReducedBeam dynamic(length, section, options);
    options.axial = AxialModel::Inextensible;
    const ReducedBeam inextensible(length, section, options);
    const int n = dynamic.getNumCoordinates();
    ASSERT_EQ(dynamic.getNumClampedFrequencies(), n);
    ASSERT_EQ(inextensible.getNumClampedFrequencies(), n - 1);
    const Eigen::VectorXd all = dynamic.calcClampedFrequencies(n);
    const Eigen::VectorXd held = inextensible.calcClampedFrequencies(n - 1);
    std::vector<bool> matched(n, false);
    for (int i = 0; i < n - 1; ++i) {
        int best = 0;
        for (int j = 1; j < n; ++j)
            if (std::abs(all(j) - held(i)) < std::abs(all(best) - held(i))) best = j;
        EXPECT_NEAR(all(best) / held(i), 1, 1e-9) << "frequency " << i;
        matched[best] = true;
    }
    const double axial =
        std::sqrt(3 * section.axialStiffness / (section.massPerLength * length * length));
    for (int j = 0; j < n; ++j)
        if (!matched[j]) {
            EXPECT_NEAR(all(j) / axial, 1, 1e-9) << "the one left out";
        }
    EXPECT_THROW(inextensible.calcClampedFrequencies(n), std::invalid_argument);
}

TEST(ModeSelection, FlatBladeTorsionWithinOnePercentWithATorsionMode) {
    const BeamSection s = flatBlade();
    const double exact =  // first clamped-free torsion frequency of a uniform shaft
        M_PI / 2 * std::sqrt(s.torsionalStiffness / (s.rotaryInertia2 + s.rotaryInertia3));

    ReductionOptions lowest = bladeOptions(ModeSelection::Lowest);
    lowest.normalModes = 4;
    const ReducedBeam byFrequency(1.0, s, lowest);
    for (ModeFamily f : byFrequency.getNormalModeFamilies()) EXPECT_EQ(f, ModeFamily::BendingB3);
    // Torsion from the boundary twist alone: the Rayleigh quotient of a linear twist, sqrt(3)
    // against pi/2, 10 % high.
    EXPECT_NEAR(lowestOfFamily(byFrequency, ModeFamily::Torsion) / exact, std::sqrt(3) / (M_PI / 2),
                0.01);

    ReductionOptions perFamily = bladeOptions(ModeSelection::PerFamily);
    perFamily.modesPerFamily = {0, 1, 2, 1};  // lag, 2 flap, torsion
    const ReducedBeam byFamily(1.0, s, perFamily);
    ASSERT_EQ(byFamily.getNumNormalModes(), 4);
    int torsion = 0;
    for (ModeFamily f : byFamily.getNormalModeFamilies()) torsion += f == ModeFamily::Torsion;
    EXPECT_EQ(torsion, 1);
    EXPECT_NEAR(lowestOfFamily(byFamily, ModeFamily::Torsion) / exact, 1, 0.01);
    std::cout << "[flat blade] first torsion frequency / exact (" << exact
              << " rad/s): lowest 4 modes " << lowestOfFamily(byFrequency, ModeFamily::Torsion) / exact
              << ", per family (1 lag, 2 flap, 1 torsion) "
              << lowestOfFamily(byFamily, ModeFamily::Torsion) / exact << "\n";
    // Frequencies ascend in the kept order.
    const Eigen::VectorXd& w = byFamily.getNormalModeFrequencies();
    for (int i = 1; i < w.size(); ++i) EXPECT_GT(w(i), w(i - 1));
}

TEST(ModeSelection, BelowFrequencyKeepsExactlyTheModesUnderTheCutoff) {
    ReductionOptions all = bladeOptions(ModeSelection::Lowest);
    all.normalModes = 12;
    const Eigen::VectorXd reference = ReducedBeam(1.0, flatBlade(), all).getNormalModeFrequencies();
    const double cutoff = 0.5 * (reference(4) + reference(5));
    ReductionOptions below = bladeOptions(ModeSelection::BelowFrequency);
    below.frequencyCutoff = cutoff;
    const ReducedBeam beam(1.0, flatBlade(), below);
    ASSERT_EQ(beam.getNumNormalModes(), 5);
    for (int i = 0; i < 5; ++i)
        EXPECT_NEAR(beam.getNormalModeFrequencies()(i), reference(i), 1e-9 * reference(i));
}

TEST(ModeSelection, ClearErrors) {
    const auto message = [](const ReductionOptions& o) {
        try {
            ReducedBeam(1.0, flatBlade(), o);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    ReductionOptions o = bladeOptions(ModeSelection::PerFamily);
    o.modesPerFamily = {0, -1, 0, 0};
    EXPECT_NE(message(o).find("modesPerFamily"), std::string::npos) << message(o);
    o.modesPerFamily = {0, 0, 0, 40};
    EXPECT_NE(message(o).find("Torsion"), std::string::npos) << message(o);
    o.modesPerFamily = {1, 0, 0, 0};
    o.axial = AxialModel::Inextensible;
    EXPECT_NE(message(o).find("no axial modes"), std::string::npos) << message(o);
    ReductionOptions c = bladeOptions(ModeSelection::BelowFrequency);
    EXPECT_NE(message(c).find("frequencyCutoff"), std::string::npos) << message(c);
}

}  // namespace
}  // namespace flexbeam
