// The Princeton beam (paper §3.2) with 5 beams in series against the public reference points
// of an ANSYS beam model (Obrezkov et al. 2022) at 8.896 N, within 2 % on flap (our model has no
// shear deformation and is slightly stiffer); the bending-torsion coupling must twist the tip,
// which any linear model would leave at zero.

#include <gtest/gtest.h>

#include <cmath>

#include "Princeton.h"

namespace flexbeam {
namespace {

TEST(Princeton, FiveBeamsMatchTheReferenceAt8896mN) {
    const examples::PrincetonTip at45 = examples::solvePrinceton(8.896, 45, 5, 2);
    ASSERT_TRUE(at45.converged) << at45.residual;
    EXPECT_TRUE(at45.withinValidityRange);
    EXPECT_NEAR(std::abs(at45.flap) / 0.10899, 1, 0.02);
    EXPECT_NEAR(std::abs(at45.lag) / 0.008837, 1, 0.05);
    EXPECT_GT(std::abs(at45.twistDeg), 0.5);  // geometric bending-torsion coupling
    const examples::PrincetonTip at90 = examples::solvePrinceton(8.896, 90, 5, 2);
    ASSERT_TRUE(at90.converged) << at90.residual;
    EXPECT_NEAR(std::abs(at90.flap) / 0.14625, 1, 0.02);
    EXPECT_LT(std::abs(at90.twistDeg), 1e-6);  // symmetric case: no twist
}

}  // namespace
}  // namespace flexbeam
