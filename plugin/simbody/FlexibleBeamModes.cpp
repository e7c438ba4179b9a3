// FlexibleBeam's view of a system mode (flexbeam/Linearization.h): the deflected shape along
// the span and the families it belongs to (docs/simbody.md §6.3).

#include <cmath>
#include <stdexcept>
#include <string>

#include "GaussQuadrature.h"
#include "NumberText.h"
#include "ReferenceSection.h"
#include "flexbeam/FlexibleBeam.h"

namespace flexbeam {
namespace {

/** The mode's change of the elastic coordinates per unit modal amplitude, complex:
d qbar = (qbar at +h Re(shape) - qbar at -h Re(shape)) / 2h + i (the same along Im(shape)),
with qbar0 at the linearization state. The tip map from Simbody's mobilities to qbar is
nonlinear, so it is differenced; the section pose is then linearized exactly
(ReducedBeam::calcSectionPoseJacobian). */
struct ModeCoordinates {
    Eigen::VectorXd q0;
    Eigen::VectorXcd dq;
};

ModeCoordinates differenceMode(const FlexibleBeam& beam, const SystemLinearization& linearization,
                               const SystemMode& mode) {
    const SimTK::System& ownSystem = beam.getFrameBody().getMatterSubsystem().getSystem();
    if (&ownSystem != &linearization.getBeamSubsystem().getMultibodySystem())
        throw std::invalid_argument(
            "FlexibleBeam: the linearization is of another system than this beam's");
    const SimTK::MultibodySystem& system = linearization.getBeamSubsystem().getMultibodySystem();
    // The shape has unit norm over the state: 1e-6 is a small displacement of any coordinate,
    // and the central differences' error, O(h^2) relative, is far below what a share needs.
    const double h = 1e-6;
    const auto coordinatesAt = [&](double amplitude, double phase) {
        SimTK::State s = linearization.calcModeState(mode, amplitude, phase);
        system.realize(s, SimTK::Stage::Position);
        return beam.calcElasticCoordinates(s);
    };
    const double quarter = -2 * std::atan(1.0);  // Re(e^(-i pi/2) shape) = Im(shape)
    ModeCoordinates c;
    c.q0 = beam.calcElasticCoordinates(linearization.getState());
    const Eigen::VectorXd re = (coordinatesAt(h, 0) - coordinatesAt(-h, 0)) / (2 * h);
    const Eigen::VectorXd im = (coordinatesAt(h, quarter) - coordinatesAt(-h, quarter)) / (2 * h);
    c.dq = re.cast<std::complex<double>>() + std::complex<double>(0, 1) * im.cast<std::complex<double>>();
    return c;
}

Eigen::Matrix<std::complex<double>, 6, 1> deflectionAt(const ReducedBeam& model, double x,
                                                       const ModeCoordinates& c) {
    return model.calcSectionPoseJacobian(x, c.q0).cast<std::complex<double>>() * c.dq;
}

}  // namespace

Eigen::Matrix<std::complex<double>, 6, 1> FlexibleBeam::calcModeDeflection(
    const SystemLinearization& linearization, const SystemMode& mode, double x) const {
    if (!(x >= 0 && x <= getModel().getLength()))
        throw std::invalid_argument("FlexibleBeam::calcModeDeflection: x must be in [0, " +
                                    toText(getModel().getLength()) + "]; got " + toText(x));
    return deflectionAt(getModel(), x, differenceMode(*this, linearization, mode));
}

std::vector<std::array<double, 4>> FlexibleBeam::calcModeFamilyEnergies(
    const SystemLinearization& linearization, const std::vector<SystemMode>& modes) const {
    std::vector<ModeCoordinates> coordinates;
    for (const SystemMode& mode : modes)
        coordinates.push_back(differenceMode(*this, linearization, mode));
    std::vector<std::array<double, 4>> energies(modes.size(), std::array<double, 4>{});
    if (modes.empty()) return energies;
    // 16 pieces per segment, 5 Gauss points each: the deflection is a cubic per finite element,
    // so the sum converges fast; a share needs a few digits. The section's moments are about
    // the axis, in b2, b3 (the cross terms of an offset or twisted section are left out: they
    // belong to no one family). The pose Jacobian at each point is formed once for all modes.
    const int pieces = 16;
    const Eigen::VectorXd& q0 = coordinates.front().q0;
    double start = 0;
    for (const BeamSegment& segment : getModel().getDefinition().segments) {
        const double h = segment.length / pieces;
        for (int p = 0; p < pieces; ++p)
            for (const model::GaussPoint& g : model::gaussLegendre5()) {
                const double s = (p + g.xi) * h, w = 0.5 * g.weight * h;
                const double x = std::min(start + s, getModel().getLength());
                const model::ReferenceSection r = model::toReferenceAxes(segment.sectionAt(s));
                const Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic> J =
                    getModel().calcSectionPoseJacobian(x, q0).cast<std::complex<double>>();
                for (std::size_t m = 0; m < modes.size(); ++m) {
                    const Eigen::Matrix<std::complex<double>, 6, 1> D = J * coordinates[m].dq;
                    const auto sq = [&](int i) { return std::norm(D(i)); };
                    std::array<double, 4>& energy = energies[m];
                    energy[int(ModeFamily::Axial)] += w * r.massPerLength * sq(3);
                    energy[int(ModeFamily::BendingB2)] +=
                        w * (r.massPerLength * sq(4) + r.secondMomentYY * sq(2));
                    energy[int(ModeFamily::BendingB3)] +=
                        w * (r.massPerLength * sq(5) + r.secondMomentZZ * sq(1));
                    energy[int(ModeFamily::Torsion)] +=
                        w * (r.secondMomentYY + r.secondMomentZZ) * sq(0);
                }
            }
        start += segment.length;
    }
    return energies;
}

std::array<double, 4> FlexibleBeam::calcModeFamilyEnergies(
    const SystemLinearization& linearization, const SystemMode& mode) const {
    return calcModeFamilyEnergies(linearization, std::vector<SystemMode>{mode}).front();
}

ModeFamily dominantFamily(const std::array<double, 4>& energies) {
    int largest = 0;
    for (int f = 1; f < 4; ++f)
        if (energies[f] > energies[largest]) largest = f;
    return ModeFamily(largest);
}

ModeFamily FlexibleBeam::classifyMode(const SystemLinearization& linearization,
                                      const SystemMode& mode) const {
    return dominantFamily(calcModeFamilyEnergies(linearization, mode));
}

std::vector<ModeFamily> FlexibleBeam::classifyModes(const SystemLinearization& linearization,
                                                    const std::vector<SystemMode>& modes) const {
    std::vector<ModeFamily> families;
    for (const std::array<double, 4>& e : calcModeFamilyEnergies(linearization, modes))
        families.push_back(dominantFamily(e));
    return families;
}

}  // namespace flexbeam
