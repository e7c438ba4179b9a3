// ReductionOptions (docs/options.md): its defaults resolve to the recommended model for the way
// the beam is attached, every rule of which options combine is checked by validate() and names
// the fields, the resolved options rebuild the same beam, and the spatial default's torsion
// shape gives the exact quasi-static tip twist (Maxwell-Betti) that a torsion mode misses.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <string>

#include "ReducedBeamImpl.h"
#include "SimbodyTestSupport.h"
#include "TestBeams.h"
#include "flexbeam/FlexibleBeamSeries.h"

namespace flexbeam {
namespace {

std::string refusal(const ReductionOptions& o, int beamsInSeries = 1) {
    try {
        o.validate(beamsInSeries);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "no exception";
}

/** validate() refuses `o`, naming every one of `words`. */
void expectRefused(const ReductionOptions& o, std::initializer_list<const char*> words,
                   int beamsInSeries = 1) {
    const std::string text = refusal(o, beamsInSeries);
    for (const char* w : words) EXPECT_NE(text.find(w), std::string::npos) << text;
    // ReducedBeam refuses it with the same message (one place holds the rules).
    if (beamsInSeries == 1) {
        EXPECT_EQ(test::reductionError(o), text);
    }
}

TEST(ReductionOptions, DefaultsResolveToTheRecommendedModel) {
    ReductionOptions planar;
    planar.variant = BeamVariant::Planar;
    const ReductionOptions p = planar.resolved();
    EXPECT_EQ(p.basis, ReductionBasis::CantileverModes);
    EXPECT_EQ(p.tip, TipAttachment::None);
    EXPECT_EQ(p.axial, AxialModel::Inextensible);
    EXPECT_EQ(p.fieldOrder, 3);
    EXPECT_EQ(p.modeSelection, ModeSelection::Lowest);
    EXPECT_EQ(p.normalModes, 2);
    // In a series the field is of second order (the inner beams carry tip bodies).
    EXPECT_EQ(planar.resolved(2).fieldOrder, 2);

    const ReductionOptions s = ReductionOptions().resolved();  // spatial
    EXPECT_EQ(s.basis, ReductionBasis::CantileverModes);
    EXPECT_EQ(s.fieldOrder, 2);
    EXPECT_EQ(s.modeSelection, ModeSelection::Automatic);
    EXPECT_EQ(s.normalModes, 3);

    ReductionOptions tipped;
    tipped.tip = TipAttachment::Body;
    const ReductionOptions t = tipped.resolved();
    EXPECT_EQ(t.basis, ReductionBasis::CraigBampton);
    EXPECT_EQ(t.axial, AxialModel::Inextensible);
    EXPECT_EQ(t.fieldOrder, 2);
    EXPECT_EQ(t.modeSelection, ModeSelection::Lowest);
    EXPECT_EQ(t.normalModes, 2);
    EXPECT_TRUE(tipped.hasTipBody());

    ReductionOptions freeTip;
    freeTip.basis = ReductionBasis::FreeTipModes;
    EXPECT_EQ(freeTip.resolved().normalModes, 0);
    EXPECT_EQ(freeTip.resolved().tip, TipAttachment::Body);

    const ReductionOptions paper = ReductionOptions::paper(BeamVariant::Planar, 3);
    EXPECT_EQ(paper.basis, ReductionBasis::CraigBampton);
    EXPECT_EQ(paper.axial, AxialModel::Dynamic);
    EXPECT_EQ(paper.fieldOrder, 2);
    EXPECT_EQ(paper.modeSelection, ModeSelection::Lowest);
    EXPECT_EQ(paper.normalModes, 3);
    EXPECT_EQ(describe(planar),
              "cantilever modes, planar, inextensible axis, field order 3, 2 lowest modes");
    EXPECT_EQ(describe(ReductionOptions()),
              "cantilever modes, spatial, inextensible axis, field order 2, 3 lowest bending "
              "modes and the tip torque's twist shape");
}

TEST(ReductionOptions, ReducedBeamRecordsTheResolvedOptionsAndTheyRebuildIt) {
    for (BeamVariant variant : {BeamVariant::Planar, BeamVariant::Spatial})
        for (TipAttachment tip : {TipAttachment::None, TipAttachment::Body}) {
            ReductionOptions o;
            o.variant = variant, o.tip = tip;
            const ReducedBeam beam(test::steppedBeam(), o);
            const ReductionOptions& used = beam.getOptions();
            EXPECT_NE(used.basis, ReductionBasis::Automatic);
            EXPECT_NE(used.fieldOrder, ReductionOptions::kAutomatic);
            const ReducedBeam again(test::steppedBeam(), used);
            EXPECT_EQ(again.getNumCoordinates(), beam.getNumCoordinates());
            EXPECT_EQ((again.getStiffnessMatrix() - beam.getStiffnessMatrix()).norm(), 0);
            EXPECT_EQ((again.getModalMassMatrix() - beam.getModalMassMatrix()).norm(), 0);
        }
    ReductionOptions spatial;
    const ReducedBeam blade(test::steppedBeam(), spatial);
    ASSERT_EQ(blade.getNumCoordinates(), 4);  // 3 bending modes and the torsion shape
    int bending = 0;
    for (ModeFamily f : blade.getNormalModeFamilies())
        bending += f == ModeFamily::BendingB2 || f == ModeFamily::BendingB3;
    EXPECT_EQ(bending, 3);
    EXPECT_EQ(blade.getNormalModeFamilies().back(), ModeFamily::Torsion);
    // Without polar inertia the twist carries no mass: no torsion shape.
    const ReducedBeam massless(1.0, test::distinctSection(false), spatial);
    EXPECT_EQ(massless.getNumCoordinates(), 3);
}

/** The static tip twist under a distributed torque f (on the mesh's twist coordinates): the
reduced model's K_r^-1 T^T f, read at the tip, against the mesh's own K^-1 f. */
double reducedTipTwist(const ReducedBeam& beam, const Eigen::VectorXd& torque) {
    const auto& impl = beam.getImpl();
    const Eigen::MatrixXd& T = impl.basis.transformation;
    const Eigen::VectorXd q = beam.getStiffnessMatrix().ldlt().solve(T.transpose() * torque);
    const int N = impl.mesh.getNumFreeDofs(), d = impl.mesh.getNumDofsPerNode();
    return (T * q)(N - d + 3);
}

TEST(ReductionOptions, SpatialDefaultHasTheExactQuasiStaticTipTwist) {
    // A tapered, pretwisted blade with its mass centroid off the axis, under a torque
    // concentrated towards the tip (growing as the cube of the distance from the root).
    BeamSection root = test::distinctSection(), tip = root;
    tip.torsionalStiffness *= 0.4, tip.massPerLength *= 0.5, tip.twist = 0.3;
    tip.centroidOffset2 = 0.01;
    BeamDefinition blade;
    blade.segments = {{1.2, root, tip}};
    ReductionOptions defaults;
    defaults.elements = 12;
    const ReducedBeam recommended(blade, defaults);
    ReductionOptions withMode = defaults;
    withMode.modeSelection = ModeSelection::PerFamily;
    withMode.normalModes = ReductionOptions::kAutomatic;
    withMode.modesPerFamily = {0, 1, 2, 1};
    const ReducedBeam torsionMode(blade, withMode);

    const auto& mesh = recommended.getImpl().mesh;
    const int N = mesh.getNumFreeDofs(), d = mesh.getNumDofsPerNode();
    Eigen::VectorXd torque = Eigen::VectorXd::Zero(N);
    for (int node = 0; node < N / d; ++node) torque(node * d + 3) = std::pow(node + 1.0, 3);
    const double exact = mesh.getStiffnessMatrix().ldlt().solve(torque)(N - d + 3);
    EXPECT_NEAR(reducedTipTwist(recommended, torque) / exact, 1, 1e-12);
    // The first torsion mode instead of the shape misses it by more than a per cent.
    EXPECT_GT(std::abs(reducedTipTwist(torsionMode, torque) / exact - 1), 0.01);
}

TEST(ReductionOptions, EveryRuleNamesItsFields) {
    ReductionOptions o;
    o.modesPerFamily = {0, 1, 1, 0};
    expectRefused(o, {"modesPerFamily", "PerFamily"});
    o = ReductionOptions(), o.frequencyCutoff = 10;
    expectRefused(o, {"frequencyCutoff", "BelowFrequency"});
    o = ReductionOptions(), o.modeSelection = ModeSelection::PerFamily;
    o.modesPerFamily = {0, 1, 1, 0}, o.normalModes = 3;
    expectRefused(o, {"normalModes", "PerFamily", "kAutomatic"});
    o.normalModes = 2;  // the counts' sum: consistent
    EXPECT_EQ(refusal(o), "no exception");
    o.modesPerFamily = {1, 1, 1, 0}, o.normalModes = ReductionOptions::kAutomatic;
    expectRefused(o, {"Axial", "Inextensible"});
    o = ReductionOptions(), o.variant = BeamVariant::Planar;
    o.modeSelection = ModeSelection::PerFamily, o.modesPerFamily = {0, 2, 0, 1};
    expectRefused(o, {"Torsion", "Planar"});
    o.modesPerFamily = {0, 0, 0, 0};
    expectRefused(o, {"modesPerFamily", "CantileverModes"});
    o = ReductionOptions(), o.basis = ReductionBasis::FreeTipModes;
    o.modeSelection = ModeSelection::BelowFrequency, o.frequencyCutoff = 100;
    expectRefused(o, {"FreeTipModes", "BelowFrequency"});
    o = ReductionOptions(), o.modeSelection = ModeSelection::BelowFrequency;
    expectRefused(o, {"frequencyCutoff", "> 0"});
    o.frequencyCutoff = 100, o.normalModes = 4;
    expectRefused(o, {"normalModes", "BelowFrequency"});
    o = ReductionOptions(), o.tip = TipAttachment::Body, o.basis = ReductionBasis::CantileverModes;
    expectRefused(o, {"tip", "CantileverModes"});
    o = ReductionOptions(), o.fieldOrder = 0;
    expectRefused(o, {"fieldOrder", "[1, 5]"});
    o.fieldOrder = 6;
    expectRefused(o, {"fieldOrder", "[1, 5]"});
    o = ReductionOptions(), o.variant = BeamVariant::Planar, o.fieldOrder = 3;
    EXPECT_EQ(refusal(o), "no exception");
    expectRefused(o, {"fieldOrder", "single beam"}, 2);
    o.tip = TipAttachment::Body, o.basis = ReductionBasis::Automatic;
    expectRefused(o, {"fieldOrder", "CantileverModes"});
    o = ReductionOptions(), o.normalModes = -2;
    expectRefused(o, {"normalModes", ">= 0"});
    o.modeSelection = ModeSelection::Lowest, o.normalModes = 0;  // a count: the mesh's range
    EXPECT_NE(test::reductionError(o).find("normalModes must be in [1, "), std::string::npos);
    o = ReductionOptions(), o.elements = 0;
    expectRefused(o, {"elements"});
    o = ReductionOptions(), o.basis = ReductionBasis(17);
    expectRefused(o, {"basis"});
}

/** A 1 kg hub on a pin from Ground, for beams clamped to it. */
SimTK::MobilizedBody::Pin addHub(test::BeamTestSystem& s) {
    return SimTK::MobilizedBody::Pin(
        s.matter.Ground(), SimTK::Transform(),
        SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
        SimTK::Transform());
}

TEST(ReductionOptions, ATipBodyIsOneFieldAway) {
    test::BeamTestSystem s;
    SimTK::MobilizedBody::Pin hub = addHub(s);
    const FlexibleBeam free(s.beams, hub, SimTK::Transform(),
                            ReducedBeam(1.0, test::softSection(1), ReductionOptions()));
    EXPECT_FALSE(free.hasTipBody());
    try {
        free.getTipBody();
        ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("TipAttachment::Body"), std::string::npos) << e.what();
    }
    ReductionOptions tipped;
    tipped.tip = TipAttachment::Body;
    const FlexibleBeam carrying(s.beams, hub, SimTK::Transform(),
                                ReducedBeam(1.0, test::softSection(1), tipped));
    EXPECT_TRUE(carrying.hasTipBody());
    EXPECT_EQ(carrying.getModel().getOptions().basis, ReductionBasis::CraigBampton);
}

TEST(ReductionOptions, DefaultSeriesEndsInCantileverModes) {
    test::BeamTestSystem s;
    SimTK::MobilizedBody::Pin hub = addHub(s);
    ReductionOptions planar;
    planar.variant = BeamVariant::Planar;
    const FlexibleBeamSeries series(s.beams, hub, SimTK::Transform(),
                                    BeamDefinition::uniform(1.0, test::softSection(1)), 3, planar);
    for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(series.getBeam(i).getModel().getOptions().basis, ReductionBasis::CraigBampton);
        EXPECT_EQ(series.getBeam(i).getModel().getNumNormalModes(), 2);
    }
    EXPECT_EQ(series.getBeam(2).getModel().getOptions().basis, ReductionBasis::CantileverModes);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(series.getBeam(i).getModel().getOptions().fieldOrder, 2);
    planar.fieldOrder = 3;
    EXPECT_THROW(FlexibleBeamSeries(s.beams, hub, SimTK::Transform(),
                                    BeamDefinition::uniform(1.0, test::softSection(1)), 2, planar),
                 std::invalid_argument);
}

/** The spatial default (the torsion shape beside the bending modes, mass-coupled to them by the
section's offsets) is Lagrange's equations of its field like every other basis: energy kept. */
TEST(ReductionOptions, SpatialDefaultPendulumConservesEnergy) {
    BeamSection s = test::softSection(1);
    s.centroidOffset2 = 0.02, s.centroidOffset3 = -0.01;
    ReductionOptions defaults;
    defaults.elements = 6;
    test::FlexiblePendulum p(s, defaults);
    ASSERT_FALSE(p.beam->hasTipBody());
    test::expectPendulumConservesEnergy(p);
}

/** Torsion modes asked of sections without polar rotary inertia: the cause (no mass in the
twist) is named, not the mesh size; a planar beam's torsion and b3 modes are refused by the
options themselves. */
TEST(ReductionOptions, TorsionModesWithoutPolarInertiaNameTheCause) {
    ReductionOptions o = ReductionOptions::paper();
    o.modeSelection = ModeSelection::PerFamily, o.normalModes = ReductionOptions::kAutomatic;
    o.modesPerFamily = {0, 1, 1, 1};
    EXPECT_EQ(test::reductionError(o), "no exception");  // distinctSection has rotary inertia
    try {
        ReducedBeam(1.0, test::distinctSection(false), o);
        ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("polar rotary inertia"), std::string::npos) << what;
        EXPECT_EQ(what.find("Use more elements"), std::string::npos) << what;
    }
    o.variant = BeamVariant::Planar, o.modesPerFamily = {0, 1, 0, 1};
    EXPECT_NE(test::reductionError(o).find("planar beam"), std::string::npos)
        << test::reductionError(o);
}

}  // namespace
}  // namespace flexbeam
