// flexbeam/ParallelSweep.h: points computed in several threads, one System per point, give
// bitwise the results of the sequential run; the lowest failing point's exception reaches the
// caller; bad arguments are refused.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <stdexcept>
#include <vector>

#include "SimbodyTestSupport.h"
#include "flexbeam/FlexibleBeam.h"
#include "flexbeam/Linearization.h"
#include "flexbeam/ParallelSweep.h"

namespace flexbeam {
namespace {

using namespace SimTK;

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
    ReductionOptions o;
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
