// The field-order study's independent model (benchmarks/ModalElastica.h, docs/theory.md §13),
// checked before it is trusted: its modes are the clamped-free beam's, its equations are
// Lagrange's for each field (the Jacobi integral of a steady spin is conserved), and its fields
// of order 2, 3 and 4 are FlexBeam's (the cantilever-mode spin-ups agree).

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "ModalElastica.h"
#include "SpinUp.h"

namespace flexbeam {
namespace {

using benchmarks::ElasticaField;
using benchmarks::ModalElastica;
using benchmarks::ModalElasticaOptions;

ModalElasticaOptions elastica(ElasticaField field, int modes) {
    ModalElasticaOptions o;
    o.field = field;
    o.modes = modes;
    return o;
}

TEST(ModalElastica, ModesAreTheClampedFreeBeams) {
    const ModalElastica beam(elastica(ElasticaField::Exact, 4));
    // beta_i L of cos x cosh x = -1 (Blevins, Formulas for Natural Frequency, table 8-1).
    const double betaL[] = {1.87510407, 4.69409113, 7.85475744, 10.99554073};
    const double L = examples::kSpinUpLength;
    const double c = std::sqrt(6.8952e10 * examples::kSpinUpSecondMoment /
                               (examples::kSpinUpDensity * examples::kSpinUpArea));
    for (int i = 0; i < 4; ++i) {
        const double omega = c * betaL[i] * betaL[i] / (L * L);
        EXPECT_NEAR(beam.getFrequencies()(i), omega, 1e-8 * omega) << "mode " << i + 1;
        // At rest and without spin a small amplitude of one mode accelerates as -omega^2 q
        // alone: the modes are orthogonal in the quadrature's mass and stiffness.
        Eigen::VectorXd q = Eigen::VectorXd::Zero(4), zero = q;
        q(i) = 1e-7;
        const Eigen::VectorXd qddot = beam.calcAccelerations(q, zero, 0, 0);
        for (int j = 0; j < 4; ++j)
            EXPECT_NEAR(qddot(j), j == i ? -omega * omega * q(i) : 0, 1e-8 * omega * omega * q(i))
                << "mode " << i + 1 << ", row " << j + 1;
    }
}

/** With the hub at a constant rate each field's equations conserve its Jacobi integral, if
they are Lagrange's for that field: a wrong Jacobian or velocity term (h = Jdot qdot, or a
Coriolis component) shows as drift; only a workless change, such as the sign of the whole
Coriolis term, would not, and the comparison with FlexBeam below sees that. From a bend of
0.60 rad at the tip, well beyond second order, over 1 s with classical Runge-Kutta at 1e-4 s. */
TEST(ModalElastica, SteadySpinConservesTheJacobiIntegralOfEveryField) {
    for (ElasticaField field : {ElasticaField::SecondOrder, ElasticaField::ThirdOrder,
                                ElasticaField::FourthOrder, ElasticaField::Exact}) {
        const ModalElastica beam(elastica(field, 3));
        const double rate = 4, h = 1e-4;
        Eigen::VectorXd y(6);
        y << 1.2, -0.12, 0.024, 0, 0.3, 0;  // (q, qdot): 0.60 rad at the tip
        const auto f = [&](const Eigen::VectorXd& x) {
            Eigen::VectorXd dx(6);
            dx << x.tail(3), beam.calcAccelerations(x.head(3), x.tail(3), rate, 0);
            return dx;
        };
        const double start = beam.calcJacobiIntegral(y.head(3), y.tail(3), rate);
        // The elastic energy at the start (the integral without motion or spin): its scale.
        const double scale = beam.calcJacobiIntegral(y.head(3), Eigen::VectorXd::Zero(3), 0);
        for (int k = 0; k < 10000; ++k) {
            const Eigen::VectorXd k1 = f(y), k2 = f(y + h / 2 * k1), k3 = f(y + h / 2 * k2),
                                  k4 = f(y + h * k3);
            y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        const double end = beam.calcJacobiIntegral(y.head(3), y.tail(3), rate);
        EXPECT_GT(std::abs(y(0) - 1.2), 0.05) << describeElasticaField(field) << ": it moved";
        // Observed: 4e-13 of the scale; with h's axial component halved it drifts by 3e-2.
        EXPECT_NEAR(end, start, 1e-10 * scale) << describeElasticaField(field);
    }
}

TEST(ModalElastica, TipRateIsTheRateOfTheTipDeflection) {
    const ModalElastica beam(elastica(ElasticaField::Exact, 3));
    Eigen::VectorXd q(3), qdot(3);
    q << 0.3, -0.05, 0.01;
    qdot << 0.7, 0.2, -0.1;
    const double dt = 1e-6;
    const double difference =
        (beam.calcTipDeflection(q + dt * qdot) - beam.calcTipDeflection(q - dt * qdot)) / (2 * dt);
    EXPECT_NEAR(beam.calcTipDeflectionRate(q, qdot), difference, 1e-8);
}

/** FlexBeam's inextensible beam in cantilever modes and the elastica's field of the same order
(ReductionOptions::fieldOrder 2, the paper's, and 3 and 4, docs/theory.md §14) are the same
Lagrangian (docs/theory.md §13), built independently: finite elements, invariants and Simbody
against analytic modes and quadrature. Through the spin-up's peak (6.77 s) their tips agree
within 5e-7 m (observed 0.55-0.87e-7 m over 20 s at order 2 and 0.85e-7 m at orders 3 and 4 with
3 modes: FlexBeam's 12 elements, both integrators), the peaks' times within 0.1 ms (observed
about 1 us). */
TEST(ModalElastica, FieldOfEachOrderIsFlexBeamsCantileverBeam) {
    const std::pair<ElasticaField, int> fields[] = {
        {ElasticaField::SecondOrder, 2},
        {ElasticaField::ThirdOrder, 3},
        {ElasticaField::FourthOrder, 4}};
    for (const auto& field : fields)
        for (int modes : {2, 3}) {
            ModalElasticaOptions o = elastica(field.first, modes);
            o.duration = 8;
            const benchmarks::ModalElasticaResult ours = benchmarks::runModalElasticaSpinUp(o);
            examples::SpinUpOptions spinup;
            spinup.modes = modes;
            spinup.basis = ReductionBasis::CantileverModes;
            spinup.fieldOrder = field.second;
            spinup.run.duration = 8;
            spinup.run.accuracy = 1e-10;
            spinup.run.observeSteps = true;
            const examples::SpinUpResult theirs = examples::runSpinUp(spinup);
            const std::string name = std::string(describeElasticaField(field.first)) + ", " +
                                     std::to_string(modes) + " modes";
            EXPECT_NEAR(ours.maxDeflection, theirs.maxDeflection, 5e-7) << name;
            EXPECT_NEAR(ours.atTime, theirs.timeOfMax, 1e-4) << name;
            EXPECT_LT(ours.maxDeflection, -0.5) << "the spin-up's peak is in the run";
        }
}

TEST(ModalElastica, ClearErrors) {
    const auto message = [](ModalElasticaOptions o) {
        try {
            ModalElastica beam(o);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    ModalElasticaOptions o;
    o.modes = 9;
    EXPECT_NE(message(o).find("modes"), std::string::npos) << message(o);
    o = ModalElasticaOptions();
    o.timeStep = std::nan("");
    EXPECT_NE(message(o).find("timeStep"), std::string::npos) << message(o);
    o = ModalElasticaOptions();
    o.nodesPerSegment = 1;
    EXPECT_NE(message(o).find("nodesPerSegment"), std::string::npos) << message(o);
    o = ModalElasticaOptions();
    o.youngsModulus = -1;
    EXPECT_NE(message(o).find("youngsModulus"), std::string::npos) << message(o);
    o = ModalElasticaOptions();
    o.timeStep = 0.05;  // beyond Runge-Kutta's stability for the fourth mode (100 rad/s)
    o.modes = 4;
    EXPECT_THROW(benchmarks::runModalElasticaSpinUp(o), std::runtime_error);
}

}  // namespace
}  // namespace flexbeam
