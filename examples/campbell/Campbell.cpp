#include "Campbell.h"

#include <Simbody.h>

#include <stdexcept>
#include <string>

#include "ModelSize.h"
#include "flexbeam/FlexibleBeamSeries.h"
#include "flexbeam/Linearization.h"
#include "flexbeam/ParallelSweep.h"

namespace flexbeam {
namespace examples {

using namespace SimTK;

BeamSection campbellSection() {
    BeamSection s;
    s.bendingStiffness2 = s.bendingStiffness3 = 1.0, s.massPerLength = 1.0;
    s.rotaryInertia2 = 1e-6, s.rotaryInertia3 = 1e-5;
    s.axialStiffness = s.bendingStiffness3 * s.massPerLength / s.rotaryInertia3;
    s.torsionalStiffness = 4e-3;
    return s;
}

void CampbellOptions::validate() const {
    if (beams < 1) throw std::invalid_argument("beams must be at least 1");
    // Two per bending family are reported.
    if (bendingModes < 2) throw std::invalid_argument("bendingModes must be at least 2");
    if (torsionModes < 0) throw std::invalid_argument("torsionModes must be at least 0");
    if (elements < 2) throw std::invalid_argument("elements must be at least 2");
    if (threads < 0) throw std::invalid_argument("threads must be at least 0 (0: every core)");
    const int axialModes = axial == AxialModel::Dynamic ? 1 : 0;
    checkModelSize(elements, 6 + axialModes + 2 * bendingModes + torsionModes,
                   "6 at the tip, " + std::to_string(axialModes) + " axial, 2 x " +
                       std::to_string(bendingModes) + " bending and " +
                       std::to_string(torsionModes) + " torsion modes");
}

CampbellPoint calcCampbellPoint(double spin, const CampbellOptions& o) {
    o.validate();
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);  // the flexible-beam subsystem must come last
    FlexibleBeamSubsystem beams(system);

    ReductionOptions reduction;
    reduction.elements = o.elements;
    reduction.variant = BeamVariant::Spatial;
    reduction.axial = o.axial;
    // The diagram's families, each from its own modes: Craig-Bampton's fixed-interface modes
    // per family, as the documented frequencies were computed.
    reduction.basis = ReductionBasis::CraigBampton;
    reduction.modeSelection = ModeSelection::PerFamily;
    reduction.modesPerFamily = {o.axial == AxialModel::Dynamic ? 1 : 0, o.bendingModes,
                                o.bendingModes, o.torsionModes};
    const FlexibleBeamSeries series(
        beams, BeamDefinition::uniform(1.0, campbellSection()), o.beams, reduction,
        [&](const Body& hubBody) {
            MobilizedBody::Pin hub(matter.Ground(), Transform(), hubBody, Transform());
            Motion::Steady(hub, spin);
            return hub;
        });
    State state = system.realizeTopology();
    const SteadyStateResult steady = solveSteadyState(beams, state);
    if (!steady.converged)
        throw std::runtime_error("campbell: no steady spinning state at Omega = " +
                                 std::to_string(spin) + " rad/s");

    const SystemLinearization linear(beams, state);
    CampbellPoint point;
    point.spin = spin;
    const std::vector<SystemMode> modes = linear.getVibrationModes();
    const std::vector<ModeFamily> families = series.classifyModes(linear, modes);
    for (std::size_t m = 0; m < modes.size(); ++m) {
        switch (families[m]) {
            case ModeFamily::BendingB3: point.flap.push_back(modes[m].frequency); break;
            case ModeFamily::BendingB2: point.lag.push_back(modes[m].frequency); break;
            case ModeFamily::Torsion: point.torsion.push_back(modes[m].frequency); break;
            case ModeFamily::Axial: point.axial.push_back(modes[m].frequency); break;
        }
    }
    if (point.flap.size() < 2 || point.lag.size() < 2)
        throw std::runtime_error("campbell: fewer than two flap or two lag modes found");
    return point;
}

std::vector<CampbellPoint> calcCampbellDiagram(const std::vector<double>& spins,
                                               const CampbellOptions& options) {
    options.validate();
    return sweepInParallel<CampbellPoint>(
        int(spins.size()), [&](int i) { return calcCampbellPoint(spins[i], options); },
        options.threads);
}

}  // namespace examples
}  // namespace flexbeam
