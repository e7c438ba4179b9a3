// Second-order kinematics of the reduced beam (SecondOrderField, TipPoseMap) checked against an
// independent reference: the geometrically exact Euler-Bernoulli kinematics of a root-clamped
// beam, with stretch and curvatures per unit deformed length,
//     r'(x) = (1 + e) R b1,   R'(x) = (1 + e) R k~,   e = u',  k = (phi', -w'', v''),
//     r(0) = 0, R(0) = I,
// integrated here with RK4 from the generalized strains of the model's own rows
// (field.rowsAt(x)). For q = eps q0 the second-order model must agree with that solution up to
// O(eps^3): halving eps divides the error by 8. A missing or wrong quadratic term leaves an
// O(eps^2) error (ratio 4), which the tests reject; the linear FFR option (secondOrder = false)
// is shown to give exactly that ratio 4.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "ReducedBeamImpl.h"
#include "TestBeams.h"
#include "TestQuadrature.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

// ---------------------------------------------------------------------------------------------
// Rotations (our own implementations, independent of the library).

Matrix3d skewMatrix(const Vector3d& a) {
    Matrix3d S;
    S << 0, -a(2), a(1), a(2), 0, -a(0), -a(1), a(0), 0;
    return S;
}

/** exp(v~) by Rodrigues' formula. */
Matrix3d rodrigues(const Vector3d& v) {
    const double angle = v.norm();
    const double sinc = angle < 1e-4 ? 1 - angle * angle / 6 : std::sin(angle) / angle;
    const double cosc = angle < 1e-4 ? 0.5 - angle * angle / 24
                                     : (1 - std::cos(angle)) / (angle * angle);
    const Matrix3d V = skewMatrix(v);
    return Matrix3d::Identity() + sinc * V + cosc * V * V;
}

/** Rotation vector of a rotation matrix (inverse of rodrigues for angles < pi). */
Vector3d rotationLog(const Matrix3d& R) {
    const Vector3d sinTimesAxis =
        0.5 * Vector3d(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
    const double s = sinTimesAxis.norm(), angle = std::atan2(s, 0.5 * (R.trace() - 1));
    return (s < 1e-8 ? 1 + angle * angle / 6 : angle / s) * sinTimesAxis;
}

// ---------------------------------------------------------------------------------------------
// Beams.

const double kLength = 1.3;

/** Round-off for O(1) quantities computed in a few dozen operations. Where the model is exact
(quadratic in q, no approximation) results must agree to this; any wrong quadratic term would
be off by 1e-4 or more for the q used. */
const double kRoundOff = 1e-14;

BeamSection tipSection() {  // all values differ from distinctSection()
    BeamSection s;
    s.axialStiffness = 1.7e6;
    s.torsionalStiffness = 1.1e2;
    s.bendingStiffness2 = 0.6e3;
    s.bendingStiffness3 = 2.2e3;
    s.massPerLength = 1.6;
    s.rotaryInertia2 = 1.1e-4;
    s.rotaryInertia3 = 3.0e-4;
    return s;
}

/** L = 1.3: a root segment of 0.5 and a tip segment of 0.8 with different sections. */
BeamDefinition steppedBeam() {
    BeamDefinition def;
    def.segments = {{0.5, test::distinctSection()}, {0.8, tipSection()}};
    return def;
}

ReducedBeam makeBeam(BeamVariant variant, bool secondOrder = true, int normalModes = 3) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 8;
    o.normalModes = normalModes;
    o.variant = variant;
    o.fieldOrder = secondOrder ? 2 : 1;
    return ReducedBeam(steppedBeam(), o);
}

/** Stations: inside the root segment, the segment joint (an element boundary), inside the tip
segment, and the tip. */
const std::vector<double> kStations = {0.37, 0.5, 0.93, kLength};

/** Section offsets (y, z) of material points; generous so that rotation errors show. */
const std::vector<std::pair<double, double>> kOffsets = {{0.15, 0.0}, {0.0, -0.12}, {0.1, 0.08}};

// ---------------------------------------------------------------------------------------------
// Generalized strains from the model's rows.

struct Strains {
    double stretch = 0;                           // e = u'
    Vector3d curvature = Vector3d::Zero();        // k = (phi', -w'', v'')
};

Strains strainsFromRows(const model::DeformationRows& r, const VectorXd& q) {
    Strains s;
    s.stretch = r.du.dot(q);
    s.curvature = Vector3d(r.dphi.dot(q), -r.ddw.dot(q), r.ddv.dot(q));
    return s;
}

/** First-order kinematics from the rows: axis (x + u, v, w), rotation theta = (phi, -w', v'). */
struct FirstOrderSection {
    Vector3d position;
    Vector3d rotation;
};

FirstOrderSection firstOrderSection(const ReducedBeam& beam, double x, const VectorXd& q) {
    const model::DeformationRows r = beam.getImpl().field.rowsAt(x);
    return {Vector3d(x + r.u.dot(q), r.v.dot(q), r.w.dot(q)),
            Vector3d(r.phi.dot(q), -r.dw.dot(q), r.dv.dot(q))};
}

/** e(x) and k(x) on one element [begin, end]: polynomials of low degree (u, phi linear, v, w
cubic), reproduced exactly by the cubic Lagrange interpolant through four interior samples. The
interpolant is valid on the closed element, including its end, where rowsAt would already
return the next element's (discontinuous) curvature. */
class ElementStrains {
public:
    ElementStrains(double begin, double end, const std::function<Strains(double)>& sample)
        : begin_(begin), end_(end) {
        for (int i = 0; i < 4; ++i) {
            nodes_[i] = begin + kNodes[i] * (end - begin);
            values_[i] = sample(nodes_[i]);
        }
    }
    double begin() const { return begin_; }
    double end() const { return end_; }

    Strains at(double x) const {
        Strains s;
        for (int i = 0; i < 4; ++i) {
            double weight = 1;
            for (int j = 0; j < 4; ++j)
                if (j != i) weight *= (x - nodes_[j]) / (nodes_[i] - nodes_[j]);
            s.stretch += weight * values_[i].stretch;
            s.curvature += weight * values_[i].curvature;
        }
        return s;
    }

private:
    static constexpr double kNodes[4] = {0.1, 0.37, 0.63, 0.9};
    double begin_, end_;
    double nodes_[4];
    Strains values_[4];
};

std::vector<ElementStrains> strainsAlongBeam(const ReducedBeam& beam, const VectorXd& q) {
    const model::FiniteElementMesh& mesh = beam.getImpl().mesh;
    const model::SecondOrderField& field = beam.getImpl().field;
    std::vector<ElementStrains> pieces;
    const int elements = mesh.getNumElements();
    for (int e = 0; e < elements; ++e) {
        const double begin = mesh.getElementStart(e);
        const double end = e + 1 < elements ? mesh.getElementStart(e + 1) : beam.getLength();
        pieces.emplace_back(begin, end,
                            [&](double x) { return strainsFromRows(field.rowsAt(x), q); });
    }
    return pieces;
}

// ---------------------------------------------------------------------------------------------
// The exact kinematics, by classical RK4 per element.

struct ExactSection {
    Vector3d position = Vector3d::Zero();
    Matrix3d rotation = Matrix3d::Identity();
};

ExactSection exactKinematicsRate(const ExactSection& s, const Strains& k) {
    ExactSection rate;
    rate.position = (1 + k.stretch) * s.rotation.col(0);
    rate.rotation = (1 + k.stretch) * s.rotation * skewMatrix(k.curvature);
    return rate;
}

ExactSection stepped(const ExactSection& s, const ExactSection& rate, double h) {
    ExactSection out;
    out.position = s.position + h * rate.position;
    out.rotation = s.rotation + h * rate.rotation;
    return out;
}

/** Exact section at x, integrating from the clamped root with `steps` RK4 steps per element. */
ExactSection integrateExactKinematics(const std::vector<ElementStrains>& pieces, double x,
                                      int steps = 200) {
    ExactSection s;
    for (const ElementStrains& piece : pieces) {
        const double a = piece.begin(), b = std::min(piece.end(), x);
        if (b <= a) break;
        const double h = (b - a) / steps;
        for (int i = 0; i < steps; ++i) {
            const double t = a + i * h;
            const ExactSection k1 = exactKinematicsRate(s, piece.at(t));
            const ExactSection k2 = exactKinematicsRate(stepped(s, k1, h / 2), piece.at(t + h / 2));
            const ExactSection k3 = exactKinematicsRate(stepped(s, k2, h / 2), piece.at(t + h / 2));
            const ExactSection k4 = exactKinematicsRate(stepped(s, k3, h), piece.at(t + h));
            s.position += h / 6 * (k1.position + 2 * k2.position + 2 * k3.position + k4.position);
            s.rotation += h / 6 * (k1.rotation + 2 * k2.rotation + 2 * k3.rotation + k4.rotation);
        }
    }
    return s;
}

ExactSection exactSection(const ReducedBeam& beam, double x, const VectorXd& q) {
    return integrateExactKinematics(strainsAlongBeam(beam, q), x);
}

// ---------------------------------------------------------------------------------------------
// Test directions.

/** A random direction exciting every coordinate, scaled so that the largest first-order
rotation component along the beam is 1 (then q = eps q0 rotates sections by ~eps rad). */
VectorXd excitingDirection(const ReducedBeam& beam, unsigned seed) {
    const VectorXd q0 = test::randomVector(beam.getNumCoordinates(), 1.0, seed);
    double largestRotation = 0;
    for (int i = 0; i <= 64; ++i) {
        const double x = kLength * i / 64;
        largestRotation = std::max(largestRotation,
                                   firstOrderSection(beam, x, q0).rotation.cwiseAbs().maxCoeff());
    }
    return q0 / largestRotation;
}

/** Model minus exact kinematics at one station, and the size of the true second-order effect. */
struct Deviation {
    double position = 0;          // |axis_model - r_exact|
    double rotation = 0;          // ||exp(vartheta~) - R_exact||
    double directionCosines = 0;  // ||R2 - R_exact||
    double materialPoint = 0;     // max over kOffsets |calcMaterialPoint - (r + R (0,y,z))_exact|
    double rotationVector = 0;    // |vartheta - log R_exact|
    double secondOrderPosition = 0;  // |r_exact - first-order axis|: what the quadratic terms
    double secondOrderRotation = 0;  // |log R_exact - theta|          must capture
};

Deviation deviationFromExact(const ReducedBeam& beam, double x, const VectorXd& q) {
    const SectionPose model = beam.calcSectionPose(x, q);
    const ExactSection exact = exactSection(beam, x, q);
    const FirstOrderSection linear = firstOrderSection(beam, x, q);
    Deviation d;
    d.position = (model.position - exact.position).norm();
    d.rotation = (rodrigues(model.rotationVector) - exact.rotation).norm();
    d.directionCosines = (model.directionCosines - exact.rotation).norm();
    d.rotationVector = (model.rotationVector - rotationLog(exact.rotation)).norm();
    for (const auto& [y, z] : kOffsets) {
        const Vector3d exactPoint = exact.position + exact.rotation * Vector3d(0, y, z);
        d.materialPoint = std::max(
            d.materialPoint, (beam.calcMaterialPoint(x, y, z, q) - exactPoint).norm());
    }
    d.secondOrderPosition = (exact.position - linear.position).norm();
    d.secondOrderRotation = (rotationLog(exact.rotation) - linear.rotation).norm();
    return d;
}

/** Ratios err(eps_i) / err(eps_i / 2) must lie in [low, high]. */
void expectRatios(const std::vector<double>& errors, double low, double high,
                  const std::string& what) {
    std::string table;
    for (double e : errors) table += " " + std::to_string(e);
    for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
        const double ratio = errors[i] / errors[i + 1];
        EXPECT_TRUE(ratio >= low && ratio <= high)
            << what << ": error ratio " << ratio << " when eps halves, expected in [" << low
            << ", " << high << "]; errors:" << table;
    }
}

const std::vector<double> kEpsilons = {0.08, 0.04, 0.02, 0.01};

/** Errors of one kind for every eps, at station x. */
std::vector<double> deviations(const ReducedBeam& beam, double x, const VectorXd& q0,
                               double Deviation::*kind) {
    std::vector<double> out;
    for (double eps : kEpsilons) out.push_back(deviationFromExact(beam, x, eps * q0).*kind);
    return out;
}

void printRatios(const char* label, double x, const std::vector<double>& errors) {
    std::printf("  %-34s x=%.2f  err(eps=%.2f)=%.2e  ratios:", label, x, kEpsilons.front(),
                errors.front());
    for (std::size_t i = 0; i + 1 < errors.size(); ++i)
        std::printf(" %.2f", errors[i] / errors[i + 1]);
    std::printf("\n");
}

// =============================================================================================
// 0. The reference itself. Can fail if the RK4 reference is not converged or the strain
//    interpolant does not reproduce the rows, in which case nothing below would mean anything.

TEST(ExactKinematicsReference, ConstantCurvatureMatchesClosedForm) {
    // Constant stretch and curvature: R = exp(x K), r = ∫ exp(t K) dt (1 + e) b1, K = (1+e)k~.
    Strains k;
    k.stretch = 0.03;
    k.curvature = Vector3d(0.4, -0.7, 1.1);
    const std::vector<ElementStrains> pieces = {
        ElementStrains(0, 0.6, [&](double) { return k; }),
        ElementStrains(0.6, 1.5, [&](double) { return k; })};
    const double x = 1.5;
    const ExactSection s = integrateExactKinematics(pieces, x);
    const Vector3d omega = (1 + k.stretch) * k.curvature;
    const double w = omega.norm();
    const Matrix3d W = skewMatrix(omega);
    const Matrix3d integralOfExp = x * Matrix3d::Identity() + (1 - std::cos(w * x)) / (w * w) * W +
                                   (w * x - std::sin(w * x)) / (w * w * w) * W * W;
    // The curvature here is ~20 times the largest in the tests below (RK4 error ~ (k h)^4).
    EXPECT_LT((s.rotation - rodrigues(x * omega)).norm(), 1e-10);
    EXPECT_LT((s.position - (1 + k.stretch) * integralOfExp.col(0)).norm(), 1e-10);
    EXPECT_LT((rotationLog(rodrigues(x * omega)) - x * omega).norm(), 1e-14);
}

TEST(ExactKinematicsReference, ConvergedAndInterpolantReproducesRows) {
    const ReducedBeam beam = makeBeam(BeamVariant::Spatial);
    const VectorXd q = 0.08 * excitingDirection(beam, 11);
    const std::vector<ElementStrains> pieces = strainsAlongBeam(beam, q);
    // The interpolant equals the rows' strains at points other than its samples.
    for (const ElementStrains& p : pieces)
        for (double xi : {0.0, 0.23, 0.5, 0.81}) {
            const double x = p.begin() + xi * (p.end() - p.begin());
            const Strains fromRows = strainsFromRows(beam.getImpl().field.rowsAt(x), q);
            const Strains interpolated = p.at(x);
            EXPECT_NEAR(interpolated.stretch, fromRows.stretch, 1e-13);
            EXPECT_LT((interpolated.curvature - fromRows.curvature).norm(), 1e-12);
        }
    // Doubling the steps changes nothing the tests can see (they resolve eps^3 ~ 1e-6).
    const ExactSection coarse = integrateExactKinematics(pieces, kLength, 100);
    const ExactSection fine = integrateExactKinematics(pieces, kLength, 200);
    EXPECT_LT((coarse.position - fine.position).norm(), 1e-12);
    EXPECT_LT((coarse.rotation - fine.rotation).norm(), 1e-12);
}

// =============================================================================================
// 1. The second-order model against the exact kinematics: error O(eps^3) at interior stations
//    and the tip, for the axis, the rotation vector, the direction cosines and off-axis material
//    points, while the second-order effect itself is O(eps^2) and much larger than the error.
//    Fails if any quadratic term of the field is missing or wrong (error then O(eps^2): ratio 4).

TEST(SecondOrderKinematics, SpatialErrorAgainstExactKinematicsIsThirdOrder) {
    const ReducedBeam beam = makeBeam(BeamVariant::Spatial);
    const VectorXd q0 = excitingDirection(beam, 7);
    ASSERT_TRUE((q0.array() != 0).all());
    std::printf("Spatial, second order:\n");
    for (double x : kStations) {
        SCOPED_TRACE("x = " + std::to_string(x));
        const struct { const char* name; double Deviation::*kind; } kinds[] = {
            {"axis position", &Deviation::position},
            {"rotation exp(vartheta~)", &Deviation::rotation},
            {"direction cosines R2", &Deviation::directionCosines},
            {"rotation vector", &Deviation::rotationVector},
            {"material points off the axis", &Deviation::materialPoint}};
        for (const auto& kind : kinds) {
            const std::vector<double> errors = deviations(beam, x, q0, kind.kind);
            printRatios(kind.name, x, errors);
            expectRatios(errors, 6.5, 9.5, kind.name);
        }
        // The second-order effect is O(eps^2) and the model captures it: at the smallest eps
        // the remaining error is a small fraction of it (a linear model would leave all of it).
        const std::vector<double> secondOrder =
            deviations(beam, x, q0, &Deviation::secondOrderPosition);
        expectRatios(secondOrder, 3.5, 4.5, "second-order position effect");
        const Deviation d = deviationFromExact(beam, x, kEpsilons.back() * q0);
        std::printf("  x=%.2f eps=%.2f: error / second-order effect: position %.1e, rotation "
                    "%.1e\n", x, kEpsilons.back(), d.position / d.secondOrderPosition,
                    d.rotationVector / d.secondOrderRotation);
        EXPECT_LT(d.position, 0.02 * d.secondOrderPosition);
        EXPECT_LT(d.rotationVector, 0.02 * d.secondOrderRotation);
    }
}

// The quadratic coefficients themselves: for an analytic function X(eps) the even part
// (X(eps) + X(-eps))/2 - X(0) is the eps^2 term plus O(eps^4). The model is exactly quadratic,
// so its even part is its quadratic part. Their relative difference must be O(eps^2) (ratio 4)
// and, at eps = 0.01, below 2e-4 (measured: <= 2e-5): the quadratic part of the field is
// checked to 0.02 % of its size, not only its order. The odd part (linear part) must differ
// by O(eps^3) only. Fails for any wrong quadratic coefficient of noticeable size.
TEST(SecondOrderKinematics, QuadraticPartEqualsEvenPartOfExactKinematics) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        const ReducedBeam beam = makeBeam(variant);
        const VectorXd q0 = excitingDirection(beam, 23);
        for (double x : kStations) {
            SCOPED_TRACE("x = " + std::to_string(x) +
                         (variant == BeamVariant::Spatial ? " spatial" : " planar"));
            std::vector<double> relativeErrors, oddErrors;
            for (double eps : {0.02, 0.01}) {
                const ExactSection plus = exactSection(beam, x, eps * q0);
                const ExactSection minus = exactSection(beam, x, -eps * q0);
                const SectionPose modelPlus = beam.calcSectionPose(x, eps * q0);
                const SectionPose modelMinus = beam.calcSectionPose(x, -eps * q0);
                Eigen::Matrix<double, 6, 1> exactEven, modelEven;
                exactEven << 0.5 * (plus.position + minus.position) - Vector3d(x, 0, 0),
                    0.5 * (rotationLog(plus.rotation) + rotationLog(minus.rotation));
                modelEven << 0.5 * (modelPlus.position + modelMinus.position) - Vector3d(x, 0, 0),
                    0.5 * (modelPlus.rotationVector + modelMinus.rotationVector);
                relativeErrors.push_back((modelEven - exactEven).norm() / exactEven.norm());
                // The odd part is the linear part plus O(eps^3).
                const Vector3d exactOdd = 0.5 * (plus.position - minus.position);
                const Vector3d modelOdd = 0.5 * (modelPlus.position - modelMinus.position);
                oddErrors.push_back((exactOdd - modelOdd).norm());
            }
            std::printf("  %s x=%.2f: relative error of the quadratic part %.2e (eps=0.02), "
                        "%.2e (eps=0.01)\n",
                        variant == BeamVariant::Spatial ? "spatial" : "planar ", x,
                        relativeErrors[0], relativeErrors[1]);
            EXPECT_LT(relativeErrors.back(), 2e-4);
            expectRatios(relativeErrors, 3.0, 5.0, "relative error of the quadratic part");
            expectRatios(oddErrors, 6.5, 9.5, "error of the odd (linear) part");
        }
    }
}

// Planar: the rotation angle is exact (vartheta3 = v' + ∫u'v'' is the integral of (1 + e) k3),
// so it must match to round-off; the axis, the direction cosines and the material points are
// third order as in 3D. Fails if u'v'' is missing from vartheta3 (error O(eps^2)) or any
// quadratic term of the planar axis is wrong.
TEST(SecondOrderKinematics, PlanarErrorAgainstExactKinematicsIsThirdOrder) {
    const ReducedBeam beam = makeBeam(BeamVariant::Planar);
    const VectorXd q0 = excitingDirection(beam, 5);
    std::printf("Planar, second order:\n");
    for (double x : kStations) {
        SCOPED_TRACE("x = " + std::to_string(x));
        for (double eps : kEpsilons) {
            const VectorXd q = eps * q0;
            const SectionPose model = beam.calcSectionPose(x, q);
            const ExactSection exact = exactSection(beam, x, q);
            EXPECT_NEAR(model.rotationVector(2),
                        std::atan2(exact.rotation(1, 0), exact.rotation(0, 0)), 1e-13);
            EXPECT_EQ(model.rotationVector.head(2).norm(), 0);
            EXPECT_EQ(model.position(2), 0);
        }
        const struct { const char* name; double Deviation::*kind; } kinds[] = {
            {"axis position", &Deviation::position},
            {"direction cosines R2", &Deviation::directionCosines},
            {"material points off the axis", &Deviation::materialPoint}};
        for (const auto& kind : kinds) {
            const std::vector<double> errors = deviations(beam, x, q0, kind.kind);
            printRatios(kind.name, x, errors);
            expectRatios(errors, 6.5, 9.5, kind.name);
        }
        const Deviation d = deviationFromExact(beam, x, kEpsilons.back() * q0);
        EXPECT_LT(d.position, 0.02 * d.secondOrderPosition);
    }
}

// =============================================================================================
// 2. Foreshortening. A tip transverse displacement alone (normal modes zero) bends the beam in
//    one plane without stretching it; the axis then moves axially by exactly -1/2 ∫0^x v'^2
//    (the model is exactly quadratic, so to round-off), the transverse place is v, and the
//    rotation stays (0, 0, v'). Fails if the -(v'^2 + w'^2)/2 term is wrong or the rows couple.

/** ∫_0^x v'(s)^2 ds by three-point Gauss-Legendre on each element (exact: v'^2 is quartic). */
double integralOfSlopeSquared(const ReducedBeam& beam, const VectorXd& q, double x) {
    const model::FiniteElementMesh& mesh = beam.getImpl().mesh;
    double integral = 0;
    for (int e = 0; e < mesh.getNumElements(); ++e) {
        const double a = mesh.getElementStart(e);
        const double b = std::min(a + mesh.getElementLength(e), x);
        if (b <= a) break;
        for (const test::QuadraturePoint& p : test::gaussLegendre(3, a, b)) {
            const double slope = beam.getImpl().field.rowsAt(p.x).dv.dot(q);
            integral += p.weight * slope * slope;
        }
    }
    return integral;
}

TEST(SecondOrderKinematics, ForeshorteningOfPureBending) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        SCOPED_TRACE(variant == BeamVariant::Spatial ? "spatial" : "planar");
        const ReducedBeam beam = makeBeam(variant);
        VectorXd q = VectorXd::Zero(beam.getNumCoordinates());
        q(1) = 0.21;  // tip v only
        // Only v is excited: u, w, phi vanish along the beam.
        for (int i = 0; i <= 26; ++i) {
            const model::DeformationRows r = beam.getImpl().field.rowsAt(kLength * i / 26);
            EXPECT_LT(std::abs(r.u.dot(q)) + std::abs(r.du.dot(q)), 1e-14);
            EXPECT_LT(std::abs(r.w.dot(q)) + std::abs(r.dw.dot(q)) + std::abs(r.phi.dot(q)), 1e-14);
        }
        for (double x : {0.2, 0.5, 0.77, kLength}) {
            const double shortening = 0.5 * integralOfSlopeSquared(beam, q, x);
            const SectionPose pose = beam.calcSectionPose(x, q);
            const model::DeformationRows r = beam.getImpl().field.rowsAt(x);
            EXPECT_GT(shortening, 1e-4);
            EXPECT_NEAR(pose.position(0) - x, -shortening, 1e-14) << "x = " << x;
            EXPECT_NEAR(pose.position(1), r.v.dot(q), kRoundOff);
            EXPECT_NEAR(pose.position(2), 0, kRoundOff);
            EXPECT_LT((pose.rotationVector - Vector3d(0, 0, r.dv.dot(q))).norm(), kRoundOff);
        }
        const VectorXd tip = beam.calcTipPose(q);
        EXPECT_NEAR(tip(0), -0.5 * integralOfSlopeSquared(beam, q, kLength), 1e-14);
        EXPECT_NEAR(tip(1), q(1), kRoundOff);
    }
}

// =============================================================================================
// 3. Orthogonality to second order: R2 = I + vartheta~ + theta~theta~/2 deviates from I by
//    O(eps) but from orthogonality only by O(eps^3). Fails if the theta~theta~/2 term is missing
//    or has the wrong sign or factor (R2^T R2 - I would then be O(eps^2)).

TEST(SecondOrderKinematics, DirectionCosinesOrthogonalToSecondOrder) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        SCOPED_TRACE(variant == BeamVariant::Spatial ? "spatial" : "planar");
        const ReducedBeam beam = makeBeam(variant);
        const VectorXd q0 = excitingDirection(beam, 3);
        EXPECT_EQ((beam.calcSectionPose(0, q0).directionCosines - Matrix3d::Identity()).norm(), 0);
        for (double x : kStations) {
            SCOPED_TRACE("x = " + std::to_string(x));
            std::vector<double> nonOrthogonality, rotation;
            double withoutQuadraticTerm = 0;  // ||(I + vartheta~)^T (I + vartheta~) - I|| ~ eps^2
            for (double eps : kEpsilons) {
                const SectionPose pose = beam.calcSectionPose(x, eps * q0);
                const Matrix3d& R = pose.directionCosines;
                nonOrthogonality.push_back((R.transpose() * R - Matrix3d::Identity()).norm());
                rotation.push_back((R - Matrix3d::Identity()).norm());
                const Matrix3d V = skewMatrix(pose.rotationVector);
                withoutQuadraticTerm = (V.transpose() * V).norm();
            }
            // ||R2 - I|| has an eps^2 part too (vartheta's), visible at the largest eps.
            expectRatios(rotation, 1.6, 2.4, "||R2 - I|| (eps)");
            expectRatios(nonOrthogonality, 6.5, 1e9, "||R2^T R2 - I|| (eps^3 or higher)");
            EXPECT_LT(nonOrthogonality.back(), 0.2 * withoutQuadraticTerm);
        }
    }
}

// =============================================================================================
// 4. The tip pose is the field at x = L: translation = axis(L) - (L,0,0), rotation = vartheta(L)
//    (Spatial) or vartheta_3(L) (Planar), material points = axis + R2 (0,y,z), and its linear part
//    is exactly the boundary coordinates. Fails if TipPoseMap picks wrong components or the
//    material point field disagrees with the section pose.

TEST(SecondOrderKinematics, TipPoseConsistentWithFieldAtTip) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        SCOPED_TRACE(variant == BeamVariant::Spatial ? "spatial" : "planar");
        const ReducedBeam beam = makeBeam(variant);
        const int n = beam.getNumCoordinates(), nb = beam.getNumBoundaryCoordinates();
        const VectorXd q = 0.15 * excitingDirection(beam, 19);
        const SectionPose tip = beam.calcSectionPose(kLength, q);
        const VectorXd pose = beam.calcTipPose(q);
        const Vector3d translation = tip.position - Vector3d(kLength, 0, 0);
        if (variant == BeamVariant::Spatial) {
            ASSERT_EQ(nb, 6);
            EXPECT_LT((pose.head(3) - translation).norm(), kRoundOff);
            EXPECT_LT((pose.tail(3) - tip.rotationVector).norm(), kRoundOff);
        } else {
            ASSERT_EQ(nb, 3);
            EXPECT_LT((pose.head(2) - translation.head(2)).norm(), kRoundOff);
            EXPECT_NEAR(pose(2), tip.rotationVector(2), kRoundOff);
        }
        for (double x : {0.37, kLength}) {
            const SectionPose section = beam.calcSectionPose(x, q);
            for (const auto& [y, z] : kOffsets)
                EXPECT_LT((beam.calcMaterialPoint(x, y, z, q) -
                           (section.position + section.directionCosines * Vector3d(0, y, z)))
                              .norm(),
                          kRoundOff);
        }
        // Linear part = boundary coordinates; the rest is purely quadratic.
        MatrixXd identityThenZero = MatrixXd::Zero(nb, n);
        identityThenZero.leftCols(nb).setIdentity();
        // (Round-off only: the tip's shape functions are evaluated at xi = (L - start) / h.)
        EXPECT_LT((beam.calcTipPoseJacobian(VectorXd::Zero(n)) - identityThenZero).norm(), 1e-13);
        EXPECT_EQ(beam.calcTipPose(VectorXd::Zero(n)).norm(), 0);
        const VectorXd h = pose - q.head(nb);
        const VectorXd hScaled = beam.calcTipPose(0.3 * q) - 0.3 * q.head(nb);
        EXPECT_LT((hScaled - 0.09 * h).norm(), kRoundOff);
        EXPECT_GT(h.norm(), 1e-3);
    }
}

// =============================================================================================
// 5. Derivatives of the tip pose. P is quadratic, so central differences are exact up to
//    round-off and the tolerances are tight. Also P_j(q) = q_j + 1/2 q^T H_j q exactly. Fails if
//    the Jacobian misses the factor 2 or the Hessian is not the second derivative.

TEST(SecondOrderKinematics, TipPoseDerivativesMatchFiniteDifferences) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        SCOPED_TRACE(variant == BeamVariant::Spatial ? "spatial" : "planar");
        const ReducedBeam beam = makeBeam(variant);
        const int n = beam.getNumCoordinates(), nb = beam.getNumBoundaryCoordinates();
        const VectorXd q = 0.2 * excitingDirection(beam, 29);
        const double step = 1e-3;
        const MatrixXd J = beam.calcTipPoseJacobian(q);
        ASSERT_EQ(J.rows(), nb);
        ASSERT_EQ(J.cols(), n);
        double hessianScale = 0;
        for (int j = 0; j < nb; ++j)
            hessianScale = std::max(hessianScale, beam.getTipPoseHessian(j).cwiseAbs().maxCoeff());
        ASSERT_GT(hessianScale, 0);
        for (int i = 0; i < n; ++i) {
            VectorXd dq = VectorXd::Zero(n);
            dq(i) = step;
            const VectorXd column =
                (beam.calcTipPose(q + dq) - beam.calcTipPose(q - dq)) / (2 * step);
            EXPECT_LT((J.col(i) - column).norm(), 1e-11 * (1 + J.col(i).norm())) << "column " << i;
            const MatrixXd dJ =
                (beam.calcTipPoseJacobian(q + dq) - beam.calcTipPoseJacobian(q - dq)) / (2 * step);
            for (int j = 0; j < nb; ++j)
                EXPECT_LT((beam.getTipPoseHessian(j).col(i) - dJ.row(j).transpose()).norm(),
                          1e-11 * hessianScale)
                    << "H_" << j << " column " << i;
        }
        for (int j = 0; j < nb; ++j) {
            const MatrixXd H = beam.getTipPoseHessian(j);
            EXPECT_LT((H - H.transpose()).norm(), 1e-14 * hessianScale);
            EXPECT_NEAR(beam.calcTipPose(q)(j), q(j) + 0.5 * q.dot(H * q), kRoundOff);
        }
    }
}

TEST(SecondOrderKinematics, SectionPoseJacobianMatchesFiniteDifferences) {
    // The pose is quadratic in q, so central differences are exact up to round-off.
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        SCOPED_TRACE(variant == BeamVariant::Spatial ? "spatial" : "planar");
        const ReducedBeam beam = makeBeam(variant);
        const int n = beam.getNumCoordinates();
        const VectorXd q = 0.2 * excitingDirection(beam, 31);
        const double step = 1e-3;
        for (double x : {0.0, 0.37 * beam.getLength(), beam.getLength()}) {
            const Eigen::Matrix<double, 6, Eigen::Dynamic> J = beam.calcSectionPoseJacobian(x, q);
            ASSERT_EQ(J.cols(), n);
            const auto pose = [&](const VectorXd& at) {
                const SectionPose p = beam.calcSectionPose(x, at);
                Eigen::Matrix<double, 6, 1> v;
                v << p.rotationVector, p.position;
                return v;
            };
            for (int i = 0; i < n; ++i) {
                VectorXd dq = VectorXd::Zero(n);
                dq(i) = step;
                const Eigen::Matrix<double, 6, 1> column = (pose(q + dq) - pose(q - dq)) / (2 * step);
                EXPECT_LT((J.col(i) - column).norm(), 1e-11 * (1 + column.norm()))
                    << "x " << x << " column " << i;
            }
        }
        EXPECT_THROW(beam.calcSectionPoseJacobian(-0.1, q), std::invalid_argument);
        EXPECT_THROW(beam.calcSectionPoseJacobian(0.5, VectorXd::Zero(n + 1)), std::invalid_argument);
    }
}

// =============================================================================================
// 6. The inverse map: solveBoundaryCoordinates recovers the boundary coordinates from the tip
//    pose and the normal modes. Fails if Newton converges to the wrong root or stops early.

TEST(SecondOrderKinematics, SolveBoundaryCoordinatesInvertsTipPose) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        SCOPED_TRACE(variant == BeamVariant::Spatial ? "spatial" : "planar");
        const ReducedBeam beam = makeBeam(variant);
        const int nb = beam.getNumBoundaryCoordinates(), k = beam.getNumNormalModes();
        for (unsigned seed : {31u, 37u, 41u})
            for (double size : {0.05, 0.2}) {
                const VectorXd q = size * excitingDirection(beam, seed);
                const VectorXd pose = beam.calcTipPose(q);
                ASSERT_GT((pose - q.head(nb)).norm(), 1e-3 * size * size);  // nonlinear
                const VectorXd qb = beam.solveBoundaryCoordinates(pose, q.tail(k));
                EXPECT_LT((qb - q.head(nb)).norm(), 1e-12 * q.head(nb).norm())
                    << "seed " << seed << ", size " << size;
            }
    }
}

// =============================================================================================
// 7. The linear FFR option: every quadratic term dropped. The tip pose is exactly the boundary
//    coordinates and the error against the exact kinematics is only O(eps^2) (ratio 4), the
//    order that the second-order terms raise to 3. Fails if the option leaves quadratic terms
//    in, or if the comparison above could not tell second order from first.

TEST(LinearFieldOption, TipPoseLinearAndErrorSecondOrder) {
    for (BeamVariant variant : {BeamVariant::Spatial, BeamVariant::Planar}) {
        SCOPED_TRACE(variant == BeamVariant::Spatial ? "spatial" : "planar");
        const ReducedBeam beam = makeBeam(variant, false);
        const int nb = beam.getNumBoundaryCoordinates();
        const VectorXd q0 = excitingDirection(beam, 7);
        const VectorXd q = 0.3 * q0;
        EXPECT_LT((beam.calcTipPose(q) - q.head(nb)).norm(), kRoundOff);
        for (int j = 0; j < nb; ++j) EXPECT_EQ(beam.getTipPoseHessian(j).norm(), 0);
        // The whole field is the linear S q: axis (x + u, v, w), R = I + theta~.
        for (double x : kStations) {
            const SectionPose pose = beam.calcSectionPose(x, q);
            const FirstOrderSection linear = firstOrderSection(beam, x, q);
            EXPECT_LT((pose.position - linear.position).norm(), kRoundOff);
            EXPECT_LT((pose.rotationVector - linear.rotation).norm(), kRoundOff);
            EXPECT_LT((pose.directionCosines - Matrix3d::Identity() - skewMatrix(linear.rotation))
                          .norm(),
                      kRoundOff);
            for (const auto& [y, z] : kOffsets)
                EXPECT_LT((beam.calcMaterialPoint(x, y, z, q) -
                           (linear.position + Vector3d(0, y, z) +
                            linear.rotation.cross(Vector3d(0, y, z))))
                              .norm(),
                          kRoundOff);
        }
        std::printf("%s, linear FFR:\n", variant == BeamVariant::Spatial ? "Spatial" : "Planar");
        for (double x : kStations) {
            SCOPED_TRACE("x = " + std::to_string(x));
            const std::vector<double> position = deviations(beam, x, q0, &Deviation::position);
            const std::vector<double> point = deviations(beam, x, q0, &Deviation::materialPoint);
            printRatios("axis position", x, position);
            expectRatios(position, 3.3, 4.8, "linear FFR axis position");
            expectRatios(point, 3.3, 4.8, "linear FFR material points");
            const std::vector<double> rotation =
                deviations(beam, x, q0, &Deviation::rotationVector);
            printRatios("rotation vector", x, rotation);
            expectRatios(rotation, 3.3, 4.8, "linear FFR rotation vector");
        }
    }
}

}  // namespace
}  // namespace flexbeam
