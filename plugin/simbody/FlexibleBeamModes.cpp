// FlexibleBeam's view of a system mode (flexbeam/Linearization.h): the deflected shape along
// the span and the families it belongs to (docs/simbody.md §6.3).

#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "EigenSimTK.h"
#include "GaussQuadrature.h"
#include "ModeAmplitude.h"
#include "ModeFamilyEnergies.h"
#include "NumberText.h"
#include "ReferenceSection.h"
#include "SubsystemAccess.h"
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
    /** Only with a reference frame R other than the beam's own B: the rigid motion of B
    relative to R per unit modal amplitude (what the beams between carry), its small rotation
    then its origin's displacement, in R; and R_RB at the linearization state. */
    Eigen::Vector3cd frameRotation = Eigen::Vector3cd::Zero(), frameDisplacement = frameRotation;
    Eigen::Matrix3d R_RB = Eigen::Matrix3d::Identity();
};

/** `root` null: B itself is the reference (the beam alone); else root's beam frame R. */
ModeCoordinates differenceMode(const FlexibleBeam& beam, const SystemLinearization& linearization,
                               const SystemMode& mode, const FlexibleBeam* root = nullptr) {
    const SimTK::System& ownSystem = beam.getFrameBody().getMatterSubsystem().getSystem();
    if (&ownSystem != &linearization.getBeamSubsystem().getMultibodySystem())
        throw std::invalid_argument(
            "FlexibleBeam: the linearization is of another system than this beam's");
    const SimTK::MultibodySystem& system = linearization.getBeamSubsystem().getMultibodySystem();
    if (mode.shape.size() != linearization.getState().getNY())
        throw std::invalid_argument(
            "FlexibleBeam: the mode is not one of this linearization's (its shape has " +
            std::to_string(mode.shape.size()) + " entries, the linearized state " +
            std::to_string(linearization.getState().getNY()) +
            "): classify or deflect a mode of the SystemLinearization it came from");
    // The shape has unit norm over the state: 1e-6 is a small displacement of any coordinate,
    // and the central differences' error, O(h^2) relative, is far below what a share needs.
    const double h = 1e-6;
    const SimTK::Transform X_RB0 =
        root ? ~root->calcBeamFrameInGround(linearization.getState()) *
                   beam.calcBeamFrameInGround(linearization.getState())
             : SimTK::Transform();
    struct Sample {
        Eigen::VectorXd q;
        Eigen::Vector3d frameRotation, frameDisplacement;  // of B in R, from the linearization's
    };
    const auto sampleAt = [&](double amplitude, double phase) {
        SimTK::State s = linearization.calcModeState(mode, amplitude, phase);
        system.realize(s, SimTK::Stage::Position);
        Sample sample{beam.calcElasticCoordinates(s), Eigen::Vector3d::Zero(),
                      Eigen::Vector3d::Zero()};
        if (root) {
            const SimTK::Transform X_RB =
                ~root->calcBeamFrameInGround(s) * beam.calcBeamFrameInGround(s);
            // The spatial (R-fixed) rotation increment R_RB R_RB0^T, as a rotation vector.
            sample.frameRotation = internal::toEigen(internal::toRotationVector(
                SimTK::Rotation(X_RB.R() * ~X_RB0.R())));
            sample.frameDisplacement = internal::toEigen(SimTK::Vec3(X_RB.p() - X_RB0.p()));
        }
        return sample;
    };
    const double quarter = -2 * std::atan(1.0);  // Re(e^(-i pi/2) shape) = Im(shape)
    const Sample rePlus = sampleAt(h, 0), reMinus = sampleAt(-h, 0);
    const Sample imPlus = sampleAt(h, quarter), imMinus = sampleAt(-h, quarter);
    const std::complex<double> i(0, 1);
    const auto difference = [&](const auto& member) {
        using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1>;
        const Vector re = (Vector(rePlus.*member) - Vector(reMinus.*member)) / (2 * h);
        const Vector im = (Vector(imPlus.*member) - Vector(imMinus.*member)) / (2 * h);
        return Eigen::VectorXcd(re.cast<std::complex<double>>() +
                                i * im.cast<std::complex<double>>());
    };
    ModeCoordinates c;
    c.q0 = beam.calcElasticCoordinates(linearization.getState());
    c.dq = difference(&Sample::q);
    if (root) {
        c.frameRotation = difference(&Sample::frameRotation);
        c.frameDisplacement = difference(&Sample::frameDisplacement);
        c.R_RB = internal::toEigen(X_RB0.R());
    }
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

namespace internal {

std::vector<std::array<double, 4>> calcModeFamilyEnergiesInFrame(
    const FlexibleBeam& beam, const FlexibleBeam* root, const SystemLinearization& linearization,
    const std::vector<SystemMode>& modes) {
    if (root == &beam) root = nullptr;  // the beam's own frame: no frame motion to add
    std::vector<ModeCoordinates> coordinates;
    for (const SystemMode& mode : modes)
        coordinates.push_back(differenceMode(beam, linearization, mode, root));
    std::vector<std::array<double, 4>> energies(modes.size(), std::array<double, 4>{});
    if (modes.empty()) return energies;
    // 16 pieces per segment, 5 Gauss points each: the deflection is a cubic per finite element,
    // so the sum converges fast; a share needs a few digits. The section's moments are about
    // the axis, in b2, b3 (the cross terms of an offset or twisted section are left out: they
    // belong to no one family). The pose Jacobian at each point is formed once for all modes.
    const int pieces = 16;
    // Relative to a root frame R, the section's small motion there is the beam's deflection
    // turned into R plus the rigid motion of B:
    //   dtheta_R = dtheta_F + R_RB dtheta_B,  du_R = du_F + dtheta_F x (R_RB r_B) + R_RB du_B,
    // r_B the section's place in B; the family split then reads R's axes.
    const ReducedBeam& model = beam.getModel();
    const Eigen::VectorXd& q0 = coordinates.front().q0;
    double start = 0;
    for (const BeamSegment& segment : model.getDefinition().segments) {
        const double h = segment.length / pieces;
        for (int p = 0; p < pieces; ++p)
            for (const model::GaussPoint& g : model::gaussLegendre5()) {
                const double s = (p + g.xi) * h, w = 0.5 * g.weight * h;
                const double x = std::min(start + s, model.getLength());
                const model::ReferenceSection r = model::toReferenceAxes(segment.sectionAt(s));
                const Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic> J =
                    model.calcSectionPoseJacobian(x, q0).cast<std::complex<double>>();
                // -r~ with r = R_RB r_B: dtheta_F x r = -r~ dtheta_F (Eigen's cross() of complex
                // vectors conjugates its result, so the real matrix is used instead).
                const Eigen::Matrix3cd minusSkewR =
                    root ? Eigen::Matrix3cd(
                               (-internal::skew(coordinates.front().R_RB *
                                                model.calcSectionPose(x, q0).position))
                                   .cast<std::complex<double>>())
                         : Eigen::Matrix3cd::Zero();
                for (std::size_t m = 0; m < modes.size(); ++m) {
                    const ModeCoordinates& c = coordinates[m];
                    Eigen::Matrix<std::complex<double>, 6, 1> D = J * c.dq;
                    if (root) {
                        const Eigen::Matrix3cd R = c.R_RB.cast<std::complex<double>>();
                        const Eigen::Vector3cd rotation = c.frameRotation + R * D.head<3>();
                        D.tail<3>() = c.frameDisplacement + minusSkewR * c.frameRotation +
                                      R * D.tail<3>();
                        D.head<3>() = rotation;
                    }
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

namespace {

/** Every element's tip rotation vector in `state` (realized here to Position). */
std::vector<Eigen::Vector3d> tipRotations(const FlexibleBeamSubsystem& beams,
                                          const SimTK::State& state) {
    beams.getMultibodySystem().realize(state, SimTK::Stage::Position);
    const auto& guts = SubsystemAccess::getGuts(beams);
    std::vector<Eigen::Vector3d> rotations;
    for (FlexibleElementIndex e(0); e < guts.getNumElements(); ++e)
        rotations.push_back(
            guts.getElement(e).calcTipRotationVector(state, guts.getElementZ(state, e)));
    return rotations;
}

}  // namespace

void checkModeAmplitude(const FlexibleBeamSubsystem& beams, const SimTK::State& base,
                        const SystemMode& mode, double amplitude,
                        const SimTK::State& displaced) {
    std::exception_ptr failure;
    double reached = 0;  // the largest tip rotation at the requested amplitude
    try {
        for (const Eigen::Vector3d& v : tipRotations(beams, displaced))
            reached = std::max(reached, v.norm());
        if (reached <= kMaxModeTipRotation) return;
    } catch (const std::exception&) {
        failure = std::current_exception();  // far out, or not a state of the model at all
    }
    // The rate of each tip rotation per unit amplitude, over every phase: |d Re| and |d Im|
    // combined, along Re(e^(i phase) shape). The shape has unit norm over the state, so h is a
    // small displacement of any coordinate.
    const double h = 1e-6, quarter = -2 * std::atan(1.0);
    const auto along = [&](double a, double ph) {
        SimTK::State s = base;
        const std::complex<double> turn = std::polar(1.0, ph);
        SimTK::Vector& y = s.updY();
        for (int i = 0; i < y.size(); ++i) y[i] += a * (turn * mode.shape(i)).real();
        return tipRotations(beams, s);
    };
    const std::vector<Eigen::Vector3d> rePlus = along(h, 0), reMinus = along(-h, 0);
    const std::vector<Eigen::Vector3d> imPlus = along(h, quarter), imMinus = along(-h, quarter);
    double rate = 0;
    int fastest = 0;
    for (std::size_t e = 0; e < rePlus.size(); ++e) {
        const double r = std::hypot((rePlus[e] - reMinus[e]).norm(),
                                    (imPlus[e] - imMinus[e]).norm()) / (2 * h);
        if (r > rate) rate = r, fastest = int(e);
    }
    const double bound = rate > 0 ? kMaxModeTipRotation / rate
                                  : std::numeric_limits<double>::infinity();
    if (failure && !(std::abs(amplitude) > bound)) std::rethrow_exception(failure);
    std::ostringstream text;
    text << "SystemLinearization::calcModeState: amplitude " << amplitude << " turns element "
         << fastest << "'s tip section by ";
    if (failure) text << "about " << std::abs(amplitude) * rate << " rad (to first order)";
    else text << reached << " rad";
    text << " relative to its root frame, far beyond the model's validity range ("
         << ReducedBeam::kMaxTipRotation << " rad; refused beyond " << kMaxModeTipRotation
         << " rad); the largest amplitude this mode takes is " << bound
         << " (give a smaller one, or put more beams in series for a larger motion)";
    throw std::invalid_argument(text.str());
}

}  // namespace internal

std::vector<std::array<double, 4>> FlexibleBeam::calcModeFamilyEnergies(
    const SystemLinearization& linearization, const std::vector<SystemMode>& modes) const {
    return internal::calcModeFamilyEnergiesInFrame(*this, nullptr, linearization, modes);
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
