// The benchmark's baseline (benchmarks/RigidChainSpinUp.h), checked before it is trusted as the
// reference: its joint springs are the trapezoidal rule of the bending energy, so a small tip
// load deflects the chain by PL^3/3EI (1 + 1/(2N^2)) exactly, and the spin-up converges as
// 1/N^2 (the assumption behind the Richardson reference).

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <stdexcept>

#include "RigidChainSpinUp.h"
#include "RootMomentConvergence.h"

namespace flexbeam {
namespace {

using namespace SimTK;

const double kE = 6.8952e10;

/** Tip deflection of the chain clamped to Ground under a small transverse tip force, by Newton
on Simbody's generalized forces (springs plus the force mapped through the Jacobian). */
double staticTipDeflection(int segments, double force) {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    const benchmarks::RigidChain chain =
        benchmarks::addRigidChain(forces, matter.Ground(), segments, kE);
    Force::ConstantForce(forces, chain.segments.back(), chain.tipStation, Vec3(0, force, 0));
    State s = system.realizeTopology();
    system.realizeModel(s);
    const auto generalizedForce = [&](const Vector& q) {
        s.updQ() = q;
        system.realize(s, Stage::Dynamics);
        Vector f;
        matter.multiplyBySystemJacobianTranspose(s, system.getRigidBodyForces(s, Stage::Dynamics), f);
        return Vector(f + system.getMobilityForces(s, Stage::Dynamics));
    };
    Vector q(s.getNQ(), 0.0);
    for (int iteration = 0; iteration < 10; ++iteration) {
        const Vector f = generalizedForce(q);
        Matrix J(q.size(), q.size());
        for (int k = 0; k < q.size(); ++k) {
            Vector plus = q, minus = q;
            plus[k] += 1e-7, minus[k] -= 1e-7;
            J(k) = (generalizedForce(plus) - generalizedForce(minus)) / 2e-7;
        }
        Vector step;
        FactorLU(J).solve(f, step);
        q -= step;
    }
    generalizedForce(q);
    return chain.segments.back().findStationLocationInGround(s, chain.tipStation)[1];
}

TEST(RigidChain, StaticTipDeflectionIsTheTrapezoidalRule) {
    const double L = examples::kSpinUpLength, EI = kE * examples::kSpinUpSecondMoment;
    const double P = 1e-4 * 3 * EI / (L * L * L);  // deflection 1e-4 L: linear to ~1e-8
    for (int n : {1, 4, 16}) {
        const double ratio = staticTipDeflection(n, P) / (P * L * L * L / (3 * EI));
        EXPECT_NEAR(ratio, 1 + 0.5 / (n * n), 1e-6) << n << " segments";
    }
}

TEST(RigidChain, SpinUpConvergesAsOneOverNSquared) {
    // Over the first 4 s (the deflection reaches about -0.32 m) the successive differences of the
    // peak shrink by 4 per doubling.
    double peak[3];
    for (int i = 0; i < 3; ++i) {
        benchmarks::RigidChainOptions o;
        o.segments = 4 << i, o.run.duration = 4;
        peak[i] = benchmarks::runRigidChainSpinUp(o).maxDeflection;
    }
    EXPECT_LT(peak[0], -0.1);
    EXPECT_NEAR((peak[0] - peak[1]) / (peak[1] - peak[2]), 4, 0.3);
}

TEST(RigidChain, RejectsBadOptions) {
    benchmarks::RigidChainOptions o;
    o.segments = 0;
    EXPECT_THROW(benchmarks::runRigidChainSpinUp(o), std::invalid_argument);
    o = benchmarks::RigidChainOptions();
    o.run.duration = 0;
    EXPECT_THROW(benchmarks::runRigidChainSpinUp(o), std::invalid_argument);
    o = benchmarks::RigidChainOptions();
    o.run.integrator = "euler";
    EXPECT_THROW(benchmarks::runRigidChainSpinUp(o), std::invalid_argument);
}

TEST(RigidChain, BeamRootMomentMatchesTheChainsAndConvergesWithModesAndBeams) {
    // The spin-up's root bending moment over its first 7 s (peak near 6.8 s): FlexBeam's elastic
    // EI v''(0) against the chains' root-joint moment extrapolated to zero segment length
    // (RootMomentConvergence.h). The beam's root moment carries the modal truncation of the
    // distributed inertial load, so it must approach the reference as modes or beams are added.
    const benchmarks::RootMomentStudy study =
        benchmarks::studyRootMoment(7, {8, 16}, {{1, 2}, {1, 4}, {2, 2}, {3, 1}});
    EXPECT_NEAR(study.referencePeak, study.chainPeaks.back(), 1e-3 * std::abs(study.referencePeak));
    const auto& r = study.beams;  // 1x2, 1x4, 2x2, 3x1 (4x2 would take 8 s undamped)
    EXPECT_LT(std::abs(r[0].peakError), 0.025);
    EXPECT_LT(r[0].historyError, 0.04);
    EXPECT_LT(std::abs(r[3].peakError), 0.003);
    EXPECT_LT(r[3].historyError, 0.005);
    EXPECT_LT(r[1].historyError, r[0].historyError);  // more modes
    EXPECT_LT(r[2].historyError, r[0].historyError);  // more beams
    EXPECT_LT(r[3].historyError, r[2].historyError);
}

}  // namespace
}  // namespace flexbeam
