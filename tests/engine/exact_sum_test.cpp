// Exact sums: the same bits in any order of the terms, and within a double's rounding of the
// true sum (compared with a sum in long double of terms sorted by magnitude).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/exact_sum.h"

namespace gouge {
namespace {

std::vector<double> sums_of(std::vector<std::vector<double>> terms) {
  return exact_sums(serial_communicator(), terms);
}

TEST(ExactSums, are_the_same_bits_in_any_order_of_the_terms) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> force(0.0, 3.0);
  std::vector<double> t(5000);
  for (double& v : t) v = force(rng) * std::pow(10.0, std::uniform_int_distribution<int>(-6, 2)(rng));
  const double reference = sums_of({t})[0];
  // A plain double sum changes with the order (that is what this guards against) ...
  std::vector<double> shuffled = t;
  bool plain_sum_changed = false;
  for (int k = 0; k < 20; ++k) {
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    double plain = 0.0, plain_reference = 0.0;
    for (double v : shuffled) plain += v;
    for (double v : t) plain_reference += v;
    plain_sum_changed = plain_sum_changed || plain != plain_reference;
    EXPECT_EQ(sums_of({shuffled})[0], reference);  // ... the exact sum does not
  }
  EXPECT_TRUE(plain_sum_changed);
}

TEST(ExactSums, agree_with_an_accurate_sum_to_double_rounding) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double scale : {1e-12, 1.0, 3e7}) {
    std::vector<double> t(10000);
    for (double& v : t) v = scale * u(rng);
    std::vector<double> sorted = t;
    std::sort(sorted.begin(), sorted.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    long double accurate = 0.0L;
    for (double v : sorted) accurate += v;
    const double largest = scale;  // the quantum is 2^-80 of the largest term
    EXPECT_NEAR(sums_of({t})[0], static_cast<double>(accurate), 1e-15 * std::abs(static_cast<double>(accurate)) + 1e-20 * largest);
  }
}

TEST(ExactSums, keep_each_sum_apart_handle_zero_and_show_a_nan) {
  const auto s = sums_of({{1.5, 2.25, -0.75}, {}, {0.0, 0.0}, {1.0, std::nan("")}});
  EXPECT_EQ(s[0], 3.0);
  EXPECT_EQ(s[1], 0.0);
  EXPECT_EQ(s[2], 0.0);
  EXPECT_FALSE(std::isfinite(s[3]));
}

TEST(ExactSums, cancel_exactly) {
  // 1e16 + 1 - 1e16 in double order gives 0 or 2; the exact sum keeps the 1
  EXPECT_EQ(sums_of({{1e16, 1.0, -1e16}})[0], 1.0);
}

TEST(ExactSums, pass_maxima_through) {
  double maxima[2] = {0.25, -3.0};
  const auto s = exact_sums(serial_communicator(), std::vector<std::vector<double>>{{1.0}}, maxima);
  EXPECT_EQ(s[0], 1.0);
  EXPECT_EQ(maxima[0], 0.25);
  EXPECT_EQ(maxima[1], -3.0);
}

}  // namespace
}  // namespace gouge

namespace gouge {
namespace {

TEST(ExactSumsAt, agree_with_the_two_message_sums_and_fall_back_for_a_term_too_large) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> t(3000);
  for (double& v : t) v = 0.01 * u(rng);
  const int exponent = std::ilogb(20.0);  // the scale of, say, the target force
  std::int64_t count = 3;
  const std::vector<std::vector<double>> terms{t};
  const double at_scale = exact_sums_at(serial_communicator(), terms, std::vector<int>{exponent}, {&count, 1})[0];
  EXPECT_EQ(count, 3);
  EXPECT_NEAR(at_scale, exact_sums(serial_communicator(), terms)[0], 1e-15);
  std::vector<double> shuffled = t;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  EXPECT_EQ(exact_sums_at(serial_communicator(), std::vector<std::vector<double>>{shuffled},
                          std::vector<int>{exponent})[0], at_scale);
  // a term beyond 2^(exponent + 20): the sum is still right (by the two-message path)
  std::vector<double> big = t;
  big.push_back(1e9);
  EXPECT_EQ(exact_sums_at(serial_communicator(), std::vector<std::vector<double>>{big}, std::vector<int>{exponent})[0],
            exact_sums(serial_communicator(), std::vector<std::vector<double>>{big})[0]);
}

}  // namespace
}  // namespace gouge
