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
  // Increments: d K+1 = 50, -30, 80, -20, 80 against d mu = -0.1, 0.05, -0.1, 0.05, -0.1.
  const Correlation direct = pearson({50, -30, 80, -20, 80}, {-0.1, 0.05, -0.1, 0.05, -0.1});
  EXPECT_EQ(r.increments.n, 5u);
  EXPECT_DOUBLE_EQ(r.increments.r, direct.r);
  EXPECT_LT(r.increments.r, -0.9);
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
