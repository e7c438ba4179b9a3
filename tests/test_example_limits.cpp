// The examples refuse models whose construction would take minutes (issue #29, item 11):
// `campbell --elements 200 --modes 20 --torsion-modes 20` and the same on `rotor` ran past 60 s.
// It was cost, not a stall: building a beam's second-order inertia invariants costs about
// elements x coordinates^4 (66 coordinates: 1 GB, and 49 s at 100 elements on one core), once
// per spin point.

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "Campbell.h"
#include "Rotor.h"

namespace flexbeam {
namespace {

std::string refusal(const std::function<void()>& validate) {
    try {
        validate();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(ExampleLimits, CampbellRefusesAModelThatTakesMinutesToBuild) {
    examples::CampbellOptions o;
    o.elements = 200, o.bendingModes = 20, o.torsionModes = 20;
    const std::string why = refusal([&] { o.validate(); });
    EXPECT_NE(why.find("66 coordinates"), std::string::npos) << why;
    EXPECT_NE(why.find("elements"), std::string::npos) << why;
    o = examples::CampbellOptions();  // the defaults, and the 54 s run, stay accepted
    EXPECT_EQ(refusal([&] { o.validate(); }), "");
    o.elements = 50, o.bendingModes = 10, o.torsionModes = 10;
    EXPECT_EQ(refusal([&] { o.validate(); }), "");
}

TEST(ExampleLimits, RotorRefusesAModelThatTakesMinutesToBuild) {
    examples::RotorOptions o;
    o.bladeTable = "blade.csv";  // validate() reads only that it is given
    o.elements = 200, o.bendingModes = 20, o.torsionModes = 20;
    const std::string why = refusal([&] { o.validate(); });
    EXPECT_NE(why.find("66 coordinates"), std::string::npos) << why;
    o.elements = 12, o.bendingModes = 2, o.torsionModes = 1;  // the defaults
    EXPECT_EQ(refusal([&] { o.validate(); }), "");
}

}  // namespace
}  // namespace flexbeam
