// The rotor example (examples/rotor): a pretwisted, tapered blade from the shipped station
// table on a hub with precone, spun up under gravity.
//  - the energy balance closes under the prescribed hub: the work of the hub torque equals the
//    change of the system's energy;
//  - a coarse and a fine model (2 + 2 + 1 modes on 8 elements against 3 + 3 + 2 on 12) agree
//    on the tip's flap and lag history within a stated tolerance;
//  - at zero speed without gravity, the linearized rotor's frequencies are the clamped-free
//    frequencies of the blade model;
//  - the Campbell diagram stiffens flap with speed; the library's spin-up Motion follows its
//    law; bad options are refused.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "Rotor.h"
#include "flexbeam/ReducedBeam.h"
#include "flexbeam/SpinUpMotion.h"

namespace flexbeam {
namespace {

using examples::RotorOptions;
using examples::RotorRun;
using examples::RotorSample;

RotorOptions shortSpinUp() {
    RotorOptions o;
    o.bladeTable = FLEXBEAM_ROTOR_BLADE_TABLE;
    o.elements = 8;
    o.finalRate = 6, o.spinUpTime = 1.0, o.duration = 1.5, o.reportInterval = 0.005;
    return o;
}

TEST(Rotor, WorkOfTheHubTorqueIsTheChangeOfEnergy) {
    RotorOptions o = shortSpinUp();
    o.accuracy = 1e-9;
    const RotorRun run = examples::runRotorSpinUp(o);
    const std::vector<RotorSample>& s = run.samples;
    ASSERT_EQ(s.size() % 2, 1u);  // Simpson's rule over an even number of intervals
    // W = ∫ tau Omega dt by Simpson's rule; the power is smooth (the spin-up law has a
    // continuous acceleration), so the rule's error is ~ h^4 relative.
    double work = 0;
    for (std::size_t i = 0; i + 2 < s.size(); i += 2)
        work += o.reportInterval / 3 *
                (s[i].hubTorque * s[i].hubRate + 4 * s[i + 1].hubTorque * s[i + 1].hubRate +
                 s[i + 2].hubTorque * s[i + 2].hubRate);
    const double change = s.back().energy - s.front().energy;
    ASSERT_GT(work, 100);  // the spin-up does work: the blade's kinetic energy at 6 rad/s
    EXPECT_NEAR(change / work, 1, 1e-6);
}

/** The largest |a - b| of a sample member over the run, relative to the largest |b|. */
double relativeDifference(const RotorRun& a, const RotorRun& b, double RotorSample::*member) {
    double difference = 0, scale = 0;
    for (std::size_t i = 0; i < a.samples.size() && i < b.samples.size(); ++i) {
        difference = std::max(difference, std::abs(a.samples[i].*member - b.samples[i].*member));
        scale = std::max(scale, std::abs(b.samples[i].*member));
    }
    return difference / scale;
}

TEST(Rotor, CoarseAndFineModelsAgree) {
    RotorOptions coarse = shortSpinUp();
    coarse.duration = 1.0;  // the spin-up itself, where the blade's response is the largest
    RotorOptions fine = coarse;
    fine.bendingModes = 3, fine.torsionModes = 2, fine.elements = 12;
    const RotorRun c = examples::runRotorSpinUp(coarse), f = examples::runRotorSpinUp(fine);
    ASSERT_EQ(c.samples.size(), f.samples.size());
    EXPECT_TRUE(c.withinValidityRange && f.withinValidityRange);
    const double flap = relativeDifference(c, f, &RotorSample::flap);
    const double lag = relativeDifference(c, f, &RotorSample::lag);
    const double moment = relativeDifference(c, f, &RotorSample::rootFlapMoment);
    std::printf("coarse vs fine: flap %.3g, lag %.3g, root flap moment %.3g\n", flap, lag, moment);
    // Stated tolerances: the tip motion within 0.5 % of its largest value (measured 0.07 %);
    // the root moment within 3 % (measured 2.6 %): internal loads carry the modal truncation of
    // the distributed inertial loads and converge more slowly (FlexibleBeam::calcSectionLoads).
    EXPECT_LT(flap, 0.005);
    EXPECT_LT(lag, 0.005);
    EXPECT_LT(moment, 0.03);
}

TEST(Rotor, AtRestTheLinearizedRotorHasTheBladesClampedFrequencies) {
    RotorOptions o = shortSpinUp();
    o.gravity = false;
    const examples::RotorCampbellPoint p = examples::calcRotorCampbell(o, {0.0}, 1).at(0);
    std::vector<double> all = p.flap;
    all.insert(all.end(), p.lag.begin(), p.lag.end());
    all.insert(all.end(), p.torsion.begin(), p.torsion.end());
    std::sort(all.begin(), all.end());
    // The blade model, reduced as the example does; inextensible, so its clamped frequencies
    // are those of K and M without the axial tip coordinate (index 0).
    ReductionOptions r = ReductionOptions::paper();
    r.elements = o.elements, r.axial = AxialModel::Inextensible;
    r.modeSelection = ModeSelection::PerFamily, r.normalModes = ReductionOptions::kAutomatic;
    r.modesPerFamily = {0, o.bendingModes, o.bendingModes, o.torsionModes};
    const ReducedBeam model(BeamDefinition::fromStationTable(o.bladeTable), r);
    const int n = model.getNumCoordinates() - 1;
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> exact(
        model.getStiffnessMatrix().bottomRightCorner(n, n),
        model.getModalMassMatrix().bottomRightCorner(n, n));
    ASSERT_EQ(int(all.size()), n);
    for (int i = 0; i < n; ++i)
        EXPECT_NEAR(all[i] / std::sqrt(exact.eigenvalues()(i)), 1, 1e-7) << "mode " << i;
}

TEST(Rotor, FlapStiffensWithSpeed) {
    const std::vector<examples::RotorCampbellPoint> diagram =
        examples::calcRotorCampbell(shortSpinUp(), {0.0, 3.0, 6.0});
    for (std::size_t i = 1; i < diagram.size(); ++i)
        EXPECT_GT(diagram[i].flap.at(0), diagram[i - 1].flap.at(0));
    // Southwell: omega^2 - omega_0^2 grows as Omega^2 (coefficient above 1 for flap with a
    // hub radius).
    const double s3 = (std::pow(diagram[1].flap[0], 2) - std::pow(diagram[0].flap[0], 2)) / 9;
    const double s6 = (std::pow(diagram[2].flap[0], 2) - std::pow(diagram[0].flap[0], 2)) / 36;
    EXPECT_GT(s3, 1);
    EXPECT_NEAR(s6 / s3, 1, 0.05);
}

TEST(Rotor, SpinUpMotionFollowsTheLawAndRefusesOtherMobilizers) {
    // flexbeam::prescribeSpinUp on a plain Pin: Simbody's prescribed q, u and udot are the
    // law's, and the law's rate and acceleration are its angle's derivatives.
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    const SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1)));
    SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    const SpinUpLaw law{6.0, 2.0};
    prescribeSpinUp(pin, law);
    SimTK::State state = system.realizeTopology();
    for (double t : {0.0, 0.3, 1.0, 1.9, 2.0, 3.5}) {
        state.setTime(t);
        system.realize(state, SimTK::Stage::Time);
        system.prescribe(state);
        system.realize(state, SimTK::Stage::Acceleration);
        double angle, rate, acceleration;
        law.evaluate(t, angle, rate, acceleration);
        EXPECT_DOUBLE_EQ(pin.getOneQ(state, 0), angle) << "t " << t;
        EXPECT_DOUBLE_EQ(pin.getOneU(state, 0), rate) << "t " << t;
        EXPECT_NEAR(pin.getOneUDot(state, 0), acceleration, 1e-12) << "t " << t;
        const double h = 1e-6;
        double a1, r1, c1, a0, r0, c0;
        law.evaluate(t + h, a1, r1, c1);
        law.evaluate(t - h, a0, r0, c0);
        if (t > 0 && std::abs(t - 2.0) > 1e-3) {  // smooth away from the start and the end
            EXPECT_NEAR((a1 - a0) / (2 * h), rate, 1e-8) << "t " << t;
            EXPECT_NEAR((r1 - r0) / (2 * h), acceleration, 1e-7) << "t " << t;
        }
    }
    double angle, rate, acceleration;
    law.evaluate(2.0, angle, rate, acceleration);
    EXPECT_DOUBLE_EQ(rate, 6.0);
    EXPECT_DOUBLE_EQ(acceleration, 0.0);
    EXPECT_DOUBLE_EQ(angle, 6.0 * 1.0);  // Omega (T - T / 2)
    law.evaluate(1.0, angle, rate, acceleration);
    EXPECT_NEAR(acceleration, 2 * 6.0 / 2.0, 1e-12);  // the peak, 2 Omega / T, at T / 2

    SimTK::MobilizedBody::Ball ball(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    EXPECT_THROW(prescribeSpinUp(ball, law), std::invalid_argument);
    EXPECT_THROW(prescribeSpinUp(pin, SpinUpLaw{1.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(prescribeSpinUp(pin, SpinUpLaw{std::nan(""), 1.0}), std::invalid_argument);
}

TEST(Rotor, RefusesBadOptions) {
    RotorOptions o = shortSpinUp();
    o.bladeTable = "/nonexistent/blade.csv";
    EXPECT_THROW(examples::runRotorSpinUp(o), std::invalid_argument);
    o = shortSpinUp();
    o.preconeDegrees = 40;
    EXPECT_THROW(examples::runRotorSpinUp(o), std::invalid_argument);
    o = shortSpinUp();
    o.spinUpTime = 0;
    EXPECT_THROW(examples::calcRotorCampbell(o, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace flexbeam
