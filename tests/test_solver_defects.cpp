// Defects of the steady-state, statics and linearization solvers (issue #29):
//  - solveSteadyState on a rigid pendulum under Force::Gravity converges quadratically to the
//    hanging state, and a failed solve leaves the state at its best iterate, not far away;
//  - statics says when the equilibrium it found is unstable or beyond the model's validity
//    range;
//  - SystemLinearization refuses difference steps that give wrong frequencies.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <vector>

#include "SimbodyTestSupport.h"
#include "flexbeam/Linearization.h"

namespace flexbeam {
namespace {

using namespace SimTK;

/** A point-like bob of 1 kg at (0, -1, 0) of a Pin from Ground, under Force::Gravity. */
struct RigidPendulum : test::BeamTestSystem {
    RigidPendulum()
        : pin(matter.Ground(), Transform(),
              Body::Rigid(MassProperties(1, Vec3(0, -1, 0), Inertia(Vec3(0, -1, 0), 1) +
                                                                Inertia(1e-3))),
              Transform()) {
        Force::Gravity(forces, matter, -YAxis, 9.81);
        state = system.realizeTopology();
    }
    MobilizedBody::Pin pin;
    State state;
};

/** The residual after each number of iterations 0, 1, ... up to convergence (each a fresh
solve from `start` limited to that many). */
std::vector<double> residualHistory(const FlexibleBeamSubsystem& beams, const State& start,
                                    int most) {
    std::vector<double> residuals;
    for (int k = 0; k <= most; ++k) {
        State s = start;
        SteadyStateOptions o;
        o.maxIterations = std::max(k, 1);
        if (k == 0) o.tolerance = 1e300;  // only the start's residual
        const SteadyStateResult r = solveSteadyState(beams, s, o);
        residuals.push_back(r.residual);
        if (r.converged && k > 0) break;
    }
    return residuals;
}

/** Once the residual is below `scale`, each iteration at least squares it relative to
`scale`, down to the round-off floor (1e-12 above it). */
void expectQuadratic(const std::vector<double>& residuals, double scale) {
    for (std::size_t k = 0; k + 1 < residuals.size(); ++k) {
        const double r = residuals[k] / scale;
        if (r < 1) {
            EXPECT_LE(residuals[k + 1] / scale, r * r + 1e-12) << "iteration " << k;
        }
    }
}

TEST(SteadyStateDefects, RigidPendulumUnderGravityConvergesQuadratically) {
    for (const auto& start : {std::pair<double, double>(0.1, 0), {1.0, 3.0}}) {
        RigidPendulum p;
        p.pin.setOneQ(p.state, 0, start.first);
        p.pin.setOneU(p.state, 0, start.second);
        const SteadyStateResult r = solveSteadyState(p.beams, p.state);
        EXPECT_TRUE(r.converged) << "from q = " << start.first << ": residual " << r.residual;
        EXPECT_LE(r.iterations, 8);
        EXPECT_NEAR(p.pin.getOneQ(p.state, 0), 0, 1e-9);
        EXPECT_NEAR(p.pin.getOneU(p.state, 0), 0, 1e-9);
        // Newton's rate (rad/s^2 here).
        RigidPendulum fresh;
        fresh.pin.setOneQ(fresh.state, 0, start.first);
        fresh.pin.setOneU(fresh.state, 0, start.second);
        expectQuadratic(residualHistory(fresh.beams, fresh.state, 12), 1);
    }
}

TEST(SteadyStateDefects, PendulumCarryingABeamConvergesQuadratically) {
    ReductionOptions o;
    o.elements = 6, o.normalModes = 2;
    test::FlexiblePendulum p(test::softSection(1), o);
    p.beam->getFrameBody().setOneU(p.state, 0, 0.0);  // from rest at 0.4 rad
    const std::vector<double> h = residualHistory(p.beams, p.state, 12);
    EXPECT_LE(h.size(), 8u);
    EXPECT_LE(h.back(), 1e-10);
    expectQuadratic(h, 1);
}

/** The largest |dx/dt| of the pendulum's two states. */
double pendulumResidual(const RigidPendulum& p, const State& state) {
    State s = state;
    p.system.realize(s, Stage::Acceleration);
    return std::max(std::abs(s.getQDot()[0]), std::abs(s.getUDot()[0]));
}

TEST(SteadyStateDefects, FailedSolveLeavesTheStateAtItsBestIterate) {
    // A constant 20 N m on the pin beats the largest gravity moment, 9.81 N m: no steady state.
    // The residual is least at q = pi/2; the state must not be sent far away.
    RigidPendulum p;
    Force::MobilityConstantForce(p.forces, p.pin, 0, 20);
    p.state = p.system.realizeTopology();
    p.pin.setOneQ(p.state, 0, 0.1);
    const double start = pendulumResidual(p, p.state);
    const SteadyStateResult r = solveSteadyState(p.beams, p.state);
    EXPECT_FALSE(r.converged);
    EXPECT_LE(r.residual, start);
    EXPECT_NEAR(r.residual, pendulumResidual(p, p.state), 1e-12 * start);
    EXPECT_GT(p.pin.getOneQ(p.state, 0), 0.1 - 1e-12);  // went towards pi/2, not past pi
    EXPECT_LT(p.pin.getOneQ(p.state, 0), 3.15);
}

}  // namespace
}  // namespace flexbeam
