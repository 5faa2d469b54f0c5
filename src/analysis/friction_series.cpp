#include "analysis/friction_series.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace gouge::analysis {

FrictionSeries FrictionSeries::read(const std::filesystem::path& path) {
  return FrictionSeries(read_timeseries_csv(path));
}

FrictionSeries FrictionSeries::read(std::istream& in, const std::string& file_name) {
  return FrictionSeries(read_timeseries_csv(in, file_name));
}

FrictionSeries::FrictionSeries(const gouge::TimeseriesTable& t) : m_has_stage(t.has_stage) {
  if (!t.has("step")) throw Error(t.file + ":1: no 'step' column in the header");
  const std::vector<double>& step = t.column("step");
  const auto* strain = t.find("shear_strain");
  const auto* mu = t.find("friction");
  const auto* mu_top = t.find("friction_top");
  const auto* mu_bottom = t.find("friction_bottom");
  const auto* sigma = t.find("normal_stress_pa");
  const auto* tau = t.find("shear_stress_pa");
  const auto value = [](const std::vector<double>* c, std::size_t k) { return c ? (*c)[k] : NAN; };
  m_rows.reserve(t.rows);
  for (std::size_t k = 0; k < t.rows; ++k) {
    if (!std::isfinite(step[k]) || step[k] != std::floor(step[k]))
      throw Error(t.where(k) + ": column 'step': expected an integer");
    FrictionSample row;
    row.step = std::int64_t(step[k]);
    if (m_has_stage) row.stage = stage_name(t.stage[k]);
    row.shear_strain = value(strain, k);
    row.friction = value(mu, k);
    row.friction_top = value(mu_top, k);
    row.friction_bottom = value(mu_bottom, k);
    row.normal_stress_pa = value(sigma, k);
    row.shear_stress_pa = value(tau, k);
    m_rows.push_back(row);
  }
  std::stable_sort(m_rows.begin(), m_rows.end(),
                   [](const auto& a, const auto& b) { return a.step < b.step; });
}

std::optional<FrictionSample> FrictionSeries::nearest(std::int64_t step) const {
  if (m_rows.empty()) return std::nullopt;
  auto it = std::lower_bound(m_rows.begin(), m_rows.end(), step,
                             [](const FrictionSample& r, std::int64_t s) { return r.step < s; });
  if (it == m_rows.end()) return m_rows.back();
  if (it == m_rows.begin() || it->step == step) return *it;
  const auto before = it - 1;
  return (step - before->step) <= (it->step - step) ? *before : *it;
}

}  // namespace gouge::analysis
