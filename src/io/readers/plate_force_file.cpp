#include "io/readers/plate_force_file.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <map>

#include "core/error.h"
#include "io/readers/text_file.h"

namespace gouge::readers {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

enum class Q { skip, step, time, strain, thickness, sigma_top, sigma_bottom, tau_top, tau_bottom,
               mu_top, mu_bottom, mu, sigma, tau };

const std::map<std::string, Q>& aliases() {
  static const std::map<std::string, Q> table = {
      {"step", Q::step}, {"time", Q::time}, {"time_s", Q::time},
      {"shear_strain", Q::strain}, {"strain", Q::strain},
      {"h", Q::thickness}, {"thickness", Q::thickness}, {"thickness_m", Q::thickness},
      {"sigma_n_top", Q::sigma_top}, {"normal_stress_top_pa", Q::sigma_top},
      {"sigma_n_bot", Q::sigma_bottom}, {"sigma_n_bottom", Q::sigma_bottom}, {"normal_stress_bottom_pa", Q::sigma_bottom},
      {"tau_top", Q::tau_top}, {"shear_stress_top_pa", Q::tau_top},
      {"tau_bot", Q::tau_bottom}, {"tau_bottom", Q::tau_bottom}, {"shear_stress_bottom_pa", Q::tau_bottom},
      {"mu_top", Q::mu_top}, {"friction_top", Q::mu_top},
      {"mu_bot", Q::mu_bottom}, {"mu_bottom", Q::mu_bottom}, {"friction_bottom", Q::mu_bottom},
      {"mu", Q::mu}, {"friction", Q::mu},
      {"sigma_n", Q::sigma}, {"normal_stress_pa", Q::sigma},
      {"tau", Q::tau}, {"shear_stress_pa", Q::tau},
      {"-", Q::skip}, {"skip", Q::skip},
  };
  return table;
}

std::string bare_name(std::string_view name) {
  std::string s = lowercase(name);
  if (auto b = s.find('['); b != std::string::npos) s = s.substr(0, b);
  return s;
}

}  // namespace

TimeseriesRow unknown_shear_row() {
  TimeseriesRow r{};
  r.step = -1;
  r.time_s = r.shear_strain = r.shear_stress_pa = r.normal_stress_pa = nan;
  r.shear_stress_top_pa = r.shear_stress_bottom_pa = r.normal_stress_top_pa = nan;
  r.normal_stress_bottom_pa = r.friction_top = r.friction_bottom = r.friction = nan;
  r.thickness_m = r.inertial_number = r.kinetic_energy_j = r.coordination = nan;
  r.contacts = -1;
  r.stage = "shear";
  return r;
}

std::string plate_force_column_names() {
  return "step time shear_strain H sigma_n_top sigma_n_bot tau_top tau_bot mu_top mu_bot mu "
         "sigma_n tau (units in [] are ignored; other columns are skipped)";
}

std::vector<TimeseriesRow> read_plate_force_file(const std::filesystem::path& path,
                                                 const std::vector<std::string>& user_columns,
                                                 double timestep_s) {
  TextFile file(path);
  std::vector<Q> meaning;
  std::size_t header_line = 0;
  auto set_columns = [&](const std::vector<std::string>& names, bool strict) {
    meaning.clear();
    for (const auto& n : names) {
      auto it = aliases().find(bare_name(n));
      if (it == aliases().end()) {
        if (strict) throw Error(fmt::format("--plate-force-columns: unknown quantity '{}': expected {}", n, plate_force_column_names()));
        meaning.push_back(Q::skip);
      } else {
        meaning.push_back(it->second);
      }
    }
  };
  if (!user_columns.empty()) set_columns(user_columns, true);
  std::vector<TimeseriesRow> rows;
  std::string_view line;
  while (file.next_line(line)) {
    auto t = trim(line);
    if (t.empty()) continue;
    if (t.front() == '#') {
      if (user_columns.empty() && meaning.empty()) {
        std::vector<std::string> names;
        for (auto w : split_whitespace(t.substr(1))) names.emplace_back(w);
        set_columns(names, false);
        header_line = file.line_number();
      }
      continue;
    }
    if (meaning.empty()) {
      file.fail("no title line ('# step time ...') names the columns: give them with --plate-force-columns");
    }
    auto v = split_whitespace(t);
    if (v.size() != meaning.size()) {
      file.fail(fmt::format("expected {} values (the columns named on line {}), got {}",
                            meaning.size(), header_line, v.size()));
    }
    TimeseriesRow r = unknown_shear_row();
    for (std::size_t c = 0; c < v.size(); ++c) {
      if (meaning[c] == Q::skip) continue;
      if (meaning[c] == Q::step) {
        r.step = parse_int(v[c], file, c + 1, "step");
        continue;
      }
      const double x = parse_double(v[c], file, c + 1, "value");
      switch (meaning[c]) {
        case Q::time: r.time_s = x; break;
        case Q::strain: r.shear_strain = x; break;
        case Q::thickness: r.thickness_m = x; break;
        case Q::sigma_top: r.normal_stress_top_pa = x; break;
        case Q::sigma_bottom: r.normal_stress_bottom_pa = x; break;
        case Q::tau_top: r.shear_stress_top_pa = x; break;
        case Q::tau_bottom: r.shear_stress_bottom_pa = x; break;
        case Q::mu_top: r.friction_top = x; break;
        case Q::mu_bottom: r.friction_bottom = x; break;
        case Q::mu: r.friction = x; break;
        case Q::sigma: r.normal_stress_pa = x; break;
        case Q::tau: r.shear_stress_pa = x; break;
        default: break;
      }
    }
    if (r.step < 0) {
      if (timestep_s > 0 && std::isfinite(r.time_s)) r.step = std::llround(r.time_s / timestep_s);
      else file.fail("the row has no step: expected a step column (or a time column and --timestep)");
    }
    if (!std::isfinite(r.time_s) && timestep_s > 0) r.time_s = static_cast<double>(r.step) * timestep_s;
    if (!std::isfinite(r.shear_strain)) file.fail("the row has no shear strain: expected a shear_strain column");
    // Plate means, as gouge's own time series defines them.
    auto mean = [](double a, double b) { return std::isfinite(a) && std::isfinite(b) ? 0.5 * (a + b) : std::isfinite(a) ? a : b; };
    if (!std::isfinite(r.normal_stress_pa)) r.normal_stress_pa = mean(r.normal_stress_top_pa, r.normal_stress_bottom_pa);
    if (!std::isfinite(r.shear_stress_pa)) r.shear_stress_pa = mean(r.shear_stress_top_pa, r.shear_stress_bottom_pa);
    if (!std::isfinite(r.friction)) {
      r.friction = std::isfinite(r.shear_stress_pa) && std::isfinite(r.normal_stress_pa) && r.normal_stress_pa != 0
                       ? r.shear_stress_pa / r.normal_stress_pa
                       : mean(r.friction_top, r.friction_bottom);
    }
    if (!rows.empty() && r.step <= rows.back().step) continue;  // `run 0` repeats the last line
    rows.push_back(r);
  }
  if (rows.empty()) throw Error(fmt::format("{}: no data rows: expected a plate-force time series", file.name()));
  return rows;
}

double shear_strain_at(const std::vector<TimeseriesRow>& rows, std::int64_t step) {
  if (rows.empty() || step < rows.front().step || step > rows.back().step) return nan;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].step >= step) {
      const double a = static_cast<double>(step - rows[k - 1].step) / static_cast<double>(rows[k].step - rows[k - 1].step);
      return rows[k - 1].shear_strain + a * (rows[k].shear_strain - rows[k - 1].shear_strain);
    }
  }
  return rows.front().shear_strain;
}

std::string timeseries_csv_text(const std::vector<TimeseriesRow>& rows) {
  std::string out;
  for (const auto& c : timeseries_columns()) out += (out.empty() ? "" : ",") + c;
  out += "\n";
  for (const TimeseriesRow& r : rows) {
    out += fmt::format("{},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
                       "{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g}\n",
                       r.step, r.time_s, r.stage, r.shear_strain, r.shear_stress_pa, r.normal_stress_pa,
                       r.shear_stress_top_pa, r.shear_stress_bottom_pa, r.normal_stress_top_pa,
                       r.normal_stress_bottom_pa, r.friction_top, r.friction_bottom, r.friction,
                       r.thickness_m, r.inertial_number, r.kinetic_energy_j,
                       r.contacts < 0 ? std::string("nan") : std::to_string(r.contacts), r.coordination);
  }
  return out;
}

}  // namespace gouge::readers
