#include "analysis/friction_drops.h"

#include <algorithm>
#include <cmath>

namespace gouge::analysis {

double sign_test_two_sided_p(std::size_t k, std::size_t n) {
  if (n == 0) return 1.0;
  const std::size_t tail = std::min(k, n - k);
  // P(X <= tail) for X ~ Binomial(n, 1/2), summed in log space so that large n cannot overflow.
  double p = 0.0;
  for (std::size_t j = 0; j <= tail; ++j)
    p += std::exp(std::lgamma(double(n) + 1) - std::lgamma(double(j) + 1) -
                  std::lgamma(double(n - j) + 1) - double(n) * std::log(2.0));
  return std::min(1.0, 2.0 * p);
}

double binomial_two_sided_p(std::size_t k, std::size_t n, double p0) {
  if (n == 0) return 1.0;
  if (p0 <= 0.0) return k == 0 ? 1.0 : 0.0;
  if (p0 >= 1.0) return k == n ? 1.0 : 0.0;
  const auto log_pmf = [&](std::size_t j) {
    return std::lgamma(double(n) + 1) - std::lgamma(double(j) + 1) - std::lgamma(double(n - j) + 1) +
           double(j) * std::log(p0) + double(n - j) * std::log1p(-p0);
  };
  // Outcomes as likely as k within rounding count as "no more likely".
  const double at_k = log_pmf(k) + 1e-9;
  double p = 0.0;
  for (std::size_t j = 0; j <= n; ++j)
    if (log_pmf(j) <= at_k) p += std::exp(log_pmf(j));
  return std::min(1.0, p);
}

FrictionDropResponse friction_drop_response(const std::string& metric,
                                            const std::vector<double>& friction,
                                            const std::vector<double>& measure) {
  FrictionDropResponse out;
  out.metric = metric;
  std::vector<double> d_measure, d_friction;
  const std::size_t n = std::min(friction.size(), measure.size());
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double dm = measure[k + 1] - measure[k];
    const double df = friction[k + 1] - friction[k];
    if (std::isnan(dm) || std::isnan(df)) continue;
    d_measure.push_back(dm);
    d_friction.push_back(df);
    if (!is_friction_drop(friction[k], friction[k + 1])) continue;
    ++out.drops;
    if (dm > 0) ++out.rises;
    if (dm < 0) ++out.falls;
  }
  out.sign_test_p = sign_test_two_sided_p(out.rises, out.rises + out.falls);
  out.increments = pearson(d_measure, d_friction);
  return out;
}

}  // namespace gouge::analysis
