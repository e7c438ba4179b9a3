// The free-tip reduction (ReductionBasis::FreeTipModes, docs/theory.md §11) in the Simbody
// element: only the subspace changes, so the element's equations are Lagrange's as before and
// an undamped beam conserves its energy (spatial and planar, inextensible and dynamic axis);
// beams in series use it on the last beam only, the others carrying the next beam on their tips.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "SimbodyTestSupport.h"
#include "flexbeam/FlexibleBeamSeries.h"

namespace flexbeam {
namespace {

using namespace SimTK;

ReductionOptions freeTip(BeamVariant variant, AxialModel axial) {
    ReductionOptions o;
    o.elements = 6, o.normalModes = 2, o.variant = variant, o.axial = axial;
    o.basis = ReductionBasis::FreeTipModes;
    return o;
}

TEST(FreeTipBeam, UndampedPendulumConservesEnergy) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar})
        for (AxialModel axial : {AxialModel::Inextensible, AxialModel::Dynamic}) {
            test::FlexiblePendulum p(test::softSection(1), freeTip(variant, axial));
            RungeKuttaMersonIntegrator integrator(p.system);
            integrator.setAccuracy(1e-10);
            integrator.initialize(p.state);
            p.system.realize(integrator.getState(), Stage::Dynamics);
            const double e0 = p.beams.calcEnergy(integrator.getState());
            for (double t = 0.1; t <= 1.0 + 1e-12; t += 0.1) {
                test::advanceTo(integrator, t);
                const State& s = integrator.getState();
                p.system.realize(s, Stage::Acceleration);
                EXPECT_LT(p.beams.getCouplingResidual(s), 1e-8) << "t=" << t;
                EXPECT_NEAR(p.beams.calcEnergy(s) / e0, 1, 1e-7) << "t=" << t;
            }
            EXPECT_GT(p.beam->calcStrainEnergy(integrator.getState()), 1e-4);  // it does deform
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

}  // namespace
}  // namespace flexbeam
