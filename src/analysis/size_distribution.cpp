#include "analysis/size_distribution.h"

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>

namespace gouge::analysis {

namespace {

std::vector<double> positive_sorted(const std::vector<double>& sizes) {
  std::vector<double> x;
  x.reserve(sizes.size());
  for (double s : sizes)
    if (s > 0 && std::isfinite(s)) x.push_back(s);
  std::sort(x.begin(), x.end());
  return x;
}

// D and the KS distance of the tail with ascending logs ln_tail[0..m) above x_min (their sum
// given: the caller has suffix sums).
PowerLawFit fit_tail(const double* ln_tail, std::size_t m, double x_min, double log_sum) {
  PowerLawFit f;
  const double ln_min = std::log(x_min);
  const double L = log_sum - double(m) * ln_min;
  f.x_min = x_min;
  f.n_tail = m;
  if (m < 2 || !(L > 0)) return f;
  f.D = double(m) / L;
  f.D_error = f.D / std::sqrt(double(m));
  // Both sides of each step of the empirical CDF: exact also with ties.
  double ks = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const double model = -std::expm1(-f.D * (ln_tail[i] - ln_min));
    ks = std::max({ks, std::fabs(model - double(i) / double(m)),
                   std::fabs(model - double(i + 1) / double(m))});
  }
  f.ks_distance = ks;
  return f;
}

// ln(1 - Phi(z)), also far in the upper tail, where erfc underflows.
double log_upper_normal_tail(double z) {
  if (z < 30) return std::log(0.5 * std::erfc(z / std::numbers::sqrt2));
  const double z2 = z * z;
  return -0.5 * z2 - std::log(z * std::sqrt(2 * std::numbers::pi)) + std::log1p(-1 / z2 + 3 / (z2 * z2));
}

double lognormal_log_density(double ln_x, double mu, double sigma, double log_q) {
  const double u = (ln_x - mu) / sigma;
  return -ln_x - std::log(sigma) - 0.5 * std::log(2 * std::numbers::pi) - 0.5 * u * u - log_q;
}

// Nelder-Mead on (mu, ln sigma): the truncated log-likelihood is smooth but has no closed form.
std::array<double, 2> maximize_lognormal(const std::vector<double>& ln_tail, double ln_min,
                                         std::array<double, 2> start) {
  constexpr double impossible = std::numeric_limits<double>::infinity();
  const auto neg_ll = [&](const std::array<double, 2>& p) {
    const double mu = p[0], sigma = std::exp(p[1]);
    if (!std::isfinite(mu) || !(sigma > 0) || !std::isfinite(sigma)) return impossible;
    const double log_q = log_upper_normal_tail((ln_min - mu) / sigma);
    double s = 0;
    for (double y : ln_tail) s += lognormal_log_density(y, mu, sigma, log_q);
    return std::isfinite(s) ? -s : impossible;
  };
  std::array<std::array<double, 2>, 3> v{start, start, start};
  v[1][0] += 0.5 * std::exp(start[1]) + 1e-3;
  v[2][1] += 0.5;
  std::array<double, 3> f{neg_ll(v[0]), neg_ll(v[1]), neg_ll(v[2])};
  for (int iter = 0; iter < 4000; ++iter) {
    std::array<int, 3> o{0, 1, 2};
    std::sort(o.begin(), o.end(), [&](int a, int b) { return f[a] < f[b]; });
    const int best = o[0], mid = o[1], worst = o[2];
    if (std::fabs(f[worst] - f[best]) <= 1e-12 * (std::fabs(f[best]) + 1e-12)) break;
    std::array<double, 2> c{0.5 * (v[best][0] + v[mid][0]), 0.5 * (v[best][1] + v[mid][1])};
    const auto along = [&](double t) {
      return std::array<double, 2>{c[0] + t * (v[worst][0] - c[0]), c[1] + t * (v[worst][1] - c[1])};
    };
    const auto r = along(-1.0);
    const double fr = neg_ll(r);
    if (fr < f[best]) {
      const auto e = along(-2.0);
      const double fe = neg_ll(e);
      if (fe < fr) { v[worst] = e; f[worst] = fe; } else { v[worst] = r; f[worst] = fr; }
    } else if (fr < f[mid]) {
      v[worst] = r; f[worst] = fr;
    } else {
      const auto k = fr < f[worst] ? along(-0.5) : along(0.5);
      const double fk = neg_ll(k);
      if (fk < std::min(fr, f[worst])) {
        v[worst] = k; f[worst] = fk;
      } else {  // shrink towards the best
        for (int j : {mid, worst}) {
          v[j] = {0.5 * (v[j][0] + v[best][0]), 0.5 * (v[j][1] + v[best][1])};
          f[j] = neg_ll(v[j]);
        }
      }
    }
  }
  const int best = int(std::min_element(f.begin(), f.end()) - f.begin());
  return v[best];
}

}  // namespace

PowerLawFit fit_power_law_at(const std::vector<double>& sizes, double x_min) {
  std::vector<double> ln_tail;
  double sum = 0;
  for (double s : positive_sorted(sizes))
    if (s >= x_min) {
      ln_tail.push_back(std::log(s));
      sum += ln_tail.back();
    }
  if (!(x_min > 0)) return {};
  return fit_tail(ln_tail.data(), ln_tail.size(), x_min, sum);
}

PowerLawFit fit_power_law(const std::vector<double>& sizes, const SizeFitOptions& options) {
  const std::vector<double> x = positive_sorted(sizes);
  const std::size_t n = x.size();
  PowerLawFit best;
  const std::size_t min_tail = std::max<std::size_t>(options.min_tail, 2);
  if (n < min_tail) return best;
  std::vector<double> ln_x(n), suffix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) ln_x[i] = std::log(x[i]);
  for (std::size_t i = n; i-- > 0;) suffix[i] = suffix[i + 1] + ln_x[i];
  // Candidates: the first index of each distinct size leaving min_tail sizes.
  std::vector<std::size_t> candidates;
  for (std::size_t k = 0; k + min_tail <= n; ++k)
    if (k == 0 || x[k] != x[k - 1]) candidates.push_back(k);
  // Each candidate costs a pass over its tail: on a million fragments, fewer candidates.
  const std::size_t most = std::max<std::size_t>(
      2, std::min(options.max_candidates, std::max<std::size_t>(50, options.max_work / n)));
  if (candidates.size() > most) {
    std::vector<std::size_t> spread;
    const std::size_t c = candidates.size(), m = most;
    for (std::size_t j = 0; j < m; ++j) spread.push_back(candidates[j * (c - 1) / (m - 1)]);
    spread.erase(std::unique(spread.begin(), spread.end()), spread.end());
    candidates = std::move(spread);
  }
  for (std::size_t k : candidates) {
    const PowerLawFit f = fit_tail(&ln_x[k], n - k, x[k], suffix[k]);
    if (std::isfinite(f.ks_distance) && !(f.ks_distance >= best.ks_distance)) best = f;
  }
  return best;
}

LognormalComparison compare_with_lognormal(const std::vector<double>& sizes, const PowerLawFit& fit) {
  LognormalComparison out;
  if (!std::isfinite(fit.D) || !(fit.x_min > 0)) return out;
  std::vector<double> ln_tail;
  for (double s : sizes)
    if (s >= fit.x_min && std::isfinite(s)) ln_tail.push_back(std::log(s));
  const std::size_t m = ln_tail.size();
  if (m < 2) return out;
  const double ln_min = std::log(fit.x_min);
  double mean = 0, var = 0;
  for (double y : ln_tail) mean += y / double(m);
  for (double y : ln_tail) var += (y - mean) * (y - mean) / double(m);
  const double sd = var > 0 ? std::sqrt(var) : 1e-3;
  const auto p = maximize_lognormal(ln_tail, ln_min, {mean, std::log(sd)});
  out.mu = p[0];
  out.sigma = std::exp(p[1]);
  const double log_q = log_upper_normal_tail((ln_min - out.mu) / out.sigma);
  std::vector<double> terms(m);
  double R = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const double y = ln_tail[i];
    const double power = std::log(fit.D) - ln_min - (fit.D + 1) * (y - ln_min);
    terms[i] = power - lognormal_log_density(y, out.mu, out.sigma, log_q);
    R += terms[i];
  }
  double s2 = 0;
  for (double t : terms) s2 += (t - R / double(m)) * (t - R / double(m)) / double(m);
  out.log_likelihood_ratio = R;
  if (s2 > 0) {
    out.vuong_z = R / (std::sqrt(double(m)) * std::sqrt(s2));
    out.p_value = std::erfc(std::fabs(out.vuong_z) / std::numbers::sqrt2);
  }
  return out;
}

double least_squares_exponent(const std::vector<double>& sizes, double x_min) {
  const std::vector<double> x = positive_sorted(sizes);
  const std::size_t n = x.size();
  // One point per distinct size d: (ln d, ln N(>=d)).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t points = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (x[k] < x_min || (k > 0 && x[k] == x[k - 1])) continue;
    const double lx = std::log(x[k]), ly = std::log(double(n - k));
    sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly;
    ++points;
  }
  if (points < 2) return NAN;
  const double p = double(points);
  const double den = p * sxx - sx * sx;
  return den > 0 ? -(p * sxy - sx * sy) / den : NAN;
}

SizeDistributionFit fit_size_distribution(const std::vector<double>& sizes, const SizeFitOptions& options) {
  SizeDistributionFit out;
  out.power_law = fit_power_law(sizes, options);
  if (!std::isfinite(out.power_law.D)) return out;
  out.lognormal = compare_with_lognormal(sizes, out.power_law);
  out.D_lsq = least_squares_exponent(sizes, out.power_law.x_min);
  return out;
}

CumulativeSizes cumulative_sizes(const std::vector<double>& masses) {
  CumulativeSizes out;
  const std::size_t n = masses.size();
  out.count_at_least.resize(n);
  out.mass_fraction_finer.resize(n);
  double total = 0;
  for (double m : masses) total += m;
  double below = 0;
  for (std::size_t k = n; k-- > 0;) {
    below += masses[k];
    out.count_at_least[k] = double(k + 1);
    out.mass_fraction_finer[k] = total > 0 ? below / total : NAN;
  }
  return out;
}

}  // namespace gouge::analysis
