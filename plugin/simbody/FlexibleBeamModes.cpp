// FlexibleBeam's view of a system mode (flexbeam/Linearization.h): the deflected shape along
// the span and the families it belongs to (docs/simbody.md §6.3).

#include <cmath>
#include <stdexcept>
#include <string>

#include "GaussQuadrature.h"
#include "NumberText.h"
#include "flexbeam/FlexibleBeam.h"

namespace flexbeam {
namespace {

/** The mode's elastic coordinates as a linear function of the displacement: qbar at the
linearization state displaced by +-h along Re(shape) and along Im(shape) (phase -pi/2), from
which any quantity of the section poses is differenced. */
struct ModeDifferences {
    Eigen::VectorXd plusRe, minusRe, plusIm, minusIm;
    double step = 0;
};

ModeDifferences differenceMode(const FlexibleBeam& beam, const SystemLinearization& linearization,
                               const SystemMode& mode) {
    const SimTK::System& ownSystem = beam.getTipBody().getMatterSubsystem().getSystem();
    if (&ownSystem != &linearization.getBeamSubsystem().getMultibodySystem())
        throw std::invalid_argument(
            "FlexibleBeam: the linearization is of another system than this beam's");
    const SimTK::MultibodySystem& system = linearization.getBeamSubsystem().getMultibodySystem();
    ModeDifferences d;
    // The shape has unit norm over the state: 1e-6 is a small displacement of any coordinate,
    // and the central differences' error, O(h^2) relative, is far below what a share needs.
    d.step = 1e-6;
    const auto coordinatesAt = [&](double amplitude, double phase) {
        SimTK::State s = linearization.calcModeState(mode, amplitude, phase);
        system.realize(s, SimTK::Stage::Position);
        return beam.calcElasticCoordinates(s);
    };
    const double quarter = -2 * std::atan(1.0);  // Re(e^(-i pi/2) shape) = Im(shape)
    d.plusRe = coordinatesAt(d.step, 0), d.minusRe = coordinatesAt(-d.step, 0);
    d.plusIm = coordinatesAt(d.step, quarter), d.minusIm = coordinatesAt(-d.step, quarter);
    return d;
}

Eigen::Matrix<double, 6, 1> sectionPose(const ReducedBeam& model, double x,
                                        const Eigen::VectorXd& q) {
    const SectionPose pose = model.calcSectionPose(x, q);
    Eigen::Matrix<double, 6, 1> v;
    v << pose.rotationVector, pose.position;
    return v;
}

Eigen::Matrix<std::complex<double>, 6, 1> deflectionAt(const ReducedBeam& model, double x,
                                                       const ModeDifferences& d) {
    const Eigen::Matrix<double, 6, 1> re =
        (sectionPose(model, x, d.plusRe) - sectionPose(model, x, d.minusRe)) / (2 * d.step);
    const Eigen::Matrix<double, 6, 1> im =
        (sectionPose(model, x, d.plusIm) - sectionPose(model, x, d.minusIm)) / (2 * d.step);
    return re.cast<std::complex<double>>() + std::complex<double>(0, 1) * im.cast<std::complex<double>>();
}

}  // namespace

Eigen::Matrix<std::complex<double>, 6, 1> FlexibleBeam::calcModeDeflection(
    const SystemLinearization& linearization, const SystemMode& mode, double x) const {
    if (!(x >= 0 && x <= getModel().getLength()))
        throw std::invalid_argument("FlexibleBeam::calcModeDeflection: x must be in [0, " +
                                    toText(getModel().getLength()) + "]; got " + toText(x));
    return deflectionAt(getModel(), x, differenceMode(*this, linearization, mode));
}

std::array<double, 4> FlexibleBeam::calcModeFamilyShares(const SystemLinearization& linearization,
                                                        const SystemMode& mode) const {
    const ModeDifferences d = differenceMode(*this, linearization, mode);
    std::array<double, 4> energy{};
    // 16 pieces per segment, 5 Gauss points each: the deflection is a cubic per finite element,
    // so the sum converges fast; a share needs a few digits.
    const int pieces = 16;
    double start = 0;
    for (const BeamSegment& segment : getModel().getDefinition().segments) {
        const BeamSection& s = segment.section;
        const double h = segment.length / pieces;
        for (int p = 0; p < pieces; ++p)
            for (const model::GaussPoint& g : model::gaussLegendre5()) {
                const double x = start + (p + g.xi) * h, w = g.weight * h;
                const Eigen::Matrix<std::complex<double>, 6, 1> D = deflectionAt(getModel(), x, d);
                const auto sq = [&](int i) { return std::norm(D(i)); };
                energy[int(ModeFamily::Axial)] += w * s.massPerLength * sq(3);
                energy[int(ModeFamily::BendingB2)] +=
                    w * (s.massPerLength * sq(4) + s.rotaryInertia3 * sq(2));
                energy[int(ModeFamily::BendingB3)] +=
                    w * (s.massPerLength * sq(5) + s.rotaryInertia2 * sq(1));
                energy[int(ModeFamily::Torsion)] += w * s.getPolarRotaryInertia() * sq(0);
            }
        start += segment.length;
    }
    const double total = energy[0] + energy[1] + energy[2] + energy[3];
    if (total > 0)
        for (double& e : energy) e /= total;
    return energy;
}

ModeFamily FlexibleBeam::classifyMode(const SystemLinearization& linearization,
                                      const SystemMode& mode) const {
    const std::array<double, 4> shares = calcModeFamilyShares(linearization, mode);
    int largest = 0;
    for (int f = 1; f < 4; ++f)
        if (shares[f] > shares[largest]) largest = f;
    return ModeFamily(largest);
}

}  // namespace flexbeam
