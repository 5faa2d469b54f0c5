#include "report/analysis_series_data.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include <fmt/format.h>

#include "core/error.h"

namespace gouge {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json rounded(double v, int digits) {
  if (!std::isfinite(v)) return nullptr;
  return v == 0.0 ? 0.0 : std::stod(fmt::format("{:.{}g}", v, digits));
}

json count(double v) { return std::isfinite(v) ? json(std::int64_t(v)) : json(nullptr); }

}  // namespace

json analysis_series_block(const fs::path& run_dir, const TimeseriesTable* timeseries, int significant_digits) {
  const fs::path file = run_dir / "analysis_series.csv";  // (analysis/analysis_series writes it)
  if (!fs::exists(file)) return nullptr;
  const TimeseriesTable series = read_timeseries_csv(file);  // (numbers by column name; a torn last row left out)
  for (const char* name : {"step", "shear_strain", "K_plus_1", "F_c", "F_c_rel"})
    if (!series.has(name))
      throw Error(fmt::format("{}:1: no column '{}' (the in-run series of [analysis] every_steps)", file.string(),
                              name));
  // The shear rows of timeseries.csv by step, with their strain.
  std::map<std::int64_t, double> shear_strain_at;
  if (timeseries && timeseries->has("step") && timeseries->has("shear_strain")) {
    const auto& step = timeseries->column("step");
    const auto& strain = timeseries->column("shear_strain");
    for (std::size_t k = 0; k < timeseries->rows; ++k)
      if (!timeseries->has_stage || timeseries->stage[k] == stage_shear)
        shear_strain_at[std::int64_t(step[k])] = strain[k];
  }
  const auto* chain = series.find("chain_length");
  const auto* backbone = series.find("backbone");
  const auto* f_max = series.find("F_max");
  const auto* f_mean = series.find("F_mean");
  json out = {{"step", json::array()}, {"shear_strain", json::array()}, {"k_plus_1", json::array()},
              {"chain_length", json::array()}, {"backbone", json::array()}, {"f_c_n", json::array()},
              {"f_c_rel", json::array()}, {"f_max_n", json::array()}, {"f_mean_n", json::array()}};
  std::int64_t every_steps = 0, last = -1;
  const auto nan = std::nan("");
  for (std::size_t k = 0; k < series.rows; ++k) {
    const auto step = std::int64_t(series.column("step")[k]);
    double strain = series.column("shear_strain")[k];
    if (timeseries) {
      const auto found = shear_strain_at.find(step);
      if (found == shear_strain_at.end()) continue;  // compaction, or not a row of timeseries.csv
      strain = found->second;
    }
    if (last >= 0 && (every_steps == 0 || step - last < every_steps)) every_steps = step - last;
    last = step;
    out["step"].push_back(step);
    out["shear_strain"].push_back(rounded(strain, significant_digits));
    out["k_plus_1"].push_back(count(series.column("K_plus_1")[k]));
    out["chain_length"].push_back(count(chain ? (*chain)[k] : nan));
    out["backbone"].push_back(count(backbone ? (*backbone)[k] : nan));
    out["f_c_n"].push_back(rounded(series.column("F_c")[k], significant_digits));
    out["f_c_rel"].push_back(rounded(series.column("F_c_rel")[k], significant_digits));
    out["f_max_n"].push_back(rounded(f_max ? (*f_max)[k] : nan, significant_digits));
    out["f_mean_n"].push_back(rounded(f_mean ? (*f_mean)[k] : nan, significant_digits));
  }
  out["every_steps"] = every_steps > 0 ? json(every_steps) : json(nullptr);
  return out;
}

}  // namespace gouge
