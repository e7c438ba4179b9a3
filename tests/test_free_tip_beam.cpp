// The free-tip reduction (ReductionBasis::FreeTipModes, docs/theory.md §11) in the Simbody
// element: only the subspace changes, so the element's equations are Lagrange's as before and
// an undamped beam conserves its energy (spatial and planar, inextensible and dynamic axis);
// beams in series use it on the last beam only, the others carrying the next beam on their tips.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <functional>
#include <string>

#include "SimbodyTestSupport.h"
#include "flexbeam/FlexibleBeamSeries.h"

namespace flexbeam {
namespace {

using namespace SimTK;

ReductionOptions freeTip(BeamVariant variant, AxialModel axial) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 6, o.normalModes = 2, o.variant = variant, o.axial = axial;
    o.basis = ReductionBasis::FreeTipModes;
    return o;
}

TEST(FreeTipBeam, UndampedPendulumConservesEnergy) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar})
        for (AxialModel axial : {AxialModel::Inextensible, AxialModel::Dynamic}) {
            test::FlexiblePendulum p(test::softSection(1), freeTip(variant, axial));
            test::expectPendulumConservesEnergy(p);
        }
}

TEST(FreeTipBeam, SeriesUsesItOnTheLastBeamOnly) {
    test::BeamTestSystem t;
    MobilizedBody::Pin hub(t.matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(1, Vec3(0), Inertia(1))), Transform());
    const FlexibleBeamSeries series(
        t.beams, hub, Transform(), BeamDefinition::uniform(1.0, test::softSection(1)), 3,
        freeTip(BeamVariant::Planar, AxialModel::Inextensible));
    ASSERT_EQ(series.size(), 3);
    EXPECT_EQ(series.getBeam(0).getModel().getOptions().basis, ReductionBasis::CraigBampton);
    EXPECT_EQ(series.getBeam(1).getModel().getOptions().basis, ReductionBasis::CraigBampton);
    EXPECT_EQ(series.getBeam(2).getModel().getOptions().basis, ReductionBasis::FreeTipModes);
}

/** The stderr output of realizing the topology of a planar beam on a pinned hub, after
`attach` has added something (or nothing) to its tip; realized twice, since a warning is said
once per beam. */
std::string topologyWarnings(ReductionBasis basis,
                             const std::function<void(test::BeamTestSystem&, FlexibleBeam&)>& attach) {
    test::BeamTestSystem t;
    MobilizedBody::Pin hub(t.matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(1, Vec3(0), Inertia(1))), Transform());
    ReductionOptions o = freeTip(BeamVariant::Planar, AxialModel::Inextensible);
    o.basis = basis;
    FlexibleBeam beam(t.beams, hub, Transform(), ReducedBeam(1.0, test::softSection(1), o));
    attach(t, beam);
    testing::internal::CaptureStderr();
    t.system.realizeTopology();
    t.system.realizeTopology();
    return testing::internal::GetCapturedStderr();
}

int occurrences(const std::string& text, const std::string& word) {
    int n = 0;
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1))
        ++n;
    return n;
}

TEST(FreeTipBeam, WarnsOnceWhenItsTipCarriesABodyOrAConstraint) {
    const auto payload = [](test::BeamTestSystem& t, FlexibleBeam& beam) {
        MobilizedBody::Weld(beam.updTipBody(), Transform(),
                            Body::Rigid(MassProperties(0.5, Vec3(0), Inertia(0.01))), Transform());
        (void)t;
    };
    const auto ball = [](test::BeamTestSystem& t, FlexibleBeam& beam) {
        Constraint::Ball(t.matter.Ground(), Vec3(1, 0, 0), beam.updTipBody(), Vec3(0));
    };
    const auto nothing = [](test::BeamTestSystem&, FlexibleBeam&) {};

    const std::string body = topologyWarnings(ReductionBasis::FreeTipModes, payload);
    EXPECT_EQ(occurrences(body, "FlexBeam warning"), 1) << body;
    EXPECT_NE(body.find("free-tip basis"), std::string::npos) << body;
    EXPECT_NE(body.find("is mobilized from it"), std::string::npos) << body;
    EXPECT_NE(body.find("ReductionBasis::CraigBampton"), std::string::npos) << body;

    const std::string constraint = topologyWarnings(ReductionBasis::FreeTipModes, ball);
    EXPECT_EQ(occurrences(constraint, "FlexBeam warning"), 1) << constraint;
    EXPECT_NE(constraint.find("Constraint 0 acts on it"), std::string::npos) << constraint;

    // A free tip, or a loaded tip in Craig-Bampton's basis (exact for tip loads): nothing said.
    EXPECT_EQ(topologyWarnings(ReductionBasis::FreeTipModes, nothing), "");
    EXPECT_EQ(topologyWarnings(ReductionBasis::CraigBampton, payload), "");
    EXPECT_EQ(topologyWarnings(ReductionBasis::CraigBampton, ball), "");
}

}  // namespace
}  // namespace flexbeam
