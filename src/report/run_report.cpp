#include "report/run_report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/snapshot_hdf5.h"
#include "report/analysis_results.h"
#include "report/analysis_series_data.h"
#include "report/breakage_data.h"
#include "report/force_network_view.h"
#include "report/report_page.h"
#include "report/report_template.h"
#include "io/timeseries_table.h"

namespace gouge {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct Rounder {
  int digits;
  json operator()(double v) const {
    if (!std::isfinite(v)) return nullptr;
    if (v == 0.0) return 0.0;
    return std::stod(fmt::format("{:.{}g}", v, digits));
  }
  json operator()(const json& v) const {
    if (v.is_number_float()) return (*this)(v.get<double>());
    if (v.is_array()) {
      json out = json::array();
      for (const auto& e : v) out.push_back((*this)(e));
      return out;
    }
    return v;
  }
  json operator()(const std::vector<double>& v) const {
    json out = json::array();
    for (double e : v) out.push_back((*this)(e));
    return out;
  }
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Snapshot files by step, from their names (docs/run-folder.md).
std::map<std::int64_t, fs::path> snapshot_files(const fs::path& run_dir) {
  std::map<std::int64_t, fs::path> out;
  const fs::path dir = run_dir / "snapshots";
  if (!fs::is_directory(dir)) return out;
  static const std::regex name(R"(snapshot_(\d+)\.h5)");
  for (const auto& e : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (std::regex_match(f, m, name)) out[std::stoll(m[1])] = e.path();
  }
  return out;
}

const json& at_or_null(const json& o, const char* k) {
  static const json null_value = nullptr;
  return o.is_object() && o.contains(k) ? o.at(k) : null_value;
}

double number_or_nan(const json& v) { return v.is_number() ? v.get<double>() : std::nan(""); }

// mean and sample standard deviation
std::pair<double, double> mean_std(const std::vector<double>& v) {
  if (v.empty()) return {std::nan(""), std::nan("")};
  double s = 0;
  for (double x : v) s += x;
  const double m = s / double(v.size());
  double q = 0;
  for (double x : v) q += (x - m) * (x - m);
  return {m, v.size() > 1 ? std::sqrt(q / double(v.size() - 1)) : std::nan("")};
}

json timeseries_block(const TimeseriesTable& ts, const Rounder& r) {
  json cols = json::object();
  for (const auto& name : ts.names) {
    // Steps are integers and must not lose digits.
    if (name == "step") {
      json a = json::array();
      for (double v : ts.column(name)) a.push_back(std::isfinite(v) ? json(std::int64_t(v)) : json(nullptr));
      cols[name] = a;
    } else {
      cols[name] = r(ts.column(name));
    }
  }
  json out = {{"rows", ts.rows}, {"columns", cols}};
  out["stage"] = ts.stage.empty() ? json(nullptr) : json(ts.stage);
  return out;
}

json table1_block(const fs::path& run_dir, const std::string& run_name, const TimeseriesTable* ts,
                  const ReportOptions& options, const Rounder& r) {
  json row = json::array({run_name});
  std::string psd = "–", diameter = "–";
  json sigma = nullptr, velocity = nullptr;
  const fs::path config = run_dir / "config.toml";
  if (fs::exists(config)) {
    try {
      const toml::table t = toml::parse_file(config.string());
      const auto kind = t["psd"]["kind"].value<std::string>();
      if (kind) psd = *kind;
      const auto mean = t["psd"]["mean_diameter_m"].value<double>();
      const auto sd = t["psd"]["std_diameter_m"].value<double>();
      const auto dim = t["psd"]["fractal_dimension"].value<double>();
      if (kind && *kind != "gaussian" && dim) diameter = fmt::format("D = {:g}", *dim);
      else if (mean) diameter = sd ? fmt::format("{:.4g} ({:.3g})", *mean * 1e6, *sd * 1e6)
                                   : fmt::format("{:.4g}", *mean * 1e6);
      if (auto s = t["loading"]["normal_stress_pa"].value<double>()) sigma = r(*s * 1e-6);
      // 0 while the run still compacts: the velocity is known once shear begins.
      if (auto v = t["loading"]["shear_velocity_m_per_s"].value<double>(); v && *v > 0) velocity = r(*v);
    } catch (const toml::parse_error& e) {
      throw Error(fmt::format("{}:{}:{}: {}", config.string(), e.source().begin.line,
                              e.source().begin.column, e.description()));
    }
  }
  std::vector<double> friction, inertial;
  if (ts && ts->has("friction") && ts->has("shear_strain")) {
    const auto& f = ts->column("friction");
    const auto& g = ts->column("shear_strain");
    const auto* in = ts->has("inertial_number") ? &ts->column("inertial_number") : nullptr;
    for (std::size_t k = 0; k < ts->rows; ++k) {
      const bool shear = ts->stage.empty() || ts->stage[k] == stage_shear;
      if (!shear || !(g[k] >= options.steady_state_strain) || !std::isfinite(f[k])) continue;
      friction.push_back(f[k]);
      if (in && std::isfinite((*in)[k])) inertial.push_back((*in)[k]);
    }
  }
  const auto [fm, fs_] = mean_std(friction);
  const auto [im, is_] = mean_std(inertial);
  (void)is_;
  row.push_back(psd);
  row.push_back(diameter);
  row.push_back(sigma);
  row.push_back(velocity);
  row.push_back(r(im));
  row.push_back(r(fm));
  row.push_back(r(fs_));
  row.push_back(friction.size());
  return {{"columns", {"simulation", "psd", "diameter (µm): mean (std)", "σn (MPa)",
                       "shear velocity (m/s)", "inertial number (mean)", "friction (mean)",
                       "friction (stdev)",
                       fmt::format("samples (γ ≥ {:g})", options.steady_state_strain)}},
          {"rows", friction.empty() && !ts ? json::array() : json::array({row})}};
}

// The page's header of a summary_table2.csv column (analysis-files.md): words and units.
std::string table2_header(const std::string& column) {
  static const std::map<std::string, std::string> headers = {
      {"run", "simulation"},
      {"snapshots", "snapshots"},
      {"step_increment", "t_inc (steps)"},
      {"F_mean", "F_mean (N)"},
      {"F_max", "F_max (N)"},
      {"F_max_max", "largest F (N)"},
      {"Fc_abs_mean", "F_c mean (N)"},
      {"Fc_abs_std", "F_c stdev (N)"},
      {"Fc_rel_mean", "F_c(rel) = F_c/F_max mean"},
      {"Fc_rel_std", "F_c(rel) stdev"},
      {"Kp1_mean", "K+1 mean (particles)"},
      {"Kp1_std", "K+1 stdev (particles)"},
      {"chain_length_mean", "chain length mean (particles)"},
      {"chain_length_std", "chain length stdev (particles)"},
      {"backbone_mean", "backbone mean (particles)"},
      {"backbone_std", "backbone stdev (particles)"},
      {"dangling_mean", "dangling mean (particles)"},
      {"dangling_std", "dangling stdev (particles)"},
      {"non_percolating", "snapshots not percolating"},
      {"friction_mean", "friction mean"},
      {"friction_std", "friction stdev"}};
  const auto found = headers.find(column);
  return found == headers.end() ? column : found->second;
}

json table2_block(const AnalysisResults& a) {
  if (!a.table2) return {{"columns", json::array()}, {"rows", json::array()}};
  json columns = json::array();
  for (const auto& c : a.table2->columns) columns.push_back(table2_header(c));
  json rows = json::array();
  for (const auto& row : a.table2->rows) {
    json r = json::array();
    for (const auto& cell : row) {
      // Numbers as numbers (rounded on display), words as words, empty as null.
      if (cell.empty()) { r.push_back(nullptr); continue; }
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end && *end == '\0') r.push_back(v);
      else r.push_back(cell);
    }
    rows.push_back(r);
  }
  return {{"columns", columns}, {"rows", rows}};
}

// The per-snapshot blocks from snapshots.jsonl.
void analysis_blocks(const AnalysisResults& a, const Rounder& r, json& data) {
  json s = {{"step", json::array()}, {"shear_strain", json::array()}, {"f_mean_n", json::array()},
            {"f_max_n", json::array()}, {"contacts", json::array()}};
  json p = {{"step", json::array()}, {"shear_strain", json::array()}, {"f_c_n", json::array()},
            {"f_c_rel", json::array()}, {"k_plus_1", json::array()},
            {"chain_length", json::array()}, {"backbone", json::array()},
            {"spanning_clusters", json::array()}, {"f_mean_n", json::array()},
            {"f_max_n", json::array()}, {"friction", json::array()}};
  json orientation = {{"bins", 36}, {"xz", json::array()}, {"xy", json::array()},
                      {"fabric_angle_deg", json::array()}, {"fabric_angle_acute_deg", json::array()}};
  json force = {{"bin_width", 0.1}, {"density", json::array()}};
  json curves = json::array(), shapes = json::array();
  for (const json& o : a.snapshots) {
    const auto step = o["step"].get<std::int64_t>();
    const double strain = number_or_nan(at_or_null(o, "shear_strain"));
    s["step"].push_back(step);
    s["shear_strain"].push_back(r(strain));
    s["f_mean_n"].push_back(r(number_or_nan(at_or_null(o, "F_mean"))));
    s["f_max_n"].push_back(r(number_or_nan(at_or_null(o, "F_max"))));
    s["contacts"].push_back(at_or_null(o, "n_force_contacts"));
    p["step"].push_back(step);
    p["shear_strain"].push_back(r(strain));
    p["f_c_n"].push_back(r(number_or_nan(at_or_null(o, "F_c"))));
    p["f_c_rel"].push_back(r(number_or_nan(at_or_null(o, "F_c_rel"))));
    p["k_plus_1"].push_back(at_or_null(o, "K_plus_1"));
    p["chain_length"].push_back(at_or_null(o, "chain_length"));  // inside the K+1 cluster
    p["backbone"].push_back(at_or_null(o, "backbone"));
    p["spanning_clusters"].push_back(at_or_null(o, "spanning_clusters_at_F_c"));
    p["f_mean_n"].push_back(r(number_or_nan(at_or_null(o, "F_mean"))));
    p["f_max_n"].push_back(r(number_or_nan(at_or_null(o, "F_max"))));
    p["friction"].push_back(r(number_or_nan(at_or_null(at_or_null(o, "timeseries"), "friction"))));

    const json& orient = at_or_null(o, "orientation");
    const double strong = number_or_nan(at_or_null(orient, "strong_force_n"));
    auto fraction = [&](const char* key) {
      json out = json::array();
      const json& h = at_or_null(orient, key);
      if (h.is_array())
        for (const auto& v : h) out.push_back(r(strong > 0 ? v.get<double>() / strong : 0.0));
      return out;
    };
    if (orient.is_object()) orientation["bins"] = orient.value("bins", 36);
    orientation["xz"].push_back(fraction("shear_normal"));
    orientation["xy"].push_back(fraction("shear_transverse"));
    const json& fabric = at_or_null(orient, "fabric_strong");
    orientation["fabric_angle_deg"].push_back(r(number_or_nan(at_or_null(fabric, "angle_deg"))));
    orientation["fabric_angle_acute_deg"].push_back(
        r(number_or_nan(at_or_null(fabric, "angle_acute_deg"))));

    const json& h = at_or_null(o, "force_histogram");
    json density = json::array();
    if (h.is_object() && h.contains("counts")) {
      const double width = (h.value("hi", 10.0) - h.value("lo", 0.0)) / h.value("bins", 100);
      force["bin_width"] = width;
      const double n = number_or_nan(at_or_null(o, "n_force_contacts"));
      for (const auto& c : h["counts"]) density.push_back(r(n > 0 ? c.get<double>() / (n * width) : 0.0));
    }
    force["density"].push_back(density);

    const json& pc = at_or_null(o, "percolation_curve");
    if (pc.is_object())
      curves.push_back({{"step", step}, {"f_t_rel", r(pc["F_t_rel"])},
                        {"spanning_clusters", pc["spanning_clusters"]},
                        {"largest_cluster", pc["largest_cluster_size"]},
                        {"largest_spanning", at_or_null(pc, "largest_spanning_size")}});
    const json& thresholds = at_or_null(o, "thresholds");
    if (thresholds.is_array()) {
      for (const json& t : thresholds) {
        json entry = {{"step", step}, {"name", t.value("name", "")},
                      {"f_t_rel", r(number_or_nan(at_or_null(t, "F_t_rel")))},
                      {"size", json::array()}, {"linear", json::array()}, {"planar", json::array()},
                      {"isotropic", json::array()}, {"angle_deg", json::array()}};
        const json& spanning = at_or_null(t, "spanning");
        if (spanning.is_array())
          for (const json& c : spanning) {
            entry["size"].push_back(at_or_null(c, "size"));
            entry["linear"].push_back(r(number_or_nan(at_or_null(c, "linearity"))));
            entry["planar"].push_back(r(number_or_nan(at_or_null(c, "planarity"))));
            entry["isotropic"].push_back(r(number_or_nan(at_or_null(c, "isotropy"))));
            entry["angle_deg"].push_back(r(number_or_nan(at_or_null(c, "long_axis_angle_deg"))));
          }
        shapes.push_back(entry);
      }
    }
  }
  data["snapshots"] = s;
  data["percolation"] = p;
  data["orientation"] = orientation;
  data["force_distribution"] = force;
  data["percolation_curves"] = curves;
  data["cluster_shapes"] = shapes;
}

std::vector<std::int64_t> choose_network_steps(const std::vector<std::int64_t>& steps,
                                               const ReportOptions& o) {
  if (!o.network_steps.empty()) {
    for (auto s : o.network_steps)
      if (!std::binary_search(steps.begin(), steps.end(), s))
        throw Error(fmt::format("--network-steps: no snapshot at step {} in this run", s));
    return o.network_steps;
  }
  if (o.all_networks || steps.size() <= o.max_network_snapshots) return steps;
  std::set<std::int64_t> chosen;
  const std::size_t n = std::max<std::size_t>(o.max_network_snapshots, 1);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t at = n == 1 ? steps.size() - 1 : (steps.size() - 1) - k * (steps.size() - 1) / (n - 1);
    chosen.insert(steps[at]);
  }
  return {chosen.begin(), chosen.end()};
}

}  // namespace

json collect_report_data(const fs::path& run_dir_in, const ReportOptions& options) {
  if (!fs::is_directory(run_dir_in)) throw Error(run_dir_in.string() + ": not a folder");
  const fs::path run_dir = fs::canonical(run_dir_in);
  const Rounder r{options.significant_digits};
  const std::string run_name = run_dir.filename().string();
  json data;
  data["format"] = "gouge-report-data";
  data["format_version"] = 1;
  data["gouge_version"] = "0.1.0";
  data["run"] = {{"name", run_name}, {"path", run_dir.string()}};

  const fs::path config = run_dir / "config.toml";
  data["config_toml"] = fs::exists(config) ? json(read_text(config)) : json(nullptr);

  std::optional<TimeseriesTable> ts;
  if (fs::exists(run_dir / "timeseries.csv")) ts = read_timeseries_csv(run_dir / "timeseries.csv");
  data["timeseries"] = ts ? timeseries_block(*ts, r) : json(nullptr);

  const AnalysisResults analysis = read_analysis_results(run_dir);
  const auto files = snapshot_files(run_dir);
  if (!ts && files.empty() && !analysis.present())
    throw Error(run_dir.string() + ": not a run folder (no timeseries.csv, no snapshots/*.h5, "
                "no analysis/snapshots.jsonl)");

  std::map<std::int64_t, std::size_t> total_contacts;
  if (analysis.present()) {
    analysis_blocks(analysis, r, data);
    for (const auto& o : analysis.snapshots)
      if (o.contains("n_force_contacts") && o["n_force_contacts"].is_number())
        total_contacts[o["step"].get<std::int64_t>()] = o["n_force_contacts"].get<std::size_t>();
  } else {
    data["snapshots"] = nullptr;
    data["percolation"] = nullptr;
    data["orientation"] = nullptr;
    data["force_distribution"] = nullptr;
    data["percolation_curves"] = nullptr;
    data["cluster_shapes"] = nullptr;
  }
  data["breakage"] = breakage_block(run_dir, analysis, options.significant_digits);  // bonds only
  // The in-run series ([analysis] every_steps), when the run wrote one.
  data["analysis_series"] = analysis_series_block(run_dir, ts ? &*ts : nullptr, options.significant_digits);

  // Networks: steps known from the analysis or from the snapshot files.
  std::vector<std::int64_t> steps;
  for (const auto& o : analysis.snapshots) steps.push_back(o["step"].get<std::int64_t>());
  for (const auto& [step, path] : files) steps.push_back(step);
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  json networks = json::array();
  json fallback_snapshots = {{"step", json::array()}, {"shear_strain", json::array()},
                             {"f_mean_n", json::array()}, {"f_max_n", json::array()},
                             {"contacts", json::array()}};
  std::size_t budget = options.max_network_contacts;
  const auto chosen = steps.empty() ? std::vector<std::int64_t>{} : choose_network_steps(steps, options);
  // Latest first, so that the budget keeps the end of the run.
  for (auto it = chosen.rbegin(); it != chosen.rend(); ++it) {
    ForceNetworkView net;
    if (const auto file = analysis.network_file(*it)) {
      net = read_network_file(*file);
    } else if (files.count(*it)) {
      net = network_from_snapshot(read_snapshot_hdf5(files.at(*it)), options.network_min_force_over_mean);
    } else {
      continue;
    }
    if (total_contacts.count(*it)) net.contacts_total = total_contacts[*it];
    if (!networks.empty() && net.size() > budget) continue;
    budget -= std::min(budget, net.size());
    networks.push_back(embed_network(net));
  }
  std::sort(networks.begin(), networks.end(),
            [](const json& a, const json& b) { return a["step"] < b["step"]; });
  if (!analysis.present())
    for (const auto& n : networks) {
      fallback_snapshots["step"].push_back(n["step"]);
      fallback_snapshots["shear_strain"].push_back(r(n["shear_strain"].get<double>()));
      fallback_snapshots["f_mean_n"].push_back(r(n["f_mean_n"].get<double>()));
      fallback_snapshots["f_max_n"].push_back(r(n["f_max_n"].get<double>()));
      fallback_snapshots["contacts"].push_back(n["contacts_total"]);
    }
  if (!analysis.present() && !networks.empty()) data["snapshots"] = fallback_snapshots;
  data["networks"] = networks;

  data["table1"] = table1_block(run_dir, run_name, ts ? &*ts : nullptr, options, r);
  data["table2"] = table2_block(analysis);
  data["strain_window"] = options.strain_window
      ? json::array({options.strain_window->first, options.strain_window->second})
      : json(nullptr);

  std::string summary = fmt::format("{} snapshot{}", steps.size(), steps.size() == 1 ? "" : "s");
  if (ts && ts->has("shear_strain") && ts->rows)
    summary += fmt::format(", shear strain up to {:.4g}", ts->column("shear_strain").back());
  if (!analysis.present()) summary += "; no analysis yet (run `gouge analyze " + run_dir.string() + "`)";
  data["summary"] = summary;
  return data;
}

fs::path write_report(const fs::path& run_dir, const ReportOptions& options) {
  const json data = collect_report_data(run_dir, options);
  const std::string page = fill_report_template(report_template_html(), data);
  const fs::path out = options.output.empty() ? run_dir / "report.html" : options.output;
  write_text_atomically(out, page);
  return out;
}

}  // namespace gouge
