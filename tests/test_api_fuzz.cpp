// Fuzz-style test of the beam model's public API (ReducedBeam, BeamSection, BeamDefinition,
// ReductionOptions): every input slot gets random and adversarial values (0, negative, NaN,
// infinities, denormals, huge, wrong sizes), and every call must either throw one of the
// documented exception types (std::invalid_argument for bad input, std::runtime_error for a
// deformation the model cannot represent) with a message, or return a finite result. A crash,
// a hang, another exception type or a NaN/inf in a result fails.

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "FuzzSupport.h"
#include "NumberText.h"
#include "TestBeams.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> adversarialNumbers() {
    return {0.0, -0.0, -1.0, 1.0, 0.5, 2.0, kNaN, kInf, -kInf,
            std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
            1e-300, 1e-100, 1e-12, 1e12, 1e100, 1e300, std::numeric_limits<double>::max(),
            -1e300};
}

std::vector<int> adversarialCounts() { return {INT_MIN, -1, 0, 1, 2, 3, 7, 13, 100, 100000, INT_MAX}; }

using test::expectDocumentedOutcome;

bool finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

bool reducesToFiniteModel(const BeamDefinition& beam, const ReductionOptions& options) {
    const ReducedBeam model(beam, options);
    return std::isfinite(model.getMass()) && finite(model.getStiffnessMatrix()) &&
           finite(model.getModalMassMatrix()) && finite(model.getNormalModeFrequencies()) &&
           finite(model.calcMassMatrix(Eigen::VectorXd::Zero(model.getNumCoordinates())));
}

using SectionField = double BeamSection::*;

TEST(ApiFuzz, EverySectionPropertyAndLength) {
    const std::vector<std::pair<const char*, SectionField>> fields = {
        {"axialStiffness", &BeamSection::axialStiffness},
        {"torsionalStiffness", &BeamSection::torsionalStiffness},
        {"bendingStiffness2", &BeamSection::bendingStiffness2},
        {"bendingStiffness3", &BeamSection::bendingStiffness3},
        {"massPerLength", &BeamSection::massPerLength},
        {"rotaryInertia2", &BeamSection::rotaryInertia2},
        {"rotaryInertia3", &BeamSection::rotaryInertia3}};
    ReductionOptions options = ReductionOptions::paper();
    options.elements = 4;
    for (const auto& field : fields)
        for (double value : adversarialNumbers()) {
            BeamSection section = test::distinctSection();
            section.*(field.second) = value;
            expectDocumentedOutcome(std::string(field.first) + " = " + toText(value), [&] {
                return reducesToFiniteModel(BeamDefinition::uniform(1.0, section), options);
            });
        }
    for (double length : adversarialNumbers())
        expectDocumentedOutcome("length = " + toText(length), [&] {
            return reducesToFiniteModel(BeamDefinition::uniform(length, test::distinctSection()),
                                        options);
        });
    // Scales each in range but jointly beyond double precision (a unit mistake).
    for (double scale : {1e-60, 1e-30, 1e30, 1e60}) {
        BeamSection section = test::distinctSection();
        section.bendingStiffness2 *= 1 / (scale * scale * scale * scale);
        expectDocumentedOutcome("joint scale " + toText(scale), [&] {
            return reducesToFiniteModel(BeamDefinition::uniform(scale, section), options);
        });
    }
}

TEST(ApiFuzz, RectangleSection) {
    const double good[5] = {7e10, 2.6e10, 2700, 0.04, 0.008};
    for (int slot = 0; slot < 5; ++slot)
        for (double value : adversarialNumbers()) {
            double a[5];
            for (int i = 0; i < 5; ++i) a[i] = i == slot ? value : good[i];
            expectDocumentedOutcome("rectangle argument " + std::to_string(slot) + " = " + toText(value), [&] {
                const BeamSection s = BeamSection::rectangle(a[0], a[1], a[2], a[3], a[4]);
                return reducesToFiniteModel(BeamDefinition::uniform(1.0, s), {});
            });
        }
}

TEST(ApiFuzz, DampingAndReductionOptions) {
    const BeamSection section = test::distinctSection();
    for (double value : adversarialNumbers()) {
        BeamDamping damping;
        damping.stiffnessProportional = value;
        expectDocumentedOutcome("stiffnessProportional " + toText(value), [&] {
            return reducesToFiniteModel(BeamDefinition::uniform(1.0, section, damping), {});
        });
        damping = BeamDamping();
        damping.modalDampingRatio = value;
        expectDocumentedOutcome("modalDampingRatio " + toText(value), [&] {
            return reducesToFiniteModel(BeamDefinition::uniform(1.0, section, damping), {});
        });
    }
    for (int count : adversarialCounts()) {
        ReductionOptions options = ReductionOptions::paper();
        options.elements = count;
        expectDocumentedOutcome("elements " + std::to_string(count), [&] {
            return reducesToFiniteModel(BeamDefinition::uniform(1.0, section), options);
        });
        options = ReductionOptions::paper();
        options.normalModes = count;
        expectDocumentedOutcome("normalModes " + std::to_string(count), [&] {
            return reducesToFiniteModel(BeamDefinition::uniform(1.0, section), options);
        });
        options.basis = ReductionBasis::FreeTipModes;
        expectDocumentedOutcome("free-tip normalModes " + std::to_string(count), [&] {
            return reducesToFiniteModel(BeamDefinition::uniform(1.0, section), options);
        });
        options.basis = ReductionBasis::CantileverModes;
        expectDocumentedOutcome("cantilever normalModes " + std::to_string(count), [&] {
            return reducesToFiniteModel(BeamDefinition::uniform(1.0, section), options);
        });
        expectDocumentedOutcome("splitIntoEqualPieces " + std::to_string(count), [&] {
            for (const BeamDefinition& piece :
                 BeamDefinition::uniform(1.0, section).splitIntoEqualPieces(count))
                if (!std::isfinite(piece.getLength())) return false;
            return true;
        });
    }
    // Documented outcomes only: 2 is an invalid variant and axial model but a valid basis
    // (CantileverModes); 3 is invalid for all three.
    for (int variant : {-1, 2, 3, 1000}) {
        ReductionOptions options = ReductionOptions::paper();
        options.variant = static_cast<BeamVariant>(variant);
        expectDocumentedOutcome("variant " + std::to_string(variant), [&] {
            return reducesToFiniteModel(BeamDefinition::uniform(1.0, section), options);
        });
        options = ReductionOptions::paper();
        options.axial = static_cast<AxialModel>(variant);
        expectDocumentedOutcome("axial " + std::to_string(variant), [&] {
            return reducesToFiniteModel(BeamDefinition::uniform(1.0, section), options);
        });
        options = ReductionOptions::paper();
        options.basis = static_cast<ReductionBasis>(variant);
        expectDocumentedOutcome("basis " + std::to_string(variant), [&] {
            return reducesToFiniteModel(BeamDefinition::uniform(1.0, section), options);
        });
    }
    expectDocumentedOutcome("no segments", [&] { return reducesToFiniteModel({}, {}); });
}

/** Coordinate vectors of every kind a caller can pass: right and wrong sizes, random and
adversarial entries. */
std::vector<Eigen::VectorXd> adversarialVectors(int n, unsigned seed) {
    // A beam without boundary coordinates (CantileverModes) takes no pose: anything is wrong.
    if (n == 0) return {Eigen::VectorXd(), Eigen::VectorXd::Zero(1), test::randomVector(6, 1.0, seed)};
    std::vector<Eigen::VectorXd> vectors = {Eigen::VectorXd(), Eigen::VectorXd::Zero(n - 1),
                                            Eigen::VectorXd::Zero(n + 1), Eigen::VectorXd::Zero(n)};
    for (double scale : {1e-3, 0.1, 1.0, 10.0}) vectors.push_back(test::randomVector(n, scale, seed++));
    for (double value : adversarialNumbers()) {
        Eigen::VectorXd v = test::randomVector(n, 1e-2, seed++);
        v(int(seed % unsigned(n))) = value;
        vectors.push_back(v);
    }
    return vectors;
}

bool finiteDynamics(const BeamDynamics& d) {
    return finite(d.massMatrix) && finite(d.force) && std::isfinite(d.kineticEnergy) &&
           std::isfinite(d.strainEnergy) && std::isfinite(d.gravityEnergy);
}

class ApiFuzzOnModel
    : public ::testing::TestWithParam<std::tuple<BeamVariant, ReductionBasis>> {};

TEST_P(ApiFuzzOnModel, EveryMethodWithAdversarialArguments) {
    ReductionOptions options = ReductionOptions::paper();
    options.elements = 6, options.normalModes = 2;
    options.variant = std::get<0>(GetParam()), options.basis = std::get<1>(GetParam());
    const ReducedBeam beam(1.0, test::distinctSection(), options);
    const int n = beam.getNumCoordinates(), nb = beam.getNumBoundaryCoordinates();
    const std::vector<Eigen::VectorXd> qs = adversarialVectors(n, 11);
    const std::vector<Eigen::VectorXd> poses = adversarialVectors(nb, 23);
    const std::vector<Eigen::VectorXd> modes = adversarialVectors(n - nb, 37);
    const std::vector<double> numbers = adversarialNumbers();

    for (int count : adversarialCounts()) {
        expectDocumentedOutcome("calcClampedFrequencies", [&] { return finite(beam.calcClampedFrequencies(count)); });
        expectDocumentedOutcome("getTipPoseHessian", [&] { return finite(beam.getTipPoseHessian(count)); });
        expectDocumentedOutcome("getMobilizerTipPoseHessian",
                                [&] { return finite(beam.getMobilizerTipPoseHessian(count)); });
    }
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const Eigen::VectorXd& q = qs[i];
        const Eigen::VectorXd& qdot = qs[(i + 5) % qs.size()];
        const std::string tag = " (vector " + std::to_string(i) + ")";
        for (double x : numbers) {
            const std::string at = tag + " at " + toText(x);
            expectDocumentedOutcome("calcSectionPose" + at, [&] {
                const SectionPose p = beam.calcSectionPose(x, q);
                return p.position.allFinite() && p.rotationVector.allFinite() &&
                       p.directionCosines.allFinite();
            });
            expectDocumentedOutcome("calcSectionLoads" + at, [&] { return finite(beam.calcSectionLoads(x, q)); });
            expectDocumentedOutcome("calcMaterialPoint" + at, [&] {
                return finite(beam.calcMaterialPoint(0.5, x, 0.01, q)) &&
                       finite(beam.calcMaterialPoint(x, 0.0, 0.0, q));
            });
        }
        expectDocumentedOutcome("calcTipPose" + tag, [&] { return finite(beam.calcTipPose(q)); });
        expectDocumentedOutcome("calcTipPoseJacobian" + tag, [&] { return finite(beam.calcTipPoseJacobian(q)); });
        expectDocumentedOutcome("calcMobilizerTipPose" + tag, [&] { return finite(beam.calcMobilizerTipPose(q)); });
        expectDocumentedOutcome("calcMobilizerTipPoseJacobian" + tag,
                                [&] { return finite(beam.calcMobilizerTipPoseJacobian(q)); });
        expectDocumentedOutcome("calcMobilizerTipPoseCurvature" + tag,
                                [&] { return finite(beam.calcMobilizerTipPoseCurvature(q)); });
        expectDocumentedOutcome("calcFirstMassMoment" + tag, [&] { return finite(beam.calcFirstMassMoment(q)); });
        expectDocumentedOutcome("calcAxisFirstMoment" + tag, [&] { return finite(beam.calcAxisFirstMoment(q)); });
        expectDocumentedOutcome("calcMassMatrix" + tag, [&] { return finite(beam.calcMassMatrix(q)); });
        for (double value : numbers) {
            const std::string with = tag + " with " + toText(value);
            FrameMotion frame;
            frame.angularVelocity = Eigen::Vector3d(0.3, value, -0.2);
            frame.gravity = Eigen::Vector3d(0, -9.81, 0);
            expectDocumentedOutcome("calcDynamics" + with,
                                    [&] { return finiteDynamics(beam.calcDynamics(q, qdot, frame)); });
            const Eigen::Vector3d load(1.0, value, 0.0);
            expectDocumentedOutcome("calcUniformLoadForces" + with,
                                    [&] { return finite(beam.calcUniformLoadForces(q, load)); });
            expectDocumentedOutcome("calcDistributedLoadForces" + with, [&] {
                return finite(beam.calcDistributedLoadForces(
                    q, [&](double x) { return Eigen::Vector3d(x, x > 0.5 ? value : 1.0, 0); }));
            });
        }
    }
    for (const Eigen::VectorXd& pose : poses)
        for (const Eigen::VectorXd& m : modes) {
            expectDocumentedOutcome("solveBoundaryCoordinates",
                                    [&] { return finite(beam.solveBoundaryCoordinates(pose, m)); });
            expectDocumentedOutcome("solveBoundaryFromMobilizerTipPose", [&] {
                return finite(beam.solveBoundaryFromMobilizerTipPose(pose, m));
            });
        }
}

INSTANTIATE_TEST_SUITE_P(
    Variants, ApiFuzzOnModel,
    ::testing::Combine(::testing::Values(BeamVariant::Planar, BeamVariant::Spatial),
                       ::testing::Values(ReductionBasis::CraigBampton,
                                         ReductionBasis::FreeTipModes,
                                         ReductionBasis::CantileverModes)));

}  // namespace
}  // namespace flexbeam
