#pragma once
// The size distribution of fragments (docs/analysis.md, "Fragments"): N(>=d) and the mass
// fraction, the fractal dimension D of N(>d) ~ d^-D by maximum likelihood above an x_min chosen
// by Kolmogorov-Smirnov (Clauset, Shalizi & Newman 2009), a likelihood-ratio test against a
// log-normal over the same tail (Vuong), and the least-squares log-log slope beside it.
#include <cmath>
#include <cstddef>
#include <vector>

namespace gouge::analysis {

// The continuous power law p(d) = D / x_min (d / x_min)^-(D+1) for d >= x_min.
struct PowerLawFit {
  double D = NAN;            // n / sum ln(d_i / x_min)
  double D_error = NAN;      // D / sqrt(n): its standard error
  double x_min = NAN;
  double ks_distance = NAN;  // sup |empirical CDF - fitted CDF| over the tail
  std::size_t n_tail = 0;    // sizes >= x_min
};

// The power law against a log-normal truncated at x_min, both fitted by maximum likelihood
// over the same tail.
struct LognormalComparison {
  double mu = NAN, sigma = NAN;         // of ln d
  double log_likelihood_ratio = NAN;    // R = sum (ln p_power(d_i) - ln p_lognormal(d_i)): > 0 favours the power law
  double vuong_z = NAN;                 // R / (sqrt(n) sd of the terms): Vuong's normalized ratio
  double p_value = NAN;                 // erfc(|z| / sqrt 2): small when the sign of R is significant
};

struct SizeFitOptions {
  std::size_t min_tail = 10;        // x_min leaves at least this many sizes in the tail
  // Distinct sizes tried as x_min, evenly spread in rank when there are more: at most
  // max_candidates, and at most max_work / n (but 50) on n sizes, each costing a pass.
  std::size_t max_candidates = 1000;
  std::size_t max_work = 200'000'000;
};

struct SizeDistributionFit {
  PowerLawFit power_law;
  LognormalComparison lognormal;
  double D_lsq = NAN;  // -slope of least squares of ln N(>=d) on ln d, one point per distinct d >= x_min
};

// The maximum-likelihood D for a given x_min (sizes need not be sorted). NaN when fewer than 2
// sizes >= x_min or all equal x_min.
PowerLawFit fit_power_law_at(const std::vector<double>& sizes, double x_min);

// D and x_min: the x_min among the distinct sizes that minimises the KS distance.
PowerLawFit fit_power_law(const std::vector<double>& sizes, const SizeFitOptions& options = {});

LognormalComparison compare_with_lognormal(const std::vector<double>& sizes, const PowerLawFit& fit);

// -slope of ln N(>=d) on ln d over the distinct sizes >= x_min; NaN for fewer than 2.
double least_squares_exponent(const std::vector<double>& sizes, double x_min);

// All of the above; NaN throughout when there are fewer than options.min_tail positive sizes.
SizeDistributionFit fit_size_distribution(const std::vector<double>& sizes,
                                          const SizeFitOptions& options = {});

// N(>=d) and the mass fraction finer, for sizes sorted largest first (ties in any order):
// count_at_least[k] = k + 1 (rank), mass_fraction_finer[k] = the mass of row k and all rows
// after it / the total.
struct CumulativeSizes {
  std::vector<double> count_at_least, mass_fraction_finer;
};
CumulativeSizes cumulative_sizes(const std::vector<double>& masses_largest_first);

}  // namespace gouge::analysis
