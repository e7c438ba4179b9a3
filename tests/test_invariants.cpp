// The inertia invariants (mass, first moment, mass matrix M(q)) against a brute-force volume
// integral of the second-order displacement field.
//
// Independent path. From the library this file takes ONLY the finite-element interpolation of
// the generalized deformations, field.rowsAt(x) (u, u', v, v', v'', w, w', w'', phi, phi' as rows
// over q; tested elsewhere), and the element boundaries of the mesh. Everything else is rebuilt
// here without the library's field, invariant or quadrature code:
//  * the displacement field is eq. 28-30 of Invernizzi et al. written out term by term (with
//    the corrected sign of the y-bracket of u_f1), or its first-order part for the linear FFR
//    option; the integrals ∫_0^x are composite Gauss-Legendre sums from the root, and the
//    double integrals ∫_0^x ∫_0^s g dt ds are evaluated as ∫_0^x (x - t) g(t) dt (Cauchy's
//    formula for repeated integration), a different route from the library's nested rule;
//  * the section is a homogeneous rectangle whose area moments reproduce the BeamSection
//    (rho b h = massPerLength, rho h b^3/12 = rotaryInertia3, rho b h^3/12 = rotaryInertia2),
//    integrated point by point in y and z instead of with section moments;
//  * the Gauss-Legendre rules are computed here by Newton's method on P_n;
//  * the velocity of a material point is d/dt r(q + t qdot) at t = 0, which for a field
//    quadratic in q equals (r(q + qdot) - r(q - qdot)) / 2 exactly;
//  * the kinetic energy is 1/2 ∫rho |v + omega x r + rdot|^2 dV summed over those points.
// Every integrand is a polynomial on each element (r is of degree <= 5 in x, |pdot|^2 of degree
// <= 10), so with 8 Gauss points per element in x (exact to degree 15) and 3 x 3 on the
// rectangle the brute force is exact up to round-off. The library claims the same exactness
// (ReducedBeam.h: the energies are exact functionals of the field), so the only admissible
// difference is round-off. Note that the q^4 part of T, ∫rho |omega x r2 + rdot2|^2 with r2
// the quadratic part of the field, is of degree 10 in x: a 5-point rule (degree 9) does not
// integrate it exactly.
//
// What the tests prove:
//  * Invariants.*: for a two-segment spatial beam (second-order field and linear FFR) and a
//    planar beam (both fields), for random (q, qdot, omega, v, g):
//    - T_model(eps q, omega, v, eps qdot) = 1/2 w^T M w agrees with T_exact coefficient by
//      coefficient in eps (orders 0..4, extracted from 5 values of eps; see kKineticOrdersKept),
//      and at eps = 1 — so every block of M(q), with its dependence on q, is right;
//    - -g . ∫rho r dV equals BeamDynamics::gravityEnergy, order by order and in total (exact: r
//      is quadratic in q); getMass() = ∫rho dV.
//  * InvariantsBruteForce.*: the brute force's own rule and equivalent rectangle are right.
//  * MonomialBasis.*: the products with S = ds/dq that the evaluation forms from S's structure
//    equal those with the dense S, so the energies above test the same contractions.
//  * InvariantsSensitivity.*: the orders of T beyond the second are O(eps^3) and far above the
//    tolerance, and the second-order field and the linear one differ at eps^2 (kinetic and
//    gravity), so the comparisons above can fail.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <vector>

#include "ReducedBeamImpl.h"
#include "TestBeams.h"
#include "TestQuadrature.h"
#include "flexbeam/ReducedBeam.h"

namespace flexbeam {
namespace {

using test::gaussLegendre;
using test::QuadraturePoint;

// Brute force and library are both exact quadratures of polynomials; they differ by round-off
// from ~1e4-term sums and from the Vandermonde extraction of the eps coefficients (condition
// number ~ 30): observed 1e-14 .. 1e-11 relative (the largest for coefficients that vanish,
// measured against 1e-3 of the largest one). 1e-10 leaves margin and is still >= 1e6 times
// smaller than the effect of the orders beyond the first (see the Sensitivity tests).
constexpr double kTolerance = 1e-10;

// Orders in eps (q and qdot scaled together; omega, v of order 0) of the exact kinetic energy
// that the model keeps. ReducedBeam.h: "The energies are exact functionals of that field", i.e.
// M(q) = ∫rho L^T L with no truncation, so T_model must equal T_exact at every order; 4 is the
// highest, r being quadratic in q. A model that truncates T to second order in the elastic
// coordinates (the classical choice, and this library's earlier design) has 2 here; the
// Sensitivity test shows that the two are told apart by far more than kTolerance.
constexpr int kKineticOrdersKept = 4;

// ---------------------------------------------------------------------------------------------
// Quadrature: the tests' own Gauss-Legendre rules (TestQuadrature.h), not the library's table.

/** Composite rule over the pieces [breaks[i], breaks[i+1]] that end at or before `upTo`. */
std::vector<QuadraturePoint> compositeRule(const std::vector<double>& breaks, double upTo,
                                           int pointsPerPiece) {
    std::vector<QuadraturePoint> rule;
    for (std::size_t i = 0; i + 1 < breaks.size() && breaks[i] < upTo; ++i) {
        const auto piece = gaussLegendre(pointsPerPiece, breaks[i], std::min(breaks[i + 1], upTo));
        rule.insert(rule.end(), piece.begin(), piece.end());
    }
    return rule;
}

// ---------------------------------------------------------------------------------------------
// Beams.

BeamSection secondSegmentSection() {
    BeamSection s;
    s.axialStiffness = 1.7e6;
    s.torsionalStiffness = 0.9e2;
    s.bendingStiffness2 = 0.7e3;
    s.bendingStiffness3 = 2.2e3;
    s.massPerLength = 1.6;
    s.rotaryInertia2 = 0.9e-4;
    s.rotaryInertia3 = 3.1e-4;
    return s;
}

/** Two segments of different section: properties change along the beam. */
BeamDefinition twoSegmentBeam() {
    BeamDefinition beam;
    beam.segments.push_back({0.72, test::distinctSection()});
    beam.segments.push_back({0.48, secondSegmentSection()});
    return beam;
}

ReductionOptions options(BeamVariant variant, bool secondOrder, int normalModes) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 6;
    o.normalModes = normalModes;
    o.variant = variant;
    o.fieldOrder = secondOrder ? 2 : 1;
    return o;
}

/** Homogeneous rectangle (width b along p2, height h along p3, density rho) with the
section's integrals ∫rho dA, ∫rho eta^2 dA, ∫rho zeta^2 dA about its centroid, which sits at
the section's offset (along p2, p3); p2, p3 are b2, b3 turned by the twist. */
struct EquivalentRectangle {
    double width, height, density;
    double twist = 0, offset2 = 0, offset3 = 0;
    /** The point (eta, zeta) of the rectangle (centroidal, principal) in (y, z). */
    std::pair<double, double> place(double eta, double zeta) const {
        const double c = std::cos(twist), s = std::sin(twist);
        const double a = eta + offset2, b = zeta + offset3;
        return {c * a - s * b, s * a + c * b};
    }
};

EquivalentRectangle equivalentRectangle(const BeamSection& s) {
    // rho b h = mu, mu b^2 / 12 = rotaryInertia3, mu h^2 / 12 = rotaryInertia2.
    const double b = std::sqrt(12 * s.rotaryInertia3 / s.massPerLength);
    const double h = std::sqrt(12 * s.rotaryInertia2 / s.massPerLength);
    return {b, h, s.massPerLength / (b * h), s.twist, s.centroidOffset2, s.centroidOffset3};
}

// ---------------------------------------------------------------------------------------------
// The displacement field of eq. 28-30, evaluated from the deformation values alone.

/** Generalized deformations and derivatives at one x for one q. */
struct Deformation {
    double u, du, v, dv, ddv, w, dw, ddw, phi, dphi;
};

Deformation deformationAt(const model::DeformationRows& r, const Eigen::VectorXd& q) {
    return {r.u.dot(q),  r.du.dot(q), r.v.dot(q),  r.dv.dot(q),  r.ddv.dot(q),
            r.w.dot(q),  r.dw.dot(q), r.ddw.dot(q), r.phi.dot(q), r.dphi.dot(q)};
}

/** The integrals from the root to x that appear in eq. 28-30. */
struct RootIntegrals {
    double slopesSquared = 0;  ///< ∫(v'^2 + w'^2)
    double bendingV = 0;       ///< ∫(u'v'' - phi w'')
    double bendingW = 0;       ///< ∫(u'w'' + phi v'')
    double twisting = 0;       ///< ∫(u'phi' - w'v'')
    double axisV = 0;          ///< ∫[u'v' + ∫(u'v'' - phi w'')]
    double axisW = 0;          ///< ∫[u'w' + ∫(u'w'' + phi v'')]
};

/** A point x of the outer rule, with the inner rule over [0, x] and the rows at every node. */
struct Station {
    double x, weight;
    EquivalentRectangle section;
    model::DeformationRows rows;
    std::vector<QuadraturePoint> upstream;         // rule on [0, x]
    std::vector<model::DeformationRows> upstreamRows;
};

/** Deformed state of one section for one q. */
struct SectionState {
    double x;
    Deformation d;
    RootIntegrals I;
};

SectionState sectionState(const Station& s, const Eigen::VectorXd& q) {
    SectionState state{s.x, deformationAt(s.rows, q), RootIntegrals()};
    RootIntegrals& I = state.I;
    for (std::size_t i = 0; i < s.upstream.size(); ++i) {
        const Deformation d = deformationAt(s.upstreamRows[i], q);
        const double dt = s.upstream[i].weight, lever = s.x - s.upstream[i].x;
        const double bendingV = d.du * d.ddv - d.phi * d.ddw;
        const double bendingW = d.du * d.ddw + d.phi * d.ddv;
        I.slopesSquared += dt * (d.dv * d.dv + d.dw * d.dw);
        I.bendingV += dt * bendingV;
        I.bendingW += dt * bendingW;
        I.twisting += dt * (d.du * d.dphi - d.dw * d.ddv);
        // ∫_0^x ∫_0^s g(t) dt ds = ∫_0^x (x - t) g(t) dt.
        I.axisV += dt * (d.du * d.dv + lever * bendingV);
        I.axisW += dt * (d.du * d.dw + lever * bendingW);
    }
    return state;
}

/** Place r = (x, y, z) + u_f of the material point (y, z) of the section (eq. 28-30). */
Eigen::Vector3d materialPoint(const SectionState& s, double y, double z, bool secondOrder) {
    const Deformation& d = s.d;
    Eigen::Vector3d uf(d.u - y * d.dv - z * d.dw, d.v - z * d.phi, d.w + y * d.phi);
    if (secondOrder) {
        const RootIntegrals& I = s.I;
        uf(0) += -0.5 * I.slopesSquared - y * (I.bendingV + d.phi * d.dw) -
                 z * (I.bendingW - d.phi * d.dv);
        uf(1) += I.axisV - 0.5 * y * (d.dv * d.dv + d.phi * d.phi) - z * (d.dv * d.dw + I.twisting);
        uf(2) += I.axisW - 0.5 * z * (d.dw * d.dw + d.phi * d.phi) + y * I.twisting;
    }
    return Eigen::Vector3d(s.x, y, z) + uf;
}

// ---------------------------------------------------------------------------------------------
// Volume integrals by brute force.

class BruteForceBeam {
public:
    BruteForceBeam(const ReducedBeam& beam, const BeamDefinition& definition) {
        const auto& impl = beam.getImpl();
        secondOrder_ = (impl.options.fieldOrder >= 2);
        // Pieces on which everything is a polynomial: element and segment boundaries.
        std::vector<double> breaks, segmentEnds;
        for (int e = 0; e < impl.mesh.getNumElements(); ++e)
            breaks.push_back(impl.mesh.getElementStart(e));
        double x = 0;
        for (const BeamSegment& segment : definition.segments)
            breaks.push_back(x), segmentEnds.push_back(x += segment.length);
        breaks.push_back(x);
        std::sort(breaks.begin(), breaks.end());
        breaks.erase(std::unique(breaks.begin(), breaks.end(),
                                 [](double a, double b) { return std::abs(a - b) < 1e-12; }),
                     breaks.end());

        for (const QuadraturePoint& p : compositeRule(breaks, x, kOuterPoints)) {
            Station s{p.x, p.weight, {}, impl.field.rowsAt(p.x), {}, {}};
            // The section at the point itself: a tapered segment's properties vary along it.
            const std::size_t segment =
                std::upper_bound(segmentEnds.begin(), segmentEnds.end(), p.x) - segmentEnds.begin();
            const BeamSegment& piece = definition.segments.at(segment);
            const double start = segment == 0 ? 0.0 : segmentEnds[segment - 1];
            s.section = equivalentRectangle(
                piece.endSection ? BeamSection::interpolate(piece.section, *piece.endSection,
                                                            (p.x - start) / piece.length)
                                 : piece.section);
            if (secondOrder_) {
                s.upstream = compositeRule(breaks, p.x, kInnerPoints);
                for (const QuadraturePoint& t : s.upstream)
                    s.upstreamRows.push_back(impl.field.rowsAt(t.x));
            }
            stations_.push_back(std::move(s));
        }
    }

    double mass() const {
        double m = 0;
        forEachPoint([&](const Station&, double, double, double dm) { m += dm; });
        return m;
    }

    /** ∫rho r dV. */
    Eigen::Vector3d firstMoment(const Eigen::VectorXd& q) const {
        Eigen::Vector3d mc = Eigen::Vector3d::Zero();
        for (const Station& s : stations_) {
            const SectionState state = sectionState(s, q);
            forEachSectionPoint(s, [&](double y, double z, double dm) {
                mc += dm * materialPoint(state, y, z, secondOrder_);
            });
        }
        return mc;
    }

    /** 1/2 ∫rho |v + omega x r + rdot|^2 dV, no truncation. */
    double kineticEnergy(const Eigen::VectorXd& q, const Eigen::Vector3d& omega,
                         const Eigen::Vector3d& v, const Eigen::VectorXd& qdot) const {
        double T = 0;
        for (const Station& s : stations_) {
            const SectionState here = sectionState(s, q), ahead = sectionState(s, q + qdot),
                               behind = sectionState(s, q - qdot);
            forEachSectionPoint(s, [&](double y, double z, double dm) {
                const Eigen::Vector3d r = materialPoint(here, y, z, secondOrder_);
                // r is quadratic in q, so this central difference is the exact derivative.
                const Eigen::Vector3d rdot = 0.5 * (materialPoint(ahead, y, z, secondOrder_) -
                                                    materialPoint(behind, y, z, secondOrder_));
                T += 0.5 * dm * (v + omega.cross(r) + rdot).squaredNorm();
            });
        }
        return T;
    }

    /** The eps^0..eps^2 part of kineticEnergy(eps q, omega, v, eps qdot) at eps = 1, built
    directly from the parts of the field r = r0 + r1(q) + r2(q) (orders 0, 1, 2 in q) and of its
    rate rdot = r1(qdot) + 2 r2(q, qdot), with a = v + omega x r0, b = omega x r1 + r1(qdot),
    c = omega x r2 + 2 r2(q, qdot):  T2 = 1/2 ∫rho (|a|^2 + 2 a.b + |b|^2 + 2 a.c) dV. */
    double kineticEnergyToSecondOrder(const Eigen::VectorXd& q, const Eigen::Vector3d& omega,
                                      const Eigen::Vector3d& v,
                                      const Eigen::VectorXd& qdot) const {
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
        double T = 0;
        for (const Station& s : stations_) {
            const SectionState origin = sectionState(s, zero), plusQ = sectionState(s, q),
                               minusQ = sectionState(s, -q), plusRate = sectionState(s, qdot),
                               minusRate = sectionState(s, -qdot),
                               ahead = sectionState(s, q + qdot),
                               behind = sectionState(s, q - qdot);
            forEachSectionPoint(s, [&](double y, double z, double dm) {
                auto at = [&](const SectionState& state) {
                    return materialPoint(state, y, z, secondOrder_);
                };
                const Eigen::Vector3d r0 = at(origin);
                const Eigen::Vector3d r1 = 0.5 * (at(plusQ) - at(minusQ));
                const Eigen::Vector3d r2 = 0.5 * (at(plusQ) + at(minusQ)) - r0;
                const Eigen::Vector3d r1Rate = 0.5 * (at(plusRate) - at(minusRate));
                const Eigen::Vector3d r2Rate = 0.5 * (at(ahead) - at(behind)) - r1Rate;
                const Eigen::Vector3d a = v + omega.cross(r0);
                const Eigen::Vector3d b = omega.cross(r1) + r1Rate;
                const Eigen::Vector3d c = omega.cross(r2) + r2Rate;
                T += 0.5 * dm * (a.squaredNorm() + 2 * a.dot(b) + b.squaredNorm() + 2 * a.dot(c));
            });
        }
        return T;
    }

private:
    static constexpr int kOuterPoints = 8;    // degree 15 >= 10
    static constexpr int kInnerPoints = 6;    // degree 11 >= 5
    static constexpr int kSectionPoints = 3;  // degree 5 >= 2 (in y and in z)

    template <class F>
    void forEachSectionPoint(const Station& s, F f) const {
        const EquivalentRectangle& rect = s.section;
        const auto across = gaussLegendre(kSectionPoints, -rect.width / 2, rect.width / 2);
        const auto through = gaussLegendre(kSectionPoints, -rect.height / 2, rect.height / 2);
        for (const QuadraturePoint& eta : across)
            for (const QuadraturePoint& zeta : through) {
                const std::pair<double, double> yz = rect.place(eta.x, zeta.x);
                f(yz.first, yz.second, rect.density * s.weight * eta.weight * zeta.weight);
            }
    }
    template <class F>
    void forEachPoint(F f) const {
        for (const Station& s : stations_)
            forEachSectionPoint(s, [&](double y, double z, double dm) { f(s, y, z, dm); });
    }

    bool secondOrder_ = true;
    std::vector<Station> stations_;
};

// ---------------------------------------------------------------------------------------------
// The model side and the comparison in powers of eps.

double modelKineticEnergy(const ReducedBeam& beam, const Eigen::VectorXd& q,
                          const Eigen::Vector3d& omega, const Eigen::Vector3d& v,
                          const Eigen::VectorXd& qdot) {
    Eigen::VectorXd w(6 + q.size());
    w << omega, v, qdot;
    return 0.5 * w.dot(beam.calcMassMatrix(q) * w);
}

double modelGravityEnergy(const ReducedBeam& beam, const Eigen::VectorXd& q,
                          const Eigen::Vector3d& g) {
    FrameMotion frame;
    frame.gravity = g;
    return beam.calcDynamics(q, Eigen::VectorXd::Zero(q.size()), frame).gravityEnergy;
}

using Series = Eigen::Matrix<double, 5, 1>;

/** Coefficients c_0..c_4 of a polynomial f(eps) of degree <= 4, from 5 samples. */
Series powerSeries(const std::function<double(double)>& f) {
    const double eps[5] = {-1, -0.5, 0, 0.5, 1};
    Eigen::Matrix<double, 5, 5> vandermonde;
    Series samples;
    for (int i = 0; i < 5; ++i) {
        for (int k = 0; k < 5; ++k) vandermonde(i, k) = std::pow(eps[i], k);
        samples(i) = f(eps[i]);
    }
    return vandermonde.fullPivLu().solve(samples);
}

/** c_0 + ... + c_upTo: the series truncated after order upTo, at eps = 1. */
double sumOfOrders(const Series& c, int upTo) {
    double sum = 0;
    for (int k = 0; k <= upTo; ++k) sum += c(k);
    return sum;
}

double relativeError(double value, double reference) {
    return std::abs(value - reference) / std::abs(reference);
}

/** Orders 0..`kept` of `model` must be those of `exact` and higher orders of `model` must
vanish; returns the largest relative error. A coefficient that vanishes (e.g. the eps^2 term of
the first moment of the linear field) is measured against 1e-3 of the largest coefficient: its
extraction carries round-off ~1e-15 of that. */
double expectOrdersAgree(const Series& model, const Series& exact, int kept, const char* what) {
    const double floor = 1e-3 * exact.cwiseAbs().maxCoeff();
    double worst = 0;
    for (int k = 0; k <= 4; ++k) {
        const double expected = k <= kept ? exact(k) : 0;
        const double error = std::abs(model(k) - expected) / std::max(std::abs(expected), floor);
        EXPECT_LT(error, kTolerance) << what << ", order eps^" << k << ": model " << model(k)
                                     << ", expected " << expected << " (brute force " << exact(k)
                                     << ")";
        worst = std::max(worst, error);
    }
    return worst;
}

struct RandomMotion {
    Eigen::VectorXd q, qdot;
    Eigen::Vector3d omega, v, g;
};

RandomMotion randomMotion(int n, unsigned seed, double qScale = 0.05) {
    return {test::randomVector(n, qScale, seed), test::randomVector(n, 0.5, seed + 1),
            test::randomVector(3, 2.0, seed + 2), test::randomVector(3, 1.5, seed + 3),
            test::randomVector(3, 9.81, seed + 4)};
}

/** For several random motions: kinetic energy order by order and at eps = 1, gravity potential
exactly and order by order, and the mass. */
void expectInvariantsMatchBruteForce(const BeamDefinition& definition,
                                     const ReductionOptions& opts, const char* name) {
    const ReducedBeam beam(definition, opts);
    const BruteForceBeam brute(beam, definition);
    const int n = beam.getNumCoordinates();

    const double massError = relativeError(beam.getMass(), brute.mass());
    EXPECT_LT(massError, 1e-12) << name << ": mass " << beam.getMass() << " vs " << brute.mass();

    double worstKinetic = 0, worstGravity = 0;
    for (unsigned seed = 1; seed <= 4; ++seed) {
        const RandomMotion m = randomMotion(n, 10 * seed);
        const Series exactT = powerSeries([&](double e) {
            return brute.kineticEnergy(e * m.q, m.omega, m.v, e * m.qdot);
        });
        const Series modelT = powerSeries([&](double e) {
            return modelKineticEnergy(beam, e * m.q, m.omega, m.v, e * m.qdot);
        });
        worstKinetic = std::max(worstKinetic,
                                expectOrdersAgree(modelT, exactT, kKineticOrdersKept, name));
        // The headline statement: T_model(q, w) = the eps^0..eps^kept terms of T_exact at eps = 1.
        const double expected = sumOfOrders(exactT, kKineticOrdersKept);
        const double error =
            relativeError(modelKineticEnergy(beam, m.q, m.omega, m.v, m.qdot), expected);
        EXPECT_LT(error, kTolerance) << name << ": T_model vs T_exact to order "
                                     << kKineticOrdersKept << ", seed " << seed;
        worstKinetic = std::max(worstKinetic, error);
        // Self-check of the brute force: the eps expansion agrees with the second-order energy
        // assembled from the parts of the field.
        EXPECT_LT(relativeError(sumOfOrders(exactT, 2),
                                brute.kineticEnergyToSecondOrder(m.q, m.omega, m.v, m.qdot)),
                  kTolerance)
            << name;

        // Gravity: exact, r being quadratic in q.
        const double gravityError = relativeError(modelGravityEnergy(beam, m.q, m.g),
                                                  -m.g.dot(brute.firstMoment(m.q)));
        EXPECT_LT(gravityError, kTolerance) << name << ": gravity potential, seed " << seed;
        const Series exactV =
            powerSeries([&](double e) { return -m.g.dot(brute.firstMoment(e * m.q)); });
        const Series modelV =
            powerSeries([&](double e) { return modelGravityEnergy(beam, e * m.q, m.g); });
        // Self-check of the brute force: its first moment is quadratic in q.
        EXPECT_LT(exactV.tail<2>().cwiseAbs().maxCoeff(), 1e-12 * std::abs(exactV(0))) << name;
        worstGravity = std::max({worstGravity, gravityError,
                                 expectOrdersAgree(modelV, exactV, 2, name)});
    }
    std::cout << "[" << name << "] max relative error: mass " << massError << ", kinetic energy "
              << worstKinetic << ", gravity potential " << worstGravity << "\n";
}

// ---------------------------------------------------------------------------------------------

/** The derivatives of s(q) along a line q + t d at t = 0, by the seven-point central formulas,
which are exact for polynomials of degree <= 6 in t (first derivative) and <= 7 (second): s
along a line is a polynomial of the basis's degree. */
Eigen::VectorXd lineDerivative(const model::MonomialBasis& basis, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& d, int order) {
    const double h = 0.25;
    const auto s = [&](double t) { return Eigen::VectorXd(basis.value(q + t * d)); };
    if (order == 1)
        return (-s(-3 * h) + 9 * s(-2 * h) - 45 * s(-h) + 45 * s(h) - 9 * s(2 * h) + s(3 * h)) /
               (60 * h);
    return (2 * s(-3 * h) - 27 * s(-2 * h) + 270 * s(-h) - 490 * s(0) + 270 * s(h) -
            27 * s(2 * h) + 2 * s(3 * h)) /
           (180 * h * h);
}

TEST(MonomialBasis, StructuredProductsEqualDenseJacobian) {
    for (const int degree : {1, 2, 3, 4, 5}) {
        const int n = degree > 2 ? 3 : 5;
        // Round-off grows with the degree's products; the quadratic paths are as before.
        const double tolerance = degree <= 2 ? 1e-14 : 1e-13;
        const model::MonomialBasis basis(n, degree);
        const int Ns = basis.size();
        int expected = 0;  // C(n + degree, degree) monomials of degree <= `degree`
        for (int k = 0, c = 1; k <= degree; ++k) {
            expected += c;
            c = c * (n + k) / (k + 1);
        }
        EXPECT_EQ(Ns, expected) << "degree " << degree;
        const Eigen::VectorXd q = test::randomVector(n, 0.7, 3), qdot = test::randomVector(n, 1.3, 4);
        const Eigen::VectorXd y = test::randomVector(Ns, 1.1, 5);
        Eigen::MatrixXd X(4, Ns);
        for (int r = 0; r < 4; ++r) X.row(r) = test::randomVector(Ns, 0.9, 6 + r).transpose();
        const Eigen::MatrixXd S = basis.jacobian(q);
        // S itself, against the exact difference formula along each coordinate.
        for (int c = 0; c < n; ++c) {
            const Eigen::VectorXd column = lineDerivative(basis, q, Eigen::VectorXd::Unit(n, c), 1);
            EXPECT_LT((S.col(c) - column).norm(), tolerance)
                << "degree " << degree << ", column " << c;
        }
        // The velocity part of sddot along q + t qdot (no qddot), and the value's entries.
        EXPECT_LT((basis.velocityProduct(q, qdot) - lineDerivative(basis, q, qdot, 2)).norm(),
                  100 * tolerance)
            << "degree " << degree;
        const Eigen::VectorXd s = basis.value(q);
        for (int a = 0; a < Ns; ++a) {
            double monomial = 1;
            for (int k = 0; k < n; ++k) monomial *= std::pow(q(k), basis.exponents()[a][k]);
            EXPECT_NEAR(s(a), monomial, 1e-15) << "degree " << degree << ", entry " << a;
            EXPECT_EQ(basis.indexOf(basis.exponents()[a]), a);
        }
        if (degree >= 2) {  // the quadratic entries keep quadraticIndex's place at any degree
            std::vector<int> q1q2(n, 0);
            q1q2[1] = q1q2[2] = 1;
            EXPECT_EQ(basis.indexOf(q1q2), basis.quadraticIndex(2, 1)) << "degree " << degree;
        }
        EXPECT_LT((basis.jacobianTimes(q, qdot) - S * qdot).norm(), tolerance);
        EXPECT_LT((basis.jacobianTransposeTimes(q, y) - S.transpose() * y).norm(), tolerance);
        EXPECT_LT((basis.timesJacobian(X, q) - X * S).norm(), tolerance);
        const Eigen::MatrixXd Y = X.transpose();
        // The forms that write into a block of a larger matrix.
        Eigen::MatrixXd big = Eigen::MatrixXd::Constant(n + 7, n + 9, 3.0);
        basis.timesJacobian(X, q, big.block(2, 3, 4, n));
        EXPECT_LT((big.block(2, 3, 4, n) - X * S).norm(), tolerance);
        basis.jacobianTransposeTimes(q, Y, big.block(1, 2, n, 4));
        EXPECT_LT((big.block(1, 2, n, 4) - S.transpose() * Y).norm(), tolerance);
        EXPECT_EQ(big(0, 0), 3.0);  // nothing outside the block
        EXPECT_EQ(big(n + 6, n + 8), 3.0);
    }
}

TEST(MonomialBasis, NoCoordinatesLeavesTheConstant) {
    for (const int degree : {1, 2, 4}) {
        const model::MonomialBasis basis(0, degree);
        EXPECT_EQ(basis.size(), 1);
        EXPECT_EQ(basis.value(Eigen::VectorXd()).size(), 1);
        EXPECT_EQ(basis.value(Eigen::VectorXd())(0), 1);
    }
    EXPECT_THROW(model::MonomialBasis(2, 0), std::invalid_argument);
}

TEST(InvariantsBruteForce, OwnGaussRuleIsExactToDegree2nMinus1) {
    // The brute force's own quadrature: int_a^b x^k dx for k <= 15 with 8 points.
    const double a = 0.3, b = 1.1;
    for (int k = 0; k <= 15; ++k) {
        double sum = 0;
        for (const QuadraturePoint& p : gaussLegendre(8, a, b)) sum += p.weight * std::pow(p.x, k);
        const double exact = (std::pow(b, k + 1) - std::pow(a, k + 1)) / (k + 1);
        EXPECT_NEAR(sum, exact, 1e-14 * std::abs(exact)) << "degree " << k;
    }
}

TEST(InvariantsBruteForce, EquivalentRectangleReproducesSectionIntegrals) {
    const BeamSection s = secondSegmentSection();
    const EquivalentRectangle r = equivalentRectangle(s);
    const double area = r.width * r.height;
    EXPECT_NEAR(r.density * area, s.massPerLength, 1e-14);
    EXPECT_NEAR(r.density * area * r.width * r.width / 12, s.rotaryInertia3, 1e-18);
    EXPECT_NEAR(r.density * area * r.height * r.height / 12, s.rotaryInertia2, 1e-18);
}

TEST(Invariants, SpatialSecondOrderTwoSegmentsMatchBruteForce) {
    expectInvariantsMatchBruteForce(twoSegmentBeam(), options(BeamVariant::Spatial, true, 3),
                                    "spatial, second order");
}

/** Sections twisted (principal axes turned) and with the mass centroid off the axis, the
second segment tapered: every section-moment term of theory §10.3 (∫rho y, ∫rho z, ∫rho y z,
parallel-axis terms, properties varying along x). Twist and offsets are constant along each
segment and the taper is linear in the mass and inertias, so the integrands stay polynomials
of degree <= 11 in x and both sides remain exact. */
BeamDefinition twistedOffsetTaperedBeam() {
    BeamSection a = test::distinctSection();
    a.twist = 0.45, a.centroidOffset2 = 0.012, a.centroidOffset3 = -0.007;
    BeamSection b = secondSegmentSection();
    b.twist = -0.8, b.centroidOffset2 = -0.009, b.centroidOffset3 = 0.015;
    BeamSection bEnd = b;
    bEnd.massPerLength *= 0.55, bEnd.rotaryInertia2 *= 0.3, bEnd.rotaryInertia3 *= 0.4;
    bEnd.bendingStiffness2 *= 0.25, bEnd.bendingStiffness3 *= 0.5;
    BeamDefinition beam;
    beam.segments.push_back({0.72, a});
    beam.segments.push_back({0.48, b, bEnd});
    return beam;
}

TEST(Invariants, SpatialTwistedOffsetTaperedSectionsMatchBruteForce) {
    expectInvariantsMatchBruteForce(twistedOffsetTaperedBeam(),
                                    options(BeamVariant::Spatial, true, 3),
                                    "spatial, twisted, offset, tapered");
}

TEST(Invariants, PlanarOffsetTaperedSectionsMatchBruteForce) {
    BeamDefinition beam = twistedOffsetTaperedBeam();  // a planar beam takes no twist
    beam.segments[0].section.twist = 0;
    beam.segments[1].section.twist = 0, beam.segments[1].endSection->twist = 0;
    expectInvariantsMatchBruteForce(beam, options(BeamVariant::Planar, true, 2),
                                    "planar, offset, tapered");
}

TEST(Invariants, SpatialLinearFfrMatchesBruteForce) {
    expectInvariantsMatchBruteForce(twoSegmentBeam(), options(BeamVariant::Spatial, false, 3),
                                    "spatial, linear FFR");
}

TEST(Invariants, PlanarSecondOrderMatchesBruteForce) {
    expectInvariantsMatchBruteForce(twoSegmentBeam(), options(BeamVariant::Planar, true, 2),
                                    "planar, second order");
}

TEST(Invariants, PlanarLinearFfrMatchesBruteForce) {
    expectInvariantsMatchBruteForce(twoSegmentBeam(), options(BeamVariant::Planar, false, 2),
                                    "planar, linear FFR");
}

TEST(InvariantsSensitivity, OrdersBeyondSecondAreThirdOrderAndFarAboveTolerance) {
    // D(eps) = T_exact(eps q, eps qdot) - T_2(eps q, eps qdot), T_2 the second-order truncation
    // built from the parts of the field, is c3 eps^3 + c4 eps^4: halving q and qdot must divide
    // it by a factor tending to 8. At a moderately large deformation D must dwarf kTolerance, so
    // the comparisons above tell an exact kinetic energy from a truncated one. The model must
    // then sit on the side that kKineticOrdersKept says.
    const BeamDefinition definition = twoSegmentBeam();
    const ReducedBeam beam(definition, options(BeamVariant::Spatial, true, 3));
    const BruteForceBeam brute(beam, definition);
    const RandomMotion m = randomMotion(beam.getNumCoordinates(), 77, 0.1);
    auto exact = [&](double eps) {
        return brute.kineticEnergy(eps * m.q, m.omega, m.v, eps * m.qdot);
    };
    auto truncated = [&](double eps) {
        return brute.kineticEnergyToSecondOrder(eps * m.q, m.omega, m.v, eps * m.qdot);
    };
    const double energy = exact(1);
    std::vector<double> D;
    for (double eps = 1; eps > 0.1; eps /= 2) D.push_back(exact(eps) - truncated(eps));
    std::cout << "[sensitivity] T_exact = " << energy << ", T_exact - T_2 = " << D[0]
              << "; ratios D(eps)/D(eps/2) for eps = 1, 1/2, 1/4:";
    for (std::size_t i = 0; i + 1 < D.size(); ++i) std::cout << " " << D[i] / D[i + 1];
    EXPECT_GT(std::abs(D[0]), 1e5 * kTolerance * std::abs(energy));
    for (std::size_t i = 0; i + 1 < D.size(); ++i) EXPECT_NEAR(D[i] / D[i + 1], 8, 1.5);
    EXPECT_NEAR(D[2] / D[3], 8, 0.5);

    const double model = modelKineticEnergy(beam, m.q, m.omega, m.v, m.qdot);
    const double expected = kKineticOrdersKept == 4 ? energy : truncated(1);
    std::cout << "; T_model - T_exact = " << model - energy << "\n";
    EXPECT_LT(relativeError(model, expected), kTolerance);
}

TEST(InvariantsSensitivity, SecondOrderFieldAndLinearFieldDifferAtSecondOrder) {
    // The eps^2 comparison distinguishes the fields: the linear-FFR model does not reproduce the
    // second-order brute force (kinetic eps^2 term and gravity eps^2 term), while both agree at
    // eps^0 and eps^1, which the quadratic field terms cannot reach.
    const BeamDefinition definition = twoSegmentBeam();
    const ReducedBeam secondOrder(definition, options(BeamVariant::Spatial, true, 3));
    const ReducedBeam linear(definition, options(BeamVariant::Spatial, false, 3));
    const BruteForceBeam brute(secondOrder, definition);
    const RandomMotion m = randomMotion(secondOrder.getNumCoordinates(), 5);
    const Series exactT = powerSeries([&](double e) {
        return brute.kineticEnergy(e * m.q, m.omega, m.v, e * m.qdot);
    });
    const Series linearT = powerSeries([&](double e) {
        return modelKineticEnergy(linear, e * m.q, m.omega, m.v, e * m.qdot);
    });
    EXPECT_LT(relativeError(linearT(0), exactT(0)), kTolerance);
    EXPECT_LT(relativeError(linearT(1), exactT(1)), kTolerance);
    const double kineticGap = relativeError(linearT(2), exactT(2));
    const Series exactV =
        powerSeries([&](double e) { return -m.g.dot(brute.firstMoment(e * m.q)); });
    const Series linearV =
        powerSeries([&](double e) { return modelGravityEnergy(linear, e * m.q, m.g); });
    const double gravityGap = relativeError(linearV(2), exactV(2));
    std::cout << "[sensitivity] linear model vs second-order field, relative gap at eps^2: "
              << "kinetic " << kineticGap << ", gravity " << gravityGap << "\n";
    EXPECT_GT(kineticGap, 1e4 * kTolerance);
    EXPECT_GT(gravityGap, 1e4 * kTolerance);
}

}  // namespace
}  // namespace flexbeam
