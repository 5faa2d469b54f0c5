#include "report/breakage_data.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include "core/error.h"

namespace gouge {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// A cell as a rounded number, null when empty or not a number.
json number(const std::string& cell, int digits) {
  if (cell.empty()) return nullptr;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (!end || *end != '\0' || !std::isfinite(v)) return nullptr;
  return v == 0.0 ? 0.0 : std::stod(fmt::format("{:.{}g}", v, digits));
}

json rounded(const json& v, int digits) {
  if (!v.is_number()) return nullptr;
  const double x = v.get<double>();
  return std::isfinite(x) ? json(x == 0.0 ? 0.0 : std::stod(fmt::format("{:.{}g}", x, digits))) : json(nullptr);
}

std::size_t column(const CsvRows& t, const std::string& name, const fs::path& file) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  if (it == t.columns.end()) throw Error(file.string() + ": no column '" + name + "'");
  return std::size_t(it - t.columns.begin());
}

// One snapshot's fragment diameters (um, largest first) with its fit.
json sizes_of(const fs::path& table_file, const CsvRows& fr, const std::vector<std::string>& row,
              const fs::path& fr_file, int digits) {
  const CsvRows table = read_csv_rows(table_file);
  const std::size_t d = column(table, "diameter_m", table_file);
  json diameters = json::array();
  for (const auto& r : table.rows) {
    const json v = number(r.at(d), digits);
    diameters.push_back(v.is_number() ? rounded(v.get<double>() * 1e6, digits) : json(nullptr));
  }
  const auto cell = [&](const char* name) { return row.at(column(fr, name, fr_file)); };
  const json x_min = number(cell("x_min_m"), digits);
  return {{"step", number(cell("step"), 20)}, {"shear_strain", number(cell("shear_strain"), digits)},
          {"diameter_um", diameters}, {"D", number(cell("D"), digits)},
          {"x_min_um", x_min.is_number() ? rounded(x_min.get<double>() * 1e6, digits) : json(nullptr)},
          {"n_tail", number(cell("n_tail"), 20)}};
}

}  // namespace

json breakage_block(const fs::path& run_dir, const AnalysisResults& analysis, int digits) {
  json out = json::object();
  const fs::path fr_file = run_dir / "analysis" / "fragments.csv";
  if (fs::exists(fr_file)) {
    const CsvRows fr = read_csv_rows(fr_file);
    json series = json::object();
    for (const char* name : {"step", "shear_strain", "fragments", "broken_grains", "splitting_share",
                             "D", "D_error", "D_lsq"}) {
      const std::size_t c = column(fr, name, fr_file);
      json values = json::array();
      for (const auto& row : fr.rows) values.push_back(number(row.at(c), std::string(name) == "step" ? 20 : digits));
      series[name] = values;
    }
    out["fragments"] = series;
    // The snapshots with a fragment table, a few of them spread from the first to the last.
    const std::size_t file = column(fr, "file", fr_file);
    std::vector<std::size_t> with_table;
    std::vector<fs::path> tables;
    for (std::size_t k = 0; k < fr.rows.size(); ++k) {
      const fs::path t = run_dir / "analysis" / "fragments" / (fs::path(fr.rows[k].at(file)).stem().string() + ".csv");
      if (fs::exists(t)) {
        with_table.push_back(k);
        tables.push_back(t);
      }
    }
    json sizes = json::array();
    const std::size_t n = std::min(report_size_snapshots, with_table.size());
    std::size_t last = with_table.size();
    for (std::size_t k = 0; k < n; ++k) {
      // (rounded as gouge figures' numpy.linspace(...).round(): the same snapshots in both)
      const std::size_t at = n == 1 ? with_table.size() - 1
                                    : std::size_t(std::lround(double(k * (with_table.size() - 1)) / double(n - 1)));
      if (at == last) continue;
      last = at;
      sizes.push_back(sizes_of(tables[at], fr, fr.rows[with_table[at]], fr_file, digits));
    }
    out["sizes"] = sizes;
  }
  // The network levels of each snapshot (gouge analyze --network-level), by level.
  json levels = json::object();
  for (const json& o : analysis.snapshots) {
    const auto it = o.find("network_levels");
    if (it == o.end() || !it->is_array()) continue;
    for (const json& l : *it) {
      const std::string name = l.value("level", "");
      if (!levels.contains(name))
        levels[name] = {{"shear_strain", json::array()}, {"F_c", json::array()}, {"F_c_rel", json::array()},
                        {"K_plus_1", json::array()}, {"K_plus_1_particles", json::array()}};
      json& s = levels[name];
      s["shear_strain"].push_back(rounded(o.value("shear_strain", json(nullptr)), digits));
      s["F_c"].push_back(rounded(l.value("F_c", json(nullptr)), digits));
      s["F_c_rel"].push_back(rounded(l.value("F_c_rel", json(nullptr)), digits));
      s["K_plus_1"].push_back(l.value("K_plus_1", json(nullptr)));
      s["K_plus_1_particles"].push_back(l.value("K_plus_1_particles", json(nullptr)));
    }
  }
  if (!levels.empty()) out["levels"] = levels;
  return out.empty() ? json(nullptr) : out;
}

}  // namespace gouge
