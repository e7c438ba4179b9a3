// Blade sections (docs/theory.md §10): twisted principal axes, the mass centroid off the axis,
// properties varying linearly between stations, and the station table.
//  - the section's moments and bending tensor in the reference axes against point-by-point
//    integration of a turned, offset rectangle and against turning the curvature instead;
//  - the finite elements' mass and stiffness quadratic forms against brute-force integrals of
//    the linear field over such sections;
//  - a pretwisted, tapered cantilever's static tip deflection under a tip force against the
//    unit-load integral, and its natural frequencies against an independent Ritz solution
//    (Legendre polynomials for the curvatures); both converge under mesh refinement;
//  - stations, interpolation, splitting into pieces, and the table's errors, which name the
//    line and the column.
// (The inertia invariants of such sections are checked against brute force in
// test_invariants.)

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "FiniteElementMesh.h"
#include "ModalAnalysis.h"
#include "ReferenceSection.h"
#include "TestBeams.h"
#include "TestQuadrature.h"
#include "flexbeam/BeamStationTable.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

using test::gaussLegendre;
using test::QuadraturePoint;

const double kPi = 3.14159265358979323846;

/** A section with everything §10 adds: twist, offsets, distinct principal inertias. */
BeamSection bladeSection() {
    BeamSection s = test::distinctSection();
    s.twist = 0.6, s.centroidOffset2 = 0.011, s.centroidOffset3 = -0.004;
    return s;
}

/** Equivalent rectangle of a section (centroidal principal inertias), its points placed in
(y, z) by turning them by the twist about the offset centroid: the brute force's own geometry. */
template <class F>
void forEachSectionPoint(const BeamSection& s, F f) {
    const double b = std::sqrt(12 * s.rotaryInertia3 / s.massPerLength);
    const double h = std::sqrt(12 * s.rotaryInertia2 / s.massPerLength);
    const double density = s.massPerLength / (b * h);
    const double c = std::cos(s.twist), sn = std::sin(s.twist);
    for (const QuadraturePoint& eta : gaussLegendre(3, -b / 2, b / 2))
        for (const QuadraturePoint& zeta : gaussLegendre(3, -h / 2, h / 2)) {
            const double p = eta.x + s.centroidOffset2, r = zeta.x + s.centroidOffset3;
            f(c * p - sn * r, sn * p + c * r, density * eta.weight * zeta.weight);
        }
}

TEST(BladeSections, ReferenceMomentsAreThoseOfTheTurnedOffsetSection) {
    const BeamSection s = bladeSection();
    const model::ReferenceSection r = model::toReferenceAxes(s);
    double m = 0, y1 = 0, z1 = 0, yy = 0, zz = 0, yz = 0;
    forEachSectionPoint(s, [&](double y, double z, double dm) {
        m += dm, y1 += dm * y, z1 += dm * z, yy += dm * y * y, zz += dm * z * z, yz += dm * y * z;
    });
    EXPECT_NEAR(r.massPerLength, m, 1e-14 * m);
    EXPECT_NEAR(r.firstMomentY, y1, 1e-15);
    EXPECT_NEAR(r.firstMomentZ, z1, 1e-15);
    EXPECT_NEAR(r.secondMomentYY, yy, 1e-17);
    EXPECT_NEAR(r.secondMomentZZ, zz, 1e-17);
    EXPECT_NEAR(r.secondMomentYZ, yz, 1e-17);
    EXPECT_GT(std::abs(yz), 1e-5);  // the twist and the offsets do make it nonzero

    // Bending: the energy of a curvature kappa (about b2, b3) is that of its principal
    // components, kappa_p = (c k2 + s k3, -s k2 + c k3).
    const double c = std::cos(s.twist), sn = std::sin(s.twist);
    for (const Eigen::Vector2d& kappa : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1),
                                         Eigen::Vector2d(0.3, -0.7)}) {
        const double p2 = c * kappa(0) + sn * kappa(1), p3 = -sn * kappa(0) + c * kappa(1);
        const double principal = s.bendingStiffness2 * p2 * p2 + s.bendingStiffness3 * p3 * p3;
        EXPECT_NEAR(kappa.dot(r.bendingStiffness * kappa), principal, 1e-12 * principal);
    }
}

/** Rows of the FE field over the free dofs at x (the mesh's element rows scattered). */
model::DeformationRows globalRows(const model::FiniteElementMesh& mesh, double x) {
    const int e = mesh.findElement(x), N = mesh.getNumFreeDofs();
    const model::DeformationRows local = mesh.evaluateLocal(e, x);
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(local.u.size(), N);
    for (int i = 0; i < T.rows(); ++i)
        if (mesh.getGlobalDof(e, i) >= 0) T(i, mesh.getGlobalDof(e, i)) = 1;
    return local.transformed(T);
}

TEST(BladeSections, FiniteElementMassAndStiffnessMatchBruteForce) {
    // Twist and offsets constant per segment, the second tapered: polynomial integrands, so
    // both sides are exact and may differ by round-off only.
    BeamSection tipEnd = bladeSection();
    tipEnd.massPerLength *= 0.5, tipEnd.rotaryInertia2 *= 0.4, tipEnd.rotaryInertia3 *= 0.6;
    tipEnd.bendingStiffness2 *= 0.3, tipEnd.bendingStiffness3 *= 0.7;
    tipEnd.axialStiffness *= 0.8, tipEnd.torsionalStiffness *= 0.5;
    BeamDefinition beam;
    beam.segments.push_back({0.5, bladeSection()});
    beam.segments.push_back({0.7, bladeSection(), tipEnd});
    const model::FiniteElementMesh mesh(beam, 6, BeamVariant::Spatial);
    const Eigen::VectorXd q = test::randomVector(mesh.getNumFreeDofs(), 0.1, 77);

    double kinetic = 0, strain = 0;
    std::vector<double> breaks;
    for (int e = 0; e < mesh.getNumElements(); ++e) breaks.push_back(mesh.getElementStart(e));
    breaks.push_back(mesh.getLength());
    for (std::size_t e = 0; e + 1 < breaks.size(); ++e)
        for (const QuadraturePoint& p : gaussLegendre(8, breaks[e], breaks[e + 1])) {
            const model::DeformationRows r = globalRows(mesh, p.x);
            const BeamSection s = beam.sectionAt(p.x);
            const double u = r.u.dot(q), v = r.v.dot(q), w = r.w.dot(q), phi = r.phi.dot(q);
            const double dv = r.dv.dot(q), dw = r.dw.dot(q);
            forEachSectionPoint(s, [&](double y, double z, double dm) {
                const Eigen::Vector3d S(u - y * dv - z * dw, v - z * phi, w + y * phi);
                kinetic += p.weight * dm * S.squaredNorm();
            });
            const double c = std::cos(s.twist), sn = std::sin(s.twist);
            const double k2 = -r.ddw.dot(q), k3 = r.ddv.dot(q);
            const double p2 = c * k2 + sn * k3, p3 = -sn * k2 + c * k3;
            strain += p.weight * (s.axialStiffness * std::pow(r.du.dot(q), 2) +
                                  s.torsionalStiffness * std::pow(r.dphi.dot(q), 2) +
                                  s.bendingStiffness2 * p2 * p2 + s.bendingStiffness3 * p3 * p3);
        }
    EXPECT_NEAR(q.dot(mesh.getMassMatrix() * q), kinetic, 1e-12 * kinetic);
    EXPECT_NEAR(q.dot(mesh.getStiffnessMatrix() * q), strain, 1e-12 * strain);
}

// ---------------------------------------------------------------------------------------------
// A pretwisted, tapered cantilever: twist 0 -> 70 deg, EI2 1 -> 0.4, EI3 6 -> 2.5, rho A
// 1 -> 0.6 over L = 1 (unit-free numbers). Rotary inertias are a trace (1e-9): the references
// below are Euler-Bernoulli without them.

const double kTwistTip = 70 * kPi / 180;

BeamSection taperedAt(double t) {  // t = x / L
    BeamSection s;
    s.axialStiffness = 1e5, s.torsionalStiffness = 1.0;
    s.bendingStiffness2 = 1 - 0.6 * t, s.bendingStiffness3 = 6 - 3.5 * t;
    s.massPerLength = 1 - 0.4 * t;
    s.rotaryInertia2 = s.rotaryInertia3 = 1e-9;
    s.twist = kTwistTip * t;
    return s;
}

BeamDefinition pretwistedTaperedBeam() {
    return BeamDefinition::fromStations({{0.0, taperedAt(0)}, {1.0, taperedAt(1)}});
}

/** The bending compliance D^-1 at x, from the principal stiffnesses turned by the twist (the
test's own geometry). */
Eigen::Matrix2d complianceAt(double x) {
    const BeamSection s = taperedAt(x);
    const double c = std::cos(s.twist), sn = std::sin(s.twist);
    Eigen::Matrix2d R;
    R << c, -sn, sn, c;
    return R * Eigen::Vector2d(1 / s.bendingStiffness2, 1 / s.bendingStiffness3).asDiagonal() *
           R.transpose();
}

TEST(BladeSections, PretwistedTaperedTipDeflectionIsTheUnitLoadIntegral) {
    // Tip force F along b2: M(x) = (L - x) b1 x F, so (M2, M3) = (0, (L - x) F); the curvature
    // (kappa2, kappa3) = D^-1 M, v'' = kappa3, w'' = -kappa2, and v(L) = ∫(L - x) v'' dx.
    double v = 0, w = 0;
    for (const QuadraturePoint& p : gaussLegendre(40, 0, 1)) {
        const Eigen::Vector2d kappa = complianceAt(p.x) * Eigen::Vector2d(0, 1 - p.x);
        v += p.weight * (1 - p.x) * kappa(1);
        w -= p.weight * (1 - p.x) * kappa(0);
    }
    ASSERT_GT(std::abs(w), 0.1 * std::abs(v));  // the twist couples the planes strongly
    double previousError = 0;
    for (int elements : {8, 16, 32}) {
        ReductionOptions o = ReductionOptions::paper();
        o.elements = elements, o.normalModes = 2;
        const ReducedBeam beam(pretwistedTaperedBeam(), o);
        Eigen::VectorXd Q = Eigen::VectorXd::Zero(beam.getNumCoordinates());
        Q(1) = 1;  // F2 on the tip's v
        const Eigen::VectorXd q = beam.getStiffnessMatrix().ldlt().solve(Q);
        const double error = std::max(std::abs(q(1) / v - 1), std::abs(q(2) / w - 1));
        if (elements == 32) {
            EXPECT_LT(error, 1e-6);
        }
        if (previousError > 0) {
            EXPECT_LT(error, previousError / 3) << elements << " elements";
        }
        previousError = error;
    }
}

/** The lowest bending frequencies of the pretwisted, tapered cantilever by Ritz: v'' and w''
are each expanded in shifted Legendre polynomials P_k(2x - 1), k < n, so that v = ∫_0^x (x - t)
v''(t) dt meets the clamp; K = ∫ kappa^T D kappa, M = ∫ rho A (v^2 + w^2). */
Eigen::VectorXd ritzFrequencies(int n) {
    const std::vector<QuadraturePoint> rule = gaussLegendre(40, 0, 1);
    const auto legendre = [](int k, double t) {
        double previous = 1, value = t;
        if (k == 0) return 1.0;
        for (int j = 2; j <= k; ++j) {
            const double next = ((2 * j - 1) * t * value - (j - 1) * previous) / j;
            previous = value, value = next;
        }
        return value;
    };
    // Unknowns (a_k for v'', b_k for w''), 2n of them.
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * n, 2 * n), M = K;
    for (const QuadraturePoint& p : rule) {
        Eigen::VectorXd psi(n), phi(n);  // psi_k = P_k(2x - 1); phi_k = ∫_0^x (x - t) psi_k
        for (int k = 0; k < n; ++k) {
            psi(k) = legendre(k, 2 * p.x - 1);
            phi(k) = 0;
            for (const QuadraturePoint& t : gaussLegendre(n + 2, 0, p.x))
                phi(k) += t.weight * (p.x - t.x) * legendre(k, 2 * t.x - 1);
        }
        // kappa = (kappa2, kappa3) = (-w'', v'') = C a with C rows over (a, b).
        Eigen::MatrixXd C = Eigen::MatrixXd::Zero(2, 2 * n);
        C.block(0, n, 1, n) = -psi.transpose();
        C.block(1, 0, 1, n) = psi.transpose();
        K += p.weight * C.transpose() * complianceAt(p.x).inverse() * C;
        Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(2, 2 * n);  // (v, w)
        Y.block(0, 0, 1, n) = phi.transpose();
        Y.block(1, n, 1, n) = phi.transpose();
        M += p.weight * taperedAt(p.x).massPerLength * Y.transpose() * Y;
    }
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(K, M);
    return solver.eigenvalues().cwiseSqrt();
}

TEST(BladeSections, PretwistedTaperedFrequenciesMatchAnIndependentRitzSolution) {
    const Eigen::VectorXd ritz = ritzFrequencies(14);
    // The Ritz solution has converged (14 against 12 polynomials per plane).
    const Eigen::VectorXd coarser = ritzFrequencies(12);
    for (int i = 0; i < 4; ++i) ASSERT_NEAR(coarser(i) / ritz(i), 1, 1e-9) << i;
    // The finite-element model the reduction starts from converges to it.
    double previousError = 0;
    Eigen::VectorXd previous;
    for (int elements : {8, 16, 32}) {
        const model::FiniteElementMesh mesh(pretwistedTaperedBeam(), elements, BeamVariant::Spatial);
        // The lowest are bending: axial sits near (pi / 2) sqrt(EA / rho A) ~ 500 rad/s, torsion
        // near (pi / 2) sqrt(GJ / 2e-9) ~ 3.5e4 rad/s.
        const Eigen::VectorXd fe =
            model::lowestModes(mesh.getMassMatrix(), mesh.getStiffnessMatrix(), 4, "test").frequencies;
        double error = 0;
        for (int i = 0; i < 4; ++i) error = std::max(error, std::abs(fe(i) / ritz(i) - 1));
        if (previousError > 0) {
            EXPECT_LT(error, previousError / 8) << elements << " elements";  // O(h^4)
        }
        if (elements == 32) {
            // Richardson's extrapolation of the O(h^4) error from 16 and 32 elements lands on
            // the Ritz value: the limit of the finite elements is the same beam.
            for (int i = 0; i < 4; ++i) {
                const double limit = fe(i) + (fe(i) - previous(i)) / 15;
                EXPECT_NEAR(limit / ritz(i), 1, 1e-7) << "mode " << i;
            }
        }
        previousError = error, previous = fe;
    }
    // The reduced model: Craig-Bampton with 16 modes (8 per bending plane) on 16 elements.
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 16, o.normalModes = 16, o.axial = AxialModel::Inextensible;
    const Eigen::VectorXd reduced = ReducedBeam(pretwistedTaperedBeam(), o).calcClampedFrequencies(4);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(reduced(i) / ritz(i), 1, 1e-4) << "mode " << i;
}

// ---------------------------------------------------------------------------------------------
// Stations and the table.

TEST(BladeSections, StationsInterpolateEveryPropertyLinearly) {
    BeamSection root = bladeSection(), tip = bladeSection();
    tip.massPerLength = 1.0, tip.twist = -0.2, tip.centroidOffset3 = 0.02;
    const BeamDefinition beam = BeamDefinition::fromStations({{0.0, root}, {2.0, tip}});
    ASSERT_EQ(beam.segments.size(), 1u);
    const BeamSection mid = beam.sectionAt(0.5);  // a quarter of the way
    EXPECT_DOUBLE_EQ(mid.massPerLength, root.massPerLength + 0.25 * (1.0 - root.massPerLength));
    EXPECT_DOUBLE_EQ(mid.twist, root.twist + 0.25 * (-0.2 - root.twist));
    EXPECT_DOUBLE_EQ(mid.centroidOffset3, root.centroidOffset3 + 0.25 * (0.02 - root.centroidOffset3));
    EXPECT_DOUBLE_EQ(beam.sectionAt(2.0).twist, -0.2);
    // Split into pieces, the properties stay continuous and linear.
    const std::vector<BeamDefinition> pieces = beam.splitIntoEqualPieces(4);
    EXPECT_DOUBLE_EQ(pieces[1].segments[0].section.twist, beam.sectionAt(0.5).twist);
    EXPECT_DOUBLE_EQ(pieces[1].segments[0].endSection->twist, beam.sectionAt(1.0).twist);
    EXPECT_NEAR(pieces[1].sectionAt(0.25).massPerLength, beam.sectionAt(0.75).massPerLength, 1e-15);

    EXPECT_THROW(BeamDefinition::fromStations({{0.0, root}}), std::invalid_argument);
    EXPECT_THROW(BeamDefinition::fromStations({{0.1, root}, {1.0, tip}}), std::invalid_argument);
    EXPECT_THROW(BeamDefinition::fromStations({{0.0, root}, {1.0, tip}, {1.0, tip}}),
                 std::invalid_argument);
    BeamSection bad = tip;
    bad.twist = std::nan("");
    EXPECT_THROW(BeamDefinition::fromStations({{0.0, root}, {1.0, bad}}), std::invalid_argument);
    // A planar beam cannot be twisted.
    ReductionOptions planar = ReductionOptions::paper();
    planar.variant = BeamVariant::Planar;
    EXPECT_THROW(ReducedBeam(beam, planar), std::invalid_argument);
}

const char* kTable =
    "# a made-up blade: two stations\n"
    "x, axialStiffness, torsionalStiffness, bendingStiffness2, bendingStiffness3, "
    "massPerLength, rotaryInertia2, rotaryInertia3, twistDegrees, centroidOffset2\n"
    "0.0, 1e8, 2e4, 3e4, 9e5, 12, 0.001, 0.02, 10, 0.01\n"
    "\n"
    "2.5, 5e7, 1e4, 1e4, 3e5,  6, 0.0005, 0.01, -5, 0.0\n";

std::string tableWith(const std::string& header, const std::string& rows) {
    return "x,axialStiffness,torsionalStiffness,bendingStiffness2,bendingStiffness3,"
           "massPerLength" + header + "\n" + rows;
}

std::string errorOf(const std::string& table) { return test::stationTableError(table); }

TEST(BladeSections, StationTableIsRead) {
    std::istringstream in(kTable);
    const std::vector<BeamStation> stations = readBeamStationTable(in, "blade.csv");
    ASSERT_EQ(stations.size(), 2u);
    EXPECT_EQ(stations[1].x, 2.5);
    EXPECT_EQ(stations[0].section.bendingStiffness3, 9e5);
    EXPECT_NEAR(stations[0].section.twist, 10 * kPi / 180, 1e-15);
    EXPECT_EQ(stations[0].section.centroidOffset2, 0.01);
    EXPECT_EQ(stations[1].section.centroidOffset3, 0.0);  // optional column left out
    const BeamDefinition beam = BeamDefinition::fromStations(stations);
    EXPECT_DOUBLE_EQ(beam.getLength(), 2.5);
}

TEST(BladeSections, StationTableErrorsNameTheLineAndTheColumn) {
    const auto expectError = [](const std::string& table, const std::vector<std::string>& parts) {
        const std::string message = errorOf(table);
        for (const std::string& part : parts)
            EXPECT_NE(message.find(part), std::string::npos)
                << "\"" << message << "\" should name \"" << part << "\"";
    };
    const std::string good = "0,1,1,1,1,1\n1,1,1,1,1,1\n";
    expectError("", {"blade.csv", "no header"});
    expectError(tableWith(",chord", good), {"line 1", "unknown column \"chord\""});
    expectError("x,axialStiffness\n0,1\n1,1\n", {"line 1", "torsionalStiffness", "missing"});
    expectError(tableWith(",twist,twistDegrees", "0,1,1,1,1,1,0,0\n"), {"twist", "not both"});
    expectError(tableWith("", "0,1,1,1,1,1\n1,1,1,1,1\n"), {"line 3", "expected 6 fields"});
    expectError(tableWith("", "0,1,1,1,1,1\n1,1,1,abc,1,1\n"),
                {"line 3", "bendingStiffness2", "\"abc\" is not a number"});
    expectError(tableWith("", "0,1,1,1,1,1\n1,1,1,-2,1,1\n"),
                {"line 3", "station 1", "bendingStiffness2", "must be > 0"});
    expectError(tableWith("", "0,1,1,1,1,1\n1,1,1,1,1,1\n0.5,1,1,1,1,1\n"),
                {"line 4", "station 2", "column x must increase"});
    expectError(tableWith("", "0.2,1,1,1,1,1\n1,1,1,1,1,1\n"), {"line 2", "x = 0"});
    expectError(tableWith("", "0,1,1,1,1,1\n"), {"at least two stations"});
    EXPECT_THROW(readBeamStationTable(std::string("/nonexistent/blade.csv")), std::invalid_argument);
}

}  // namespace
}  // namespace flexbeam
