// The Princeton beam (paper §3.2) with 5 beams in series against the public reference points
// of an ANSYS beam model (Obrezkov et al. 2022) at 8.896 N, within 2 % on flap (our model has no
// shear deformation and is slightly stiffer); the bending-torsion coupling must twist the tip,
// which any linear model would leave at zero. Statics of ten inextensible beams in series, whose
// projected coordinates once stalled the solver (residuals up to 5e2 with a differenced
// gradient), converges to the tolerance and agrees with the dynamic axial model.

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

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

TEST(Princeton, TenInextensibleBeamsConvergeToTheDynamicAxialAnswer) {
    // The cases that did not converge with the differenced gradient (8.896 N at 15 and 30 deg,
    // 13.345 N at 30 and 45 deg).
    for (const auto& c : {std::make_pair(8.896, 15), std::make_pair(8.896, 30),
                          std::make_pair(13.345, 30), std::make_pair(13.345, 45)}) {
        const examples::PrincetonTip inextensible = examples::solvePrinceton(
            c.first, c.second, 10, 2, 1e-6, AxialModel::Inextensible);
        ASSERT_TRUE(inextensible.converged) << c.first << " N, " << c.second << " deg";
        EXPECT_LT(inextensible.residual, 1e-6) << c.first << " N, " << c.second << " deg";
        const examples::PrincetonTip dynamic = examples::solvePrinceton(c.first, c.second, 10, 2);
        ASSERT_TRUE(dynamic.converged);
        // The axial strain the dynamic model adds is of order load / EA ~ 1e-6.
        EXPECT_NEAR(inextensible.flap, dynamic.flap, 1e-5 * std::abs(dynamic.flap) + 1e-7);
        EXPECT_NEAR(inextensible.lag, dynamic.lag, 1e-5 * std::abs(dynamic.lag) + 1e-7);
        EXPECT_NEAR(inextensible.twistDeg, dynamic.twistDeg, 1e-4 * std::abs(dynamic.twistDeg));
    }
}

}  // namespace
}  // namespace flexbeam
