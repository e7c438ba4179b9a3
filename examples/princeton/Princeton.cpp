#include "Princeton.h"

#include <Simbody.h>

#include "flexbeam/FlexibleBeamSeries.h"
#include "flexbeam/StaticEquilibrium.h"

namespace flexbeam {
namespace examples {
namespace {

using namespace SimTK;

const double kPi = 3.14159265358979323846;
const double kLength = 0.508, kWidth = 12.377e-3, kHeight = 3.2024e-3;  // chord, thickness

flexbeam::BeamSection princetonSection() {
    // Table 1 stiffnesses; mass from aluminium (statics does not depend on it).
    flexbeam::BeamSection s = flexbeam::BeamSection::rectangle(7.0e10, 2.6e10, 2700, kWidth, kHeight);
    s.axialStiffness = 2.842e6;
    s.torsionalStiffness = 3.103;
    s.bendingStiffness3 = 36.28;  // about b3: deflection v along the chord b2
    s.bendingStiffness2 = 2.429;  // about b2: deflection w along the thickness b3
    return s;
}

}  // namespace

PrincetonTip solvePrinceton(double load, double thetaDeg, int beams, int modes,
                            double forceTolerance, flexbeam::AxialModel axial) {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    flexbeam::FlexibleBeamSubsystem beamSystem(system);
    flexbeam::ReductionOptions options;
    options.elements = 8, options.normalModes = modes, options.axial = axial;
    options.tip = flexbeam::TipAttachment::Body;  // the tip load acts on the tip body
    // The example's default is the dynamic axial model: the inextensible axis pays off in
    // dynamics (no axial vibration in the time step) and brings nothing to statics.
    // Root clamped to Ground, rotated about the beam axis: at theta = 0 the chord b2 is
    // vertical (Ground y), at 90 deg the thickness b3 is.
    const Rotation R_GB(thetaDeg * kPi / 180, XAxis);
    flexbeam::FlexibleBeamSeries series(beamSystem, matter.updGround(), Transform(R_GB),
                                        flexbeam::BeamDefinition::uniform(kLength, princetonSection()),
                                        beams, options);
    State state = system.realizeTopology();
    system.realizeModel(state);
    flexbeam::StaticEquilibriumOptions solver;
    solver.forceTolerance = forceTolerance;
    const flexbeam::StaticEquilibriumResult r = flexbeam::solveStaticEquilibrium(
        beamSystem, state, {{series.getTipBody(), Vec3(0), Vec3(0, -load, 0)}}, {}, solver);
    system.realize(state, Stage::Position);
    const Transform X_BT = ~Transform(R_GB) * series.getTipBody().getBodyTransform(state);
    const Vec4 angleAxis = X_BT.R().convertRotationToAngleAxis();
    PrincetonTip tip;
    tip.axial = X_BT.p()[0] - kLength;
    tip.lag = X_BT.p()[1];   // along the chord b2
    tip.flap = X_BT.p()[2];  // along the thickness b3
    tip.twistDeg = angleAxis[0] * angleAxis[1] * 180 / kPi;  // rotation about b1
    tip.residual = r.residual;
    tip.converged = r.converged;
    tip.withinValidityRange = true;
    for (int i = 0; i < series.size(); ++i)
        tip.withinValidityRange =
            tip.withinValidityRange && series.getBeam(i).isWithinValidityRange(state);
    return tip;
}


}  // namespace examples
}  // namespace flexbeam
