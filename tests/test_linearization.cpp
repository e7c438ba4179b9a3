// Linearization of a whole system about a steady state (flexbeam/Linearization.h):
//  - native Simbody models with known answers: a pendulum's frequency, a damped slider's
//    frequency and damping ratio, a ball-jointed Free body (a Simbody constraint and a
//    quaternion: 6 tangent states, not 13);
//  - a clamped beam at rest has the reduced model's clamped frequencies, Dynamic and
//    Inextensible (whose constraint leaves no spurious real eigenvalue);
//  - a prescribed spinning hub is left out, its steady state found, and the beam stiffens;
//  - a mode state evolves under the full nonlinear equations as the linear mode says;
//  - mode deflections and families identify bending and torsion;
//  - bad input is refused;
//  - flexbeam/ParallelSweep.h: points computed in several threads, one System per point, give
//    bitwise the results of the sequential run; the lowest failing point's exception reaches
//    the caller; bad arguments are refused.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "SimbodyTestSupport.h"
#include "flexbeam/FlexibleBeam.h"
#include "flexbeam/Linearization.h"
#include "flexbeam/ParallelSweep.h"

namespace flexbeam {
namespace {

using namespace SimTK;
using test::BeamTestSystem;

std::vector<SystemMode> vibrationsAbove(const SystemLinearization& linear, double frequency) {
    std::vector<SystemMode> modes;
    for (const SystemMode& m : linear.getVibrationModes())
        if (m.frequency > frequency) modes.push_back(m);
    return modes;
}

TEST(Linearization, PendulumHasItsSmallOscillationFrequency) {
    BeamTestSystem s;  // no beams: the subsystem is empty
    Force::Gravity(s.forces, s.matter, -YAxis, 9.81);
    const double m = 2, l = 0.7, r = 0.1;
    // A solid sphere of radius r at distance l below the pin: I_O = m (l^2 + 2 r^2 / 5).
    const Body::Rigid bob(MassProperties(m, Vec3(0, -l, 0),
                                         m * UnitInertia::sphere(r).shiftFromCentroid(Vec3(0, -l, 0))));
    MobilizedBody::Pin pin(s.matter.Ground(), Transform(), bob, Transform());
    State state = s.system.realizeTopology();
    const SystemLinearization linear(s.beams, state);
    ASSERT_EQ(linear.getNumStates(), 2);
    const std::vector<SystemMode> modes = linear.getVibrationModes();
    ASSERT_EQ(modes.size(), 1u);
    const double omega = std::sqrt(m * 9.81 * l / (m * (l * l + 0.4 * r * r)));
    EXPECT_NEAR(modes[0].frequency / omega, 1, 1e-9);
    EXPECT_NEAR(modes[0].dampingRatio, 0, 1e-9);
    // The shape: angle and rate in quadrature, rate = i omega angle.
    const int q = state.getQStart() + pin.getFirstQIndex(state);
    const int u = state.getUStart() + pin.getFirstUIndex(state);
    const std::complex<double> ratio = modes[0].shape(u) / modes[0].shape(q);
    EXPECT_NEAR(ratio.real(), 0, 1e-7);
    EXPECT_NEAR(ratio.imag() / omega, 1, 1e-7);
}

TEST(Linearization, DampedSliderHasItsDampingRatio) {
    BeamTestSystem s;
    const double m = 3, k = 12, c = 1.2;  // omega_n = 2, zeta = c / (2 sqrt(k m)) = 0.1
    MobilizedBody::Slider slider(s.matter.Ground(), Transform(),
                                 Body::Rigid(MassProperties(m, Vec3(0), Inertia(1))), Transform());
    Force::MobilityLinearSpring(s.forces, slider, 0, k, 0.25);
    Force::MobilityLinearDamper(s.forces, slider, 0, c);
    State state = s.system.realizeTopology();
    slider.setOneQ(state, 0, 0.25);  // at the spring's rest length: a static equilibrium
    const SystemLinearization linear(s.beams, state);
    const std::vector<SystemMode> modes = linear.getVibrationModes();
    ASSERT_EQ(modes.size(), 1u);
    EXPECT_NEAR(modes[0].naturalFrequency, 2, 1e-8);
    EXPECT_NEAR(modes[0].dampingRatio, 0.1, 1e-8);
    EXPECT_NEAR(modes[0].frequency, 2 * std::sqrt(1 - 0.01), 1e-8);
}

TEST(Linearization, BallJointedFreeBodyKeepsOnlyItsTangentStates) {
    // A rigid body on a Free mobilizer (quaternion: 7 q, 6 u) held by a Ball constraint at a
    // point l above its centre of mass: a spherical pendulum, 3 rotational degrees of freedom.
    BeamTestSystem s;
    Force::Gravity(s.forces, s.matter, -YAxis, 9.81);
    const double m = 1.5, l = 0.5;
    const Inertia centroidal(0.02, 0.01, 0.03);  // about x, y (the vertical), z
    MobilizedBody::Free body(s.matter.Ground(), Transform(),
                             Body::Rigid(MassProperties(m, Vec3(0), centroidal)), Transform());
    Constraint::Ball(s.matter.Ground(), Vec3(0), body, Vec3(0, l, 0));
    State state = s.system.realizeTopology();
    s.system.realizeModel(state);
    body.setQToFitTranslation(state, Vec3(0, -l, 0));
    const SystemLinearization linear(s.beams, state);
    EXPECT_EQ(linear.getNumStates(), 6);
    // Swinging about x and about z: omega^2 = m g l / (I + m l^2); about the vertical the body
    // is neutral (zero eigenvalues).
    const std::vector<SystemMode> swings = vibrationsAbove(linear, 0.1);
    ASSERT_EQ(swings.size(), 2u);
    EXPECT_NEAR(swings[0].frequency, std::sqrt(m * 9.81 * l / (0.03 + m * l * l)), 1e-7);
    EXPECT_NEAR(swings[1].frequency, std::sqrt(m * 9.81 * l / (0.02 + m * l * l)), 1e-7);
}

/** A spatial beam clamped to Ground, no gravity. */
struct ClampedBeam : BeamTestSystem {
    ClampedBeam(const BeamSection& section, const ReductionOptions& reduction)
        : model(1.0, section, reduction),
          beam(beams, matter.updGround(), Transform(), model) {
        state = system.realizeTopology();
    }
    ReducedBeam model;
    FlexibleBeam beam;
    State state;
};

ReductionOptions reduction(AxialModel axial, int modes) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 8, o.normalModes = modes, o.axial = axial;
    return o;
}

TEST(Linearization, ClampedBeamAtRestHasTheModelsClampedFrequencies) {
    const ClampedBeam dynamic(test::softSection(1), reduction(AxialModel::Dynamic, 3));
    const SystemLinearization linear(dynamic.beams, dynamic.state);
    const int n = dynamic.model.getNumCoordinates();
    EXPECT_EQ(linear.getNumStates(), 2 * n);  // tip mobilities and modes, with their rates
    const std::vector<SystemMode> modes = linear.getVibrationModes();
    ASSERT_EQ(int(modes.size()), n);
    const Eigen::VectorXd exact = dynamic.model.calcClampedFrequencies(n);
    for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(modes[i].frequency / exact(i), 1, 1e-7) << "mode " << i;
        EXPECT_NEAR(modes[i].dampingRatio, 0, 1e-7) << "mode " << i;
    }
}

TEST(Linearization, InextensibleBeamHasNoSpuriousConstraintEigenvalues) {
    const ClampedBeam inextensible(test::softSection(1), reduction(AxialModel::Inextensible, 3));
    const SystemLinearization linear(inextensible.beams, inextensible.state);
    const int n = inextensible.model.getNumCoordinates() - 1;  // the axial tip coordinate is not
    EXPECT_EQ(linear.getNumStates(), 2 * n);
    // Every eigenvalue is a vibration (the stabilization's real -alpha, -2alpha are gone).
    EXPECT_EQ(int(linear.getModes().size()), n);
    const std::vector<SystemMode> modes = linear.getVibrationModes();
    ASSERT_EQ(int(modes.size()), n);
    // The model's K and M without the axial boundary coordinate (index 0).
    const Eigen::MatrixXd K = inextensible.model.getStiffnessMatrix().bottomRightCorner(n, n);
    const Eigen::MatrixXd M = inextensible.model.getModalMassMatrix().bottomRightCorner(n, n);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> exact(K, M);
    for (int i = 0; i < n; ++i)
        EXPECT_NEAR(modes[i].frequency / std::sqrt(exact.eigenvalues()(i)), 1, 1e-7) << i;
}

/** A spatial inextensible beam clamped to a hub spinning steadily about b3 (flap, along b3,
is out of the plane of rotation). */
struct SpinningBeam : BeamTestSystem {
    explicit SpinningBeam(double spin)
        : model(1.0, test::softSection(1), reduction(AxialModel::Inextensible, 4)),
          hub(matter.Ground(), Transform(),
              Body::Rigid(MassProperties(1, Vec3(0), Inertia(1))), Transform()),
          beam(beams, hub, Transform(), model) {
        Motion::Steady(hub, spin);
        state = system.realizeTopology();
    }
    ReducedBeam model;
    MobilizedBody::Pin hub;
    FlexibleBeam beam;
    State state;
};

double lowestFlapFrequency(const SpinningBeam& spinning, const SystemLinearization& linear) {
    for (const SystemMode& mode : linear.getVibrationModes())
        if (spinning.beam.classifyMode(linear, mode) == ModeFamily::BendingB3) return mode.frequency;
    return 0;
}

TEST(Linearization, SpinningHubIsLeftOutAndTheSteadyBeamStiffens) {
    // Flap: EI2 = 15, rho A = 2.5, L = 1, so delta = Omega / sqrt(EI2 / (rho A L^4)) = 2 at
    // this spin, where Wright et al. (1982) give lambda_1 = 4.1373 against 3.5160 at rest.
    const double scale = std::sqrt(15 / 2.5), spin = 2 * scale;
    SpinningBeam spinning(spin);
    const SteadyStateResult steady = solveSteadyState(spinning.beams, spinning.state);
    ASSERT_TRUE(steady.converged);
    EXPECT_LE(steady.residual, 1e-10);
    spinning.system.realize(spinning.state, Stage::Velocity);
    EXPECT_LT(spinning.beam.calcElasticRates(spinning.state).lpNorm<Eigen::Infinity>(), 1e-9);

    const SystemLinearization linear(spinning.beams, spinning.state);
    const int n = spinning.model.getNumCoordinates() - 1;  // less the axial tip coordinate
    EXPECT_EQ(linear.getNumStates(), 2 * n);  // the hub's angle and rate are not states
    const int hubQ = spinning.state.getQStart() + spinning.hub.getFirstQIndex(spinning.state);
    const int hubU = spinning.state.getUStart() + spinning.hub.getFirstUIndex(spinning.state);
    for (SystemYIndex y : linear.getFreeStates()) {
        EXPECT_NE(int(y), hubQ);
        EXPECT_NE(int(y), hubU);
    }
    SpinningBeam atRest(0);
    const SystemLinearization rest(atRest.beams, atRest.state);
    // The ratio cancels most of what the model adds to the Euler-Bernoulli reference (rotary
    // inertia, discretization).
    EXPECT_NEAR(lowestFlapFrequency(spinning, linear) / lowestFlapFrequency(atRest, rest),
                4.1373 / 3.5160, 2e-3);
    for (const SystemMode& mode : linear.getVibrationModes())
        EXPECT_NEAR(mode.dampingRatio, 0, 1e-7);  // Coriolis does not damp
}

TEST(Linearization, SteadyStateOfAnExtensibleSpinningBeamIsTheCentrifugalStretch) {
    // The Dynamic axis stretches under N(x) = rho A Omega^2 (L^2 - x^2) / 2: at the tip
    // u(L) = rho A Omega^2 L^3 / (3 EA), which the reduction's linear static axial shape gives
    // exactly; the stretch's own centrifugal load adds O(rho A Omega^2 L^2 / EA) = 3e-3.
    test::BeamTestSystem s;
    const ReducedBeam model(1.0, test::softSection(1), reduction(AxialModel::Dynamic, 2));
    MobilizedBody::Pin hub(s.matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(1, Vec3(0), Inertia(1))), Transform());
    FlexibleBeam beam(s.beams, hub, Transform(), model);
    const double spin = 2;
    Motion::Steady(hub, spin);
    State state = s.system.realizeTopology();
    const SteadyStateResult steady = solveSteadyState(s.beams, state);
    ASSERT_TRUE(steady.converged);
    EXPECT_GE(steady.iterations, 1);  // the undeformed beam was not steady
    s.system.realize(state, Stage::Position);
    const double stretch = beam.calcTipTransformInBeamFrame(state).p()[0] - 1;
    EXPECT_NEAR(stretch / (2.5 * spin * spin / (3 * 3.0e3)), 1, 5e-3);
}

TEST(Linearization, ModeStateEvolvesAsTheLinearModeSays) {
    // Released in a mode with a small amplitude, the full nonlinear system follows
    // Re(shape e^(lambda t)) up to the amplitude squared.
    ClampedBeam clamped(test::softSection(1), reduction(AxialModel::Dynamic, 2));
    const SystemLinearization linear(clamped.beams, clamped.state);
    const SystemMode mode = linear.getVibrationModes()[0];
    const double amplitude = 1e-4, t = 0.3 * 2 * Pi / mode.frequency;
    State state = linear.calcModeState(mode, amplitude);
    RungeKuttaMersonIntegrator integrator(clamped.system);
    integrator.setAccuracy(1e-11);
    integrator.initialize(state);
    test::advanceTo(integrator, t);
    const Vector& y = integrator.getState().getY();
    const std::complex<double> evolution = std::exp(mode.eigenvalue * t);
    double largestError = 0, largestMotion = 0;
    for (int i = 0; i < y.size(); ++i) {
        const double linearPrediction =
            linear.getState().getY()[i] + amplitude * (mode.shape(i) * evolution).real();
        largestError = std::max(largestError, std::abs(y[i] - linearPrediction));
        largestMotion = std::max(largestMotion, std::abs(y[i] - linear.getState().getY()[i]));
    }
    EXPECT_GT(largestMotion, 0.1 * amplitude);
    EXPECT_LT(largestError, 1e-3 * amplitude);
}

TEST(Linearization, ModeDeflectionAndFamiliesTellBendingFromTorsion) {
    // A section softer along b3 (EI2 < EI3) with one torsion mode kept.
    ReductionOptions o = reduction(AxialModel::Dynamic, 0);
    o.modeSelection = ModeSelection::PerFamily, o.normalModes = ReductionOptions::kAutomatic;
    o.modesPerFamily = {0, 2, 2, 1};
    ClampedBeam clamped(test::softSection(1), o);
    const SystemLinearization linear(clamped.beams, clamped.state);
    const std::vector<SystemMode> modes = linear.getVibrationModes();
    // The lowest: bending along b3 (EI2 = 15 against EI3 = 40): the tip moves along b3.
    EXPECT_EQ(clamped.beam.classifyMode(linear, modes[0]), ModeFamily::BendingB3);
    const auto tip = clamped.beam.calcModeDeflection(linear, modes[0], 1.0);
    EXPECT_GT(std::abs(tip(5)), 100 * std::abs(tip(4)));
    EXPECT_GT(std::abs(tip(5)), 100 * std::abs(tip(0)));
    const std::array<double, 4> energy = clamped.beam.calcModeFamilyEnergies(linear, modes[0]);
    const double total = energy[0] + energy[1] + energy[2] + energy[3];
    EXPECT_GT(energy[int(ModeFamily::BendingB3)], 0.99 * total);
    EXPECT_EQ(clamped.beam.classifyMode(linear, modes[1]), ModeFamily::BendingB2);
    // The torsion mode kept shows as a torsion family mode of the system.
    int torsion = 0;
    for (const SystemMode& m : modes)
        if (clamped.beam.classifyMode(linear, m) == ModeFamily::Torsion) ++torsion;
    EXPECT_GE(torsion, 1);
    // All modes at once give what each alone gives.
    const std::vector<std::array<double, 4>> batch = clamped.beam.calcModeFamilyEnergies(linear, modes);
    ASSERT_EQ(batch.size(), modes.size());
    for (std::size_t m = 0; m < modes.size(); m += 3) {
        const std::array<double, 4> single = clamped.beam.calcModeFamilyEnergies(linear, modes[m]);
        for (int f = 0; f < 4; ++f) EXPECT_EQ(batch[m][f], single[f]) << "mode " << m;
    }
    const std::vector<ModeFamily> families = clamped.beam.classifyModes(linear, modes);
    for (std::size_t m = 0; m < modes.size(); ++m)
        EXPECT_EQ(families[m], clamped.beam.classifyMode(linear, modes[m])) << "mode " << m;
    // At the root the section is clamped: no deflection.
    EXPECT_LT(clamped.beam.calcModeDeflection(linear, modes[0], 0.0).norm(), 1e-9);
}

TEST(Linearization, RefusesBadInput) {
    ClampedBeam clamped(test::softSection(1), reduction(AxialModel::Dynamic, 2));
    LinearizationOptions bad;
    bad.stateStep = 0;
    EXPECT_THROW(SystemLinearization(clamped.beams, clamped.state, bad), std::invalid_argument);
    bad.stateStep = std::nan("");
    EXPECT_THROW(SystemLinearization(clamped.beams, clamped.state, bad), std::invalid_argument);
    bad = LinearizationOptions();
    bad.cyclicCoordinates = {QIndex(1000)};
    EXPECT_THROW(SystemLinearization(clamped.beams, clamped.state, bad), std::invalid_argument);

    ClampedBeam other(test::softSection(1), reduction(AxialModel::Dynamic, 3));
    EXPECT_THROW(SystemLinearization(clamped.beams, other.state), std::invalid_argument);

    const SystemLinearization linear(clamped.beams, clamped.state);
    const SystemLinearization otherLinear(other.beams, other.state);
    const SystemMode foreign = otherLinear.getVibrationModes()[0];
    EXPECT_THROW(linear.calcModeState(foreign, 1e-3), std::invalid_argument);
    EXPECT_THROW(linear.calcModeState(linear.getModes()[0], std::nan("")), std::invalid_argument);
    EXPECT_THROW(clamped.beam.calcModeDeflection(otherLinear, foreign, 0.5), std::invalid_argument);
    EXPECT_THROW(clamped.beam.calcModeDeflection(linear, linear.getModes()[0], 1.5),
                 std::invalid_argument);

    State nan = clamped.state;
    nan.updZ()[0] = std::nan("");
    EXPECT_THROW(SystemLinearization(clamped.beams, nan), std::exception);

    SteadyStateOptions steady;
    steady.tolerance = -1;
    EXPECT_THROW(solveSteadyState(clamped.beams, clamped.state, steady), std::invalid_argument);
    steady = SteadyStateOptions();
    steady.maxIterations = 0;
    EXPECT_THROW(solveSteadyState(clamped.beams, clamped.state, steady), std::invalid_argument);
}

/** One point of a study: a spatial beam on a hub spun up to `spin` about the vertical with
gravity, integrated for 0.2 s, then linearized at its steady state. Everything that changes is
built here, for this point alone. */
std::vector<double> runPoint(const ReducedBeam& model, double spin) {
    test::BeamTestSystem s;
    Force::Gravity(s.forces, s.matter, -ZAxis, 9.81);
    MobilizedBody::Pin hub(s.matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(1, Vec3(0), Inertia(1))), Transform());
    Motion::Steady(hub, spin);
    FlexibleBeam beam(s.beams, hub, Transform(), model);
    State state = s.system.realizeTopology();
    RungeKuttaMersonIntegrator integrator(s.system);
    integrator.setAccuracy(1e-6);
    integrator.initialize(state);
    test::advanceTo(integrator, 0.2);
    std::vector<double> result;
    const Vector& y = integrator.getState().getY();
    for (int i = 0; i < y.size(); ++i) result.push_back(y[i]);
    State steady = integrator.getState();
    solveSteadyState(s.beams, steady);
    for (const SystemMode& mode : SystemLinearization(s.beams, steady).getVibrationModes())
        result.push_back(mode.frequency);
    return result;
}

TEST(ParallelSweep, ThreadsGiveBitwiseTheSequentialResults) {
    ReductionOptions o = ReductionOptions::paper();
    o.elements = 6, o.normalModes = 2;
    const ReducedBeam model(1.0, test::softSection(1), o);  // shared: it is immutable
    const std::vector<double> spins = {0.5, 2, 4, 6};
    const std::function<std::vector<double>(int)> point = [&](int i) {
        return runPoint(model, spins[i]);
    };
    const auto sequential = sweepInParallel(int(spins.size()), point, 1);
    const auto parallel = sweepInParallel(int(spins.size()), point, 4);
    ASSERT_EQ(parallel.size(), sequential.size());
    for (std::size_t i = 0; i < spins.size(); ++i) {
        ASSERT_FALSE(sequential[i].empty());
        EXPECT_EQ(parallel[i], sequential[i]) << "point " << i;  // bitwise
    }
    // The points differ: the sweep did not compute one point four times.
    EXPECT_NE(sequential[0], sequential[3]);
}

TEST(ParallelSweep, TheLowestFailingPointsExceptionReachesTheCaller) {
    const std::function<int(int)> point = [](int i) {
        if (i >= 3) throw std::runtime_error("point " + std::to_string(i));
        return i;
    };
    for (int threads : {1, 3}) {
        try {
            sweepInParallel(8, point, threads);
            ADD_FAILURE() << "no exception with " << threads << " threads";
        } catch (const std::runtime_error& e) {
            // Sequentially the first failure is point 3; in parallel any point >= 3 that ran
            // may fail first, and the lowest of those is kept.
            if (threads == 1) {
                EXPECT_STREQ(e.what(), "point 3");
            }
        }
    }
    const std::vector<int> all = sweepInParallel<int>(5, [](int i) { return i * i; }, 2);
    EXPECT_EQ(all, (std::vector<int>{0, 1, 4, 9, 16}));
}

TEST(ParallelSweep, RefusesBadArguments) {
    const std::function<int(int)> point = [](int i) { return i; };
    EXPECT_THROW(sweepInParallel(-1, point), std::invalid_argument);
    EXPECT_THROW(sweepInParallel(3, point, -2), std::invalid_argument);
    EXPECT_TRUE(sweepInParallel(0, point).empty());
}

}  // namespace
}  // namespace flexbeam
