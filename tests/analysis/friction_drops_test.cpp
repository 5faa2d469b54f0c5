#include <gtest/gtest.h>

#include <cmath>

#include "analysis/friction_drops.h"

using namespace gouge::analysis;

TEST(SignTest, ExactBinomialTails) {
  // 0 of 10: 2 / 2^10; 2 of 10: 2 (1 + 10 + 45) / 2^10; an even split is never significant.
  EXPECT_NEAR(sign_test_two_sided_p(0, 10), 2.0 / 1024.0, 1e-15);
  EXPECT_NEAR(sign_test_two_sided_p(10, 10), 2.0 / 1024.0, 1e-15);
  EXPECT_NEAR(sign_test_two_sided_p(2, 10), 112.0 / 1024.0, 1e-14);
  EXPECT_DOUBLE_EQ(sign_test_two_sided_p(2, 4), 1.0);
  EXPECT_DOUBLE_EQ(sign_test_two_sided_p(0, 0), 1.0);
  // Large n stays finite: 30 of 100 is 2 sum_{j<=30} C(100, j) / 2^100 = 7.850e-5.
  EXPECT_NEAR(sign_test_two_sided_p(30, 100), 7.85014e-5, 1e-9);
}

TEST(FrictionDropResponse, CountsRisesAndFallsAtDropsOnly) {
  // Friction falls at pairs 0-1, 2-3, 4-5 and rises at 1-2, 3-4.
  const std::vector<double> mu{0.40, 0.30, 0.35, 0.25, 0.30, 0.20};
  const std::vector<double> kp1{100, 150, 120, 200, 180, 260};  // rises at every drop
  const FrictionDropResponse r = friction_drop_response("K_plus_1", mu, kp1);
  EXPECT_EQ(r.metric, "K_plus_1");
  EXPECT_EQ(r.drops, 3u);
  EXPECT_EQ(r.rises, 3u);
  EXPECT_EQ(r.falls, 0u);
  EXPECT_DOUBLE_EQ(r.sign_test_p, 0.25);
  // Increments: d K+1 = 50, -30, 80, -20, 80 against d mu = -0.1, 0.05, -0.1, 0.05, -0.1. By
  // hand: deviations from the means (32, -0.04) give sum dx dy = -17.1, sum dx^2 = 11480,
  // sum dy^2 = 0.027, r = -17.1 / sqrt(309.96) = -0.971277.
  EXPECT_EQ(r.increments.n, 5u);
  EXPECT_NEAR(r.increments.r, -0.971277, 1e-6);
}

TEST(Pearson, MatchesHandComputedValues) {
  EXPECT_NEAR(pearson({1, 2, 3, 4, 5}, {3, 5, 7, 9, 11}).r, 1.0, 1e-15);   // y = 2x + 1
  EXPECT_NEAR(pearson({1, 2, 3, 4, 5}, {10, 8, 6, 4, 2}).r, -1.0, 1e-15);  // y = 12 - 2x
  // x = 1..4, y = 1, 3, 2, 5: sum dx dy = 5.5, sum dx^2 = 5, sum dy^2 = 8.75,
  // r = 5.5 / sqrt(43.75) = 0.831522; with 2 degrees of freedom the two-sided p of
  // t = r sqrt(2 / (1 - r^2)) is 1 - t / sqrt(2 + t^2) = 1 - r = 0.168478.
  const Correlation c = pearson({1, 2, 3, 4}, {1, 3, 2, 5});
  EXPECT_EQ(c.n, 4u);
  EXPECT_NEAR(c.r, 0.831522, 1e-6);
  EXPECT_NEAR(c.p_value, 0.168478, 1e-6);
  // a NaN drops its pair: the same as the series without it
  EXPECT_NEAR(pearson({1, 2, NAN, 3, 4}, {1, 3, 7, 2, 5}).r, 0.831522, 1e-6);
}

TEST(FrictionDropResponse, UnknownValuesBreakTheirPairsAndTiesCountNeither) {
  const std::vector<double> mu{0.40, 0.30, 0.20, 0.10, 0.05};
  const std::vector<double> fc{5.0, NAN, 4.0, 4.0, 3.0};  // pairs 0-1, 1-2 lost; 2-3 a tie
  const FrictionDropResponse r = friction_drop_response("F_c", mu, fc);
  EXPECT_EQ(r.drops, 2u);
  EXPECT_EQ(r.rises, 0u);
  EXPECT_EQ(r.falls, 1u);
  EXPECT_DOUBLE_EQ(r.sign_test_p, 1.0);
  EXPECT_EQ(r.increments.n, 2u);
  EXPECT_TRUE(std::isnan(r.increments.r));  // n < 3
}
