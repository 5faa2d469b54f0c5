// The numbers of the network files against the C library's printf "%.7g", the text they have
// always had.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "analysis/analysis_json.h"

namespace gouge::analysis {
namespace {

std::string printf_7g(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%.7g", x);
  return text;
}

std::string compact(double x) {
  char text[32];
  return std::string(text, compact_number(text, x));
}

TEST(CompactNumber, IsPrintfsSevenSignificantDigits) {
  // Rounding at the seventh digit across every decade, both signs, the exponent switch at
  // 1e-5 and 1e7, and the extremes.
  for (int e = -326; e <= 308; ++e)
    for (double m : {1.0, 9.9999995, 9.99999949, 1.0000005, 2.5, 5.0, 0.5})
      for (double sign : {1.0, -1.0}) {
        const double x = sign * m * std::pow(10.0, e);
        if (!std::isfinite(x)) continue;
        ASSERT_EQ(compact(x), printf_7g(x)) << x;
      }
  for (double x : {0.0, -0.0, 5e-324, std::numeric_limits<double>::max(), 1e-5, 9.9999995e-5,
                   1e7, 9999999.5, 0.1, 1.0 / 3.0})
    ASSERT_EQ(compact(x), printf_7g(x)) << x;
  std::mt19937_64 rng(7);
  // Halfway between two 7-digit numbers (8 digits ending in 5), and the doubles beside them.
  for (int k = 0; k < 100000; ++k) {
    const double tie = double(std::uniform_int_distribution<long>(1000000, 9999999)(rng) * 10 + 5) *
                       std::pow(10.0, std::uniform_int_distribution<int>(-20, 20)(rng));
    for (double x : {tie, std::nextafter(tie, 0.0), std::nextafter(tie, 1e300)})
      ASSERT_EQ(compact(x), printf_7g(x)) << x;
  }
  for (int k = 0; k < 200000; ++k) {
    std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (k % 2) x = std::exp(std::normal_distribution<>(0.0, 5.0)(rng));  // forces, lengths
    if (!std::isfinite(x)) continue;
    ASSERT_EQ(compact(x), printf_7g(x)) << x;
  }
}

TEST(CompactNumber, NotANumberIsNull) {
  EXPECT_EQ(compact(std::nan("")), "null");
  EXPECT_EQ(compact(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(compact(-std::numeric_limits<double>::infinity()), "null");
}

}  // namespace
}  // namespace gouge::analysis
