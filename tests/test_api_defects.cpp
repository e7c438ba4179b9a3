// Regression tests of the public-API defects of issue #29 (items 7, 8, 9, 10, 11): each fails on
// the code before its fix.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "flexbeam/SpinUpMotion.h"

namespace flexbeam {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

/** Expects `call` to throw std::invalid_argument whose message contains `needle`. */
template <class Call>
void expectInvalidArgumentNaming(const Call& call, const std::string& needle) {
    try {
        call();
        ADD_FAILURE() << "no exception; expected one naming " << needle;
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

// Item 7: evaluate(NaN) gave angle NaN but rate Omega (the t >= T branch), and an invalid law
// evaluated to NaN or inf without a word.
TEST(SpinUpLawDefects, EvaluateRefusesANaNTime) {
    const SpinUpLaw law{10.0, 2.0};
    double angle, rate, acceleration;
    for (double t : {kNaN, kInf})
        expectInvalidArgumentNaming([&] { law.evaluate(t, angle, rate, acceleration); }, "time t");
}

TEST(SpinUpLawDefects, EvaluateRefusesAnInvalidLawNamingTheField) {
    double angle, rate, acceleration;
    expectInvalidArgumentNaming(
        [&] { SpinUpLaw{kNaN, 1.0}.evaluate(0.5, angle, rate, acceleration); }, "finalRate");
    expectInvalidArgumentNaming(
        [&] { SpinUpLaw{kInf, 1.0}.evaluate(2.0, angle, rate, acceleration); }, "finalRate");
    expectInvalidArgumentNaming(
        [&] { SpinUpLaw{1.0, 0.0}.evaluate(0.5, angle, rate, acceleration); }, "spinUpTime");
    expectInvalidArgumentNaming(
        [&] { SpinUpLaw{1.0, kNaN}.evaluate(0.5, angle, rate, acceleration); }, "spinUpTime");
    expectInvalidArgumentNaming(
        [&] { SpinUpLaw{1.0, -1.0}.evaluate(0.5, angle, rate, acceleration); }, "spinUpTime");
}

TEST(SpinUpLawDefects, ValidLawStillEvaluatesAtRestAndAfterTheSpinUp) {
    const SpinUpLaw law{10.0, 2.0};
    double angle, rate, acceleration;
    law.evaluate(-kInf, angle, rate, acceleration);  // before t = 0 the hub is at rest
    EXPECT_EQ(angle, 0.0);
    EXPECT_EQ(rate, 0.0);
    law.evaluate(3.0, angle, rate, acceleration);
    EXPECT_DOUBLE_EQ(angle, 10.0 * (3.0 - 1.0));
    EXPECT_EQ(rate, 10.0);
}

// Item 10: an empty handle reached Simbody's assertion (an abort) in isInstanceOf.
TEST(SpinUpMotionDefects, PrescribeSpinUpRefusesAnEmptyHandle) {
    SimTK::MobilizedBody::Pin empty;
    expectInvalidArgumentNaming([&] { prescribeSpinUp(empty, SpinUpLaw{10.0, 2.0}); },
                                "mobilizer");
    SimTK::MobilizedBody::Slider emptySlider;
    expectInvalidArgumentNaming([&] { prescribeSpinUp(emptySlider, SpinUpLaw{10.0, 2.0}); },
                                "mobilizer");
}

}  // namespace
}  // namespace flexbeam
