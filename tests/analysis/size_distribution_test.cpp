// The size-distribution fits on samples of known law: a power law's D and x_min recovered by
// maximum likelihood and Kolmogorov-Smirnov, the likelihood ratio against a log-normal, the
// least-squares slope, and the cumulative columns.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/size_distribution.h"

namespace gouge::analysis {
namespace {

// n sizes of N(>d) = (d / x_min)^-D above x_min (inverse transform), seeded.
std::vector<double> power_law_sample(std::size_t n, double D, double x_min, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(n);
  for (double& v : x) v = x_min * std::pow(1.0 - u(rng), -1.0 / D);
  return x;
}

TEST(SizeDistribution, MaximumLikelihoodOfAKnownSample) {
  // Sizes 1, e, e^2 above x_min = 1: D = 3 / (0 + 1 + 2).
  const PowerLawFit f = fit_power_law_at({1.0, std::exp(1.0), std::exp(2.0), 0.5}, 1.0);
  EXPECT_EQ(f.n_tail, 3u);
  EXPECT_NEAR(f.D, 1.0, 1e-12);
  EXPECT_NEAR(f.D_error, 1.0 / std::sqrt(3.0), 1e-12);
}

TEST(SizeDistribution, RecoversDAndXminOfAPowerLawAboveABody) {
  // 2000 sizes of D = 2.6 above x_min = 1, under them 1000 spread evenly over [0.2, 1): the
  // KS choice of x_min should land near 1 and D within two standard errors of 2.6.
  std::vector<double> x = power_law_sample(2000, 2.6, 1.0, 11);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> body(0.2, 1.0);
  for (int k = 0; k < 1000; ++k) x.push_back(body(rng));
  const SizeDistributionFit fit = fit_size_distribution(x);
  const PowerLawFit& f = fit.power_law;
  std::printf("D = %.4f +- %.4f, x_min = %.4f, n_tail = %zu, KS = %.4f, D_lsq = %.4f, R = %.2f, p = %.3g\n",
              f.D, f.D_error, f.x_min, f.n_tail, f.ks_distance, fit.D_lsq,
              fit.lognormal.log_likelihood_ratio, fit.lognormal.p_value);
  EXPECT_NEAR(f.D, 2.6, 2 * f.D_error);
  EXPECT_GT(f.x_min, 0.85);
  EXPECT_LT(f.x_min, 1.3);
  EXPECT_NEAR(f.D_error, f.D / std::sqrt(double(f.n_tail)), 1e-12);
  EXPECT_NEAR(fit.D_lsq, 2.6, 0.4);  // the classic slope: biased and noisier, but near
}

TEST(SizeDistribution, PurePowerLaw) {
  const std::vector<double> x = power_law_sample(2000, 2.6, 1.0, 5);
  const PowerLawFit f = fit_power_law(x);
  std::printf("D = %.4f +- %.4f, x_min = %.4f, n_tail = %zu\n", f.D, f.D_error, f.x_min, f.n_tail);
  EXPECT_NEAR(f.D, 2.6, 2 * f.D_error);
  EXPECT_LT(f.x_min, 1.3);
  // At the true x_min the whole sample is the tail.
  const PowerLawFit at = fit_power_law_at(x, 1.0);
  EXPECT_EQ(at.n_tail, 2000u);
  EXPECT_NEAR(at.D, 2.6, 2 * at.D_error);
}

TEST(SizeDistribution, LikelihoodRatioFavoursTheLognormalOnLognormalSizes) {
  std::mt19937_64 rng(3);
  std::lognormal_distribution<double> law(0.0, 0.5);
  std::vector<double> x(2000);
  for (double& v : x) v = law(rng);
  // Over the whole sample (x_min its smallest size), and above the KS choice of x_min.
  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  const LognormalComparison whole = compare_with_lognormal(x, fit_power_law_at(x, sorted.front()));
  std::printf("whole: R = %.2f, z = %.2f, p = %.3g, mu = %.3f, sigma = %.3f\n", whole.log_likelihood_ratio,
              whole.vuong_z, whole.p_value, whole.mu, whole.sigma);
  EXPECT_LT(whole.log_likelihood_ratio, 0);
  EXPECT_LT(whole.p_value, 0.01);
  EXPECT_NEAR(whole.mu, 0.0, 0.1);
  EXPECT_NEAR(whole.sigma, 0.5, 0.05);
  const SizeDistributionFit fit = fit_size_distribution(x);
  std::printf("tail: x_min = %.3f, n_tail = %zu, R = %.2f, z = %.2f, p = %.3g, mu = %.3f, sigma = %.3f\n",
              fit.power_law.x_min, fit.power_law.n_tail, fit.lognormal.log_likelihood_ratio,
              fit.lognormal.vuong_z, fit.lognormal.p_value, fit.lognormal.mu, fit.lognormal.sigma);
  EXPECT_LT(fit.lognormal.log_likelihood_ratio, 0);
  // And a power law is not mistaken for a log-normal.
  const SizeDistributionFit power = fit_size_distribution(power_law_sample(2000, 2.6, 1.0, 5));
  std::printf("power: R = %.2f, p = %.3g\n", power.lognormal.log_likelihood_ratio, power.lognormal.p_value);
  EXPECT_FALSE(power.lognormal.log_likelihood_ratio < 0 && power.lognormal.p_value < 0.05);
}

TEST(SizeDistribution, LeastSquaresSlopeOfAnExactPowerLaw) {
  // N(>=d) = 2^k at d = 2^-k: ln N against ln d has slope -1 exactly.
  std::vector<double> x;
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < (1 << k) - (k ? 1 << (k - 1) : 0); ++c) x.push_back(std::pow(2.0, -k));
  EXPECT_NEAR(least_squares_exponent(x, 0.0), 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(least_squares_exponent({1.0, 1.0}, 0.0)));
}

TEST(SizeDistribution, TooFewSizesGiveNoFit) {
  const SizeDistributionFit fit = fit_size_distribution({1, 2, 3});
  EXPECT_TRUE(std::isnan(fit.power_law.D));
  EXPECT_TRUE(std::isnan(fit.lognormal.p_value));
  EXPECT_TRUE(std::isnan(fit.D_lsq));
}

TEST(SizeDistribution, CumulativeColumns) {
  const CumulativeSizes c = cumulative_sizes({4, 3, 2, 1});
  EXPECT_EQ(c.count_at_least, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(c.mass_fraction_finer, (std::vector<double>{1.0, 0.6, 0.3, 0.1}));
}

}  // namespace
}  // namespace gouge::analysis
