#include "analysis/run_analysis.h"

#include <algorithm>
#include <exception>
#include <mutex>

#include <fmt/format.h>
#include <omp.h>

#include "analysis/analysis_json.h"
#include "analysis/axis_angle.h"
#include "analysis/csv_cell.h"
#include "analysis/fragment_lineage.h"
#include "analysis/snapshot_measures.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/memory_reuse.h"
#include "core/snapshot_file_name.h"
#include "io/bond_breaks_hdf5.h"
#include "io/snapshot_hdf5.h"

namespace gouge::analysis {

namespace fs = std::filesystem;

SnapshotSource hdf5_snapshot_source(const fs::path& path, const std::string& name,
                                    SnapshotContent content) {
  return {name, [path, content] { return read_snapshot_hdf5(path, content); }};
}

std::string network_file_name(std::int64_t step) { return snapshot_file_stem(step) + ".json"; }

std::string fragment_table_file_name(std::int64_t step) { return snapshot_file_stem(step) + ".csv"; }

namespace {

double mean_of(const std::vector<double>& v) {
  double s = 0;
  std::size_t n = 0;
  for (double x : v)
    if (!std::isnan(x)) { s += x; ++n; }
  return n ? s / double(n) : NAN;
}

double std_of(const std::vector<double>& v) {
  const double m = mean_of(v);
  double s = 0;
  std::size_t n = 0;
  for (double x : v)
    if (!std::isnan(x)) { s += (x - m) * (x - m); ++n; }
  return n > 1 ? std::sqrt(s / double(n - 1)) : NAN;
}

double friction_of(const SnapshotRecord& r) { return r.timeseries ? r.timeseries->friction : NAN; }

double fc_rel(const SnapshotAnalysis& a) {
  return a.forces.F_max > 0 ? a.sweep.F_c / a.forces.F_max : NAN;
}

Table2Row table2(const std::vector<SnapshotRecord>& records, const std::string& run) {
  Table2Row t;
  t.run = run;
  std::vector<double> F_mean, F_max, Fc, Fc_rel, Kp1, mu, steps, chain, backbone, dangling;
  for (const auto& r : records) {
    if (!r.selected) continue;
    const auto& a = r.analysis;
    ++t.snapshots;
    steps.push_back(double(a.step));
    F_mean.push_back(a.forces.F_mean);
    F_max.push_back(a.forces.F_max);
    if (!a.sweep.percolates()) ++t.non_percolating;
    Fc.push_back(a.sweep.F_c);
    Fc_rel.push_back(fc_rel(a));
    Kp1.push_back(a.sweep.percolates() ? double(a.sweep.K_plus_1()) : NAN);
    const SpanningPaths* paths = kp1_spanning_paths(a);
    chain.push_back(paths ? double(paths->chain_length) : NAN);
    backbone.push_back(paths ? double(paths->backbone) : NAN);
    dangling.push_back(paths ? double(paths->dangling()) : NAN);
    mu.push_back(friction_of(r));
  }
  std::vector<double> increments;
  for (std::size_t k = 1; k < steps.size(); ++k) increments.push_back(steps[k] - steps[k - 1]);
  if (!increments.empty()) {
    std::sort(increments.begin(), increments.end());
    const std::size_t h = increments.size() / 2;
    t.step_increment = increments.size() % 2 ? increments[h] : 0.5 * (increments[h - 1] + increments[h]);
  }
  t.F_mean = mean_of(F_mean);
  t.F_max = mean_of(F_max);
  for (double x : F_max)
    if (!std::isnan(x)) t.F_max_max = std::isnan(t.F_max_max) ? x : std::max(t.F_max_max, x);
  t.Fc_abs_mean = mean_of(Fc);
  t.Fc_abs_std = std_of(Fc);
  t.Fc_rel_mean = mean_of(Fc_rel);
  t.Fc_rel_std = std_of(Fc_rel);
  t.Kp1_mean = mean_of(Kp1);
  t.Kp1_std = std_of(Kp1);
  t.chain_length_mean = mean_of(chain);
  t.chain_length_std = std_of(chain);
  t.backbone_mean = mean_of(backbone);
  t.backbone_std = std_of(backbone);
  t.dangling_mean = mean_of(dangling);
  t.dangling_std = std_of(dangling);
  t.friction_mean = mean_of(mu);
  t.friction_std = std_of(mu);
  return t;
}

// The per-snapshot series that the correlations and the friction-drop responses look at, over
// the selected snapshots in step order.
struct MeasureSeries {
  std::vector<double> friction;
  std::vector<std::pair<std::string, std::vector<double>>> metrics;
};

MeasureSeries measure_series(const std::vector<SnapshotRecord>& records) {
  MeasureSeries s;
  s.metrics = {{"F_c", {}}, {"F_c_rel", {}}, {"K_plus_1", {}}, {"spanning_clusters_at_F_c", {}},
               {"fabric_angle_deg", {}}};
  for (const auto& r : records) {
    if (!r.selected) continue;
    const auto& a = r.analysis;
    const bool p = a.sweep.percolates();
    s.friction.push_back(friction_of(r));
    s.metrics[0].second.push_back(a.sweep.F_c);
    s.metrics[1].second.push_back(fc_rel(a));
    s.metrics[2].second.push_back(p ? double(a.sweep.K_plus_1()) : NAN);
    s.metrics[3].second.push_back(p ? double(a.sweep.spanning_sizes_at_F_c.size()) : NAN);
    s.metrics[4].second.push_back(a.orientation.fabric_strong.angle_deg);
  }
  return s;
}

std::vector<FrictionDropResponse> drop_responses(const MeasureSeries& s) {
  std::vector<FrictionDropResponse> out;
  for (const auto& [name, x] : s.metrics)
    if (name == "F_c" || name == "F_c_rel" || name == "K_plus_1")
      out.push_back(friction_drop_response(name, s.friction, x));
  return out;
}

std::vector<CorrelationRow> correlations(const MeasureSeries& s, const std::vector<int>& lags) {
  const auto& mu = s.friction;
  const auto& metrics = s.metrics;
  std::vector<CorrelationRow> out;
  const long n = long(mu.size());
  for (const auto& [name, x] : metrics) {
    for (int lag : lags) {
      // metric of snapshot k against friction of snapshot k + lag
      std::vector<double> xs, ys;
      for (long k = 0; k < n; ++k) {
        const long q = k + lag;
        if (q < 0 || q >= n) continue;
        xs.push_back(x[std::size_t(k)]);
        ys.push_back(mu[std::size_t(q)]);
      }
      out.push_back({name, "friction", "pearson", lag, pearson(xs, ys)});
      out.push_back({name, "friction", "spearman", lag, spearman(xs, ys)});
    }
  }
  return out;
}


}  // namespace

AnalysedSnapshot analyze_run_snapshot(const Snapshot& snapshot, const std::string& name,
                                      const std::optional<FrictionSeries>& timeseries,
                                      const RunOptions& options,
                                      const std::optional<fs::path>& network_dir) {
  AnalysedSnapshot out;
  SnapshotRecord& r = out.record;
  r.file = name;
  try {
    r.analysis = analyze_snapshot(snapshot, options.analysis);
  } catch (const Error& e) {
    throw Error(name + ": " + e.what());
  }
  if (timeseries) r.timeseries = timeseries->nearest(snapshot.step);
  if (network_dir)
    write_text_atomically(*network_dir / network_file_name(snapshot.step),
                          network_json(snapshot, r.analysis, options.network_max_contacts));
  std::optional<FragmentSet> set;
  if (has_fragments(snapshot, options.fragments)) {
    try {
      set = find_fragments(snapshot, options.fragments.breaks.get());
      r.fragments = summarize_fragments(snapshot, *set, options.fragments);
      if (network_dir) {
        const fs::path dir = network_dir->parent_path() / "fragments";
        fs::create_directories(dir);
        write_text_atomically(dir / fragment_table_file_name(snapshot.step), fragment_table_csv(*set));
      }
    } catch (const Error& e) {
      throw Error(name + ": " + e.what());
    }
  }
  nlohmann::json line = snapshot_json(r.analysis, r.timeseries, r.file);
  r.analysis.release_per_contact_data();
  // The other levels of the network (breakable grains); the contacts' is the analysis above.
  for (const NetworkLevel level : options.network_levels) {
    NetworkLevelAnalysis l;
    if (level == NetworkLevel::contacts) {
      l.analysis = r.analysis;
      l.K_plus_1_particles = r.analysis.sweep.percolates() ? r.analysis.sweep.K_plus_1() : 0;
    } else {
      try {
        l = analyze_network_level(snapshot, level, options.analysis, set ? &*set : nullptr);
      } catch (const Error& e) {
        throw Error(name + ": " + e.what());
      }
      l.analysis.release_per_contact_data();
    }
    r.levels.push_back(std::move(l));
  }
  if (!r.levels.empty()) line["network_levels"] = network_levels_json(r.levels);
  out.json_line = line.dump();
  return out;
}

bool writes_network_file(const RunOptions& options, std::size_t index) {
  return options.network_every > 0 && index % std::size_t(options.network_every) == 0;
}

RunAnalysis summarize_run(std::vector<AnalysedSnapshot> snapshots, const RunOptions& options,
                          const std::string& run_name) {
  // Step order (sources usually are already).
  std::stable_sort(snapshots.begin(), snapshots.end(), [](const auto& a, const auto& b) {
    return a.record.analysis.step < b.record.analysis.step;
  });
  RunAnalysis run;
  for (auto& s : snapshots) {
    SnapshotRecord& r = s.record;
    const bool shear_stage = !r.timeseries || r.timeseries->stage.empty() || r.timeseries->stage == "shear";
    // The snapshot gouge writes at the end of compaction (strain 0) is not of the shear stage,
    // though the nearest row of timeseries.csv may already say "shear".
    const bool compaction_end = r.analysis.source == "gouge" && r.analysis.shear_strain == 0.0;
    r.selected = shear_stage && !compaction_end && !(r.analysis.shear_strain < options.min_strain);
    run.snapshots.push_back(std::move(r));
    run.json_lines.push_back(std::move(s.json_line));
  }
  run.table2 = table2(run.snapshots, run_name);
  const MeasureSeries series = measure_series(run.snapshots);
  run.correlations = correlations(series, options.lags);
  run.friction_drops = drop_responses(series);
  return run;
}

RunAnalysis analyze_snapshots(const std::vector<SnapshotSource>& sources,
                              const std::optional<FrictionSeries>& timeseries,
                              const RunOptions& options, const std::string& run_name,
                              const std::optional<fs::path>& network_dir) {
  const std::size_t n = sources.size();
  std::vector<AnalysedSnapshot> analysed(n);
  std::vector<std::exception_ptr> errors(n);
  std::size_t done = 0;
  std::mutex progress_mutex;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t k = 0; k < n; ++k) {
    try {
      advise_huge_pages_in_heap();
      const Snapshot snapshot = sources[k].load();
      analysed[k] = analyze_run_snapshot(snapshot, sources[k].name, timeseries, options,
                                         writes_network_file(options, k) ? network_dir : std::nullopt);
    } catch (...) {
      errors[k] = std::current_exception();
    }
    if (options.progress) {
      std::lock_guard lock(progress_mutex);
      options.progress(++done, n);
    }
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return summarize_run(std::move(analysed), options, run_name);
}

RunAnalysis analyze_run(const fs::path& run_dir, const RunOptions& options) {
  if (!fs::is_directory(run_dir)) throw Error(run_dir.string() + ": not a run folder");
  const fs::path snapshot_dir = run_dir / "snapshots";
  if (!fs::is_directory(snapshot_dir))
    throw Error(run_dir.string() + ": no snapshots/ folder (expected RUN_DIR/snapshots/*.h5)");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(snapshot_dir))
    if (entry.is_regular_file() && entry.path().extension() == ".h5") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw Error(snapshot_dir.string() + ": no snapshot files (*.h5)");
  // The particle level with bonds needs the bonds' forces, which the analysis' reading leaves out.
  const bool bond_forces = std::count(options.network_levels.begin(), options.network_levels.end(),
                                      NetworkLevel::particles) > 0;
  std::vector<SnapshotSource> sources;
  for (const auto& f : files)
    sources.push_back(hdf5_snapshot_source(f, (fs::path("snapshots") / f.filename()).string(),
                                           bond_forces ? SnapshotContent::everything
                                                       : SnapshotContent::analysis));
  std::optional<FrictionSeries> timeseries;
  if (fs::exists(run_dir / "timeseries.csv")) timeseries = FrictionSeries::read(run_dir / "timeseries.csv");
  RunOptions run_options = options;
  if (fs::exists(run_dir / "bond_breaks.h5") && !run_options.fragments.breaks)
    run_options.fragments.breaks =
        std::make_shared<const BreakGrains>(read_bond_breaks(run_dir / "bond_breaks.h5"));
  const fs::path out_dir = run_dir / "analysis";
  fs::create_directories(out_dir / "network");
  const fs::path absolute = fs::absolute(run_dir).lexically_normal();
  const std::string run_name = (absolute.has_filename() ? absolute : absolute.parent_path()).filename().string();
  RunAnalysis run = analyze_snapshots(sources, timeseries, run_options, run_name, out_dir / "network");
  write_run_files(out_dir, run, run_options);
  run.fracture_events = write_fracture_events(run_dir, run_options.fracture_events);
  return run;
}

void write_run_files(const fs::path& dir, const RunAnalysis& run, const RunOptions& options) {
  // per_snapshot.csv: the time-series join, then the measures (analysis/snapshot_measures, the
  // in-run series' columns too), then the file
  std::string csv =
      "step,time_s,shear_strain,stage,friction,friction_top,friction_bottom,normal_stress_pa,"
      "shear_stress_pa,timeseries_step";
  for (const auto& name : snapshot_measure_names(options.analysis)) csv += "," + name;
  csv += ",file\n";
  for (const auto& r : run.snapshots) {
    const auto& a = r.analysis;
    const auto& ts = r.timeseries;
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{}", a.step, csv_cell(a.time_s), csv_cell(a.shear_strain),
                       ts ? ts->stage : "", csv_cell(ts ? ts->friction : NAN),
                       csv_cell(ts ? ts->friction_top : NAN), csv_cell(ts ? ts->friction_bottom : NAN),
                       csv_cell(ts ? ts->normal_stress_pa : NAN), csv_cell(ts ? ts->shear_stress_pa : NAN),
                       ts ? std::to_string(ts->step) : "");
    for (const auto& m : snapshot_measures(a)) csv += "," + m.text;
    csv += "," + r.file + "\n";
  }
  write_text_atomically(dir / "per_snapshot.csv", csv);

  std::string jsonl;
  for (const auto& line : run.json_lines) jsonl += line + "\n";
  write_text_atomically(dir / "snapshots.jsonl", jsonl);

  const Table2Row& t = run.table2;
  const std::string header =
      "run,snapshots,step_increment,F_mean,F_max,F_max_max,Fc_abs_mean,Fc_abs_std,Fc_rel_mean,"
      "Fc_rel_std,Kp1_mean,Kp1_std,chain_length_mean,chain_length_std,backbone_mean,backbone_std,"
      "dangling_mean,dangling_std,non_percolating,friction_mean,friction_std";
  const std::vector<std::string> values = {
      t.run, std::to_string(t.snapshots), csv_cell(t.step_increment), csv_cell(t.F_mean), csv_cell(t.F_max),
      csv_cell(t.F_max_max), csv_cell(t.Fc_abs_mean), csv_cell(t.Fc_abs_std), csv_cell(t.Fc_rel_mean),
      csv_cell(t.Fc_rel_std), csv_cell(t.Kp1_mean), csv_cell(t.Kp1_std), csv_cell(t.chain_length_mean),
      csv_cell(t.chain_length_std), csv_cell(t.backbone_mean), csv_cell(t.backbone_std), csv_cell(t.dangling_mean),
      csv_cell(t.dangling_std), std::to_string(t.non_percolating), csv_cell(t.friction_mean),
      csv_cell(t.friction_std)};
  write_text_atomically(dir / "summary_table2.csv", header + "\n" + fmt::format("{}", fmt::join(values, ",")) + "\n");
  std::string md = "| " + fmt::format("{}", fmt::join(std::vector<std::string>{
      "run", "snaps / t_inc", "F mean (N)", "F max (N)", "Fc abs mean (N)", "Fc abs std (N)",
      "Fc rel mean", "Fc rel std", "K+1 mean", "K+1 std", "non-percolating", "friction mean",
      "friction std"}, " | ")) + " |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto g5 = [](double x) { return std::isfinite(x) ? fmt::format("{:.5g}", x) : std::string("-"); };
  md += fmt::format("| {} | {} / {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", t.run,
                    t.snapshots, g5(t.step_increment), g5(t.F_mean), g5(t.F_max), g5(t.Fc_abs_mean),
                    g5(t.Fc_abs_std), g5(t.Fc_rel_mean), g5(t.Fc_rel_std), g5(t.Kp1_mean),
                    g5(t.Kp1_std), t.non_percolating, g5(t.friction_mean), g5(t.friction_std));
  md += "\nMeans and sample standard deviations over the snapshots in the shear stage";
  md += options.min_strain > 0 ? fmt::format(" at shear strain >= {}", options.min_strain) : std::string();
  md += "; F_c and K+1 over the percolating ones.\n";
  md += fmt::format("\nInside the K+1 cluster (analysis.md): chain length {} +- {}, backbone {} +- {}, "
                    "dangling {} +- {} particles.\n",
                    g5(t.chain_length_mean), g5(t.chain_length_std), g5(t.backbone_mean),
                    g5(t.backbone_std), g5(t.dangling_mean), g5(t.dangling_std));
  write_text_atomically(dir / "summary_table2.md", md);

  std::string corr = "metric,versus,method,lag,n,r,p_value\n";
  for (const auto& c : run.correlations)
    corr += fmt::format("{},{},{},{},{},{},{}\n", c.metric, c.versus, c.method, c.lag, c.value.n,
                        csv_cell(c.value.r), csv_cell(c.value.p_value));
  write_text_atomically(dir / "correlations.csv", corr);

  std::string drops = "metric,friction_drops,rises,falls,sign_test_p,increments_n,increments_r,increments_p_value\n";
  for (const auto& d : run.friction_drops)
    drops += fmt::format("{},{},{},{},{},{},{},{}\n", d.metric, d.drops, d.rises, d.falls,
                         csv_cell(d.sign_test_p), d.increments.n, csv_cell(d.increments.r),
                         csv_cell(d.increments.p_value));
  write_text_atomically(dir / "friction_drops.csv", drops);

  // Force networks of breakable grains at the levels asked for (--network-level).
  if (!options.network_levels.empty()) {
    std::string levels = "step,time_s,shear_strain," + network_level_csv_header(options.analysis) + ",file\n";
    for (const auto& r : run.snapshots)
      for (const auto& l : r.levels)
        levels += fmt::format("{},{},{},{},{}\n", r.analysis.step, csv_cell(r.analysis.time_s),
                              csv_cell(r.analysis.shear_strain), network_level_csv_cells(l), r.file);
    write_text_atomically(dir / "network_levels.csv", levels);
  }

  // Breakable grains only: a run without bonds gets no new file.
  if (std::any_of(run.snapshots.begin(), run.snapshots.end(), [](const auto& r) { return r.fragments.has_value(); })) {
    std::string fragments =
        "step,time_s,shear_strain,gouge_particles,intact_bonds,fragments,largest_fragment_particles,"
        "largest_fragment_mass_fraction,D,D_error,x_min_m,n_tail,ks_distance,D_lsq,lognormal_mu,"
        "lognormal_sigma,loglik_ratio,vuong_z,vuong_p,grains,broken_grains,splitting_grains,"
        "abrasion_grains,splitting_share,splitting_area_share,file\n";
    for (const auto& r : run.snapshots) {
      if (!r.fragments) continue;
      const FragmentSummary& f = *r.fragments;
      const PowerLawFit& pl = f.fit.power_law;
      const LognormalComparison& ln = f.fit.lognormal;
      const GrainBreakage& g = f.breakage;
      fragments += fmt::format("{},{},{},{},{},{},{},{},", r.analysis.step, csv_cell(r.analysis.time_s),
                               csv_cell(r.analysis.shear_strain), f.gouge_particles, f.intact_bonds,
                               f.fragments, f.largest_fragment_particles,
                               csv_cell(f.largest_fragment_mass_fraction));
      fragments += fmt::format("{},{},{},{},{},{},{},{},{},{},{},", csv_cell(pl.D), csv_cell(pl.D_error),
                               csv_cell(pl.x_min), pl.n_tail, csv_cell(pl.ks_distance), csv_cell(f.fit.D_lsq),
                               csv_cell(ln.mu), csv_cell(ln.sigma), csv_cell(ln.log_likelihood_ratio),
                               csv_cell(ln.vuong_z), csv_cell(ln.p_value));
      fragments += fmt::format("{},{},{},{},{},{},{}\n", g.grains, g.broken_grains, g.splitting,
                               g.abrasion, csv_cell(g.splitting_share), csv_cell(g.splitting_area_share),
                               r.file);
    }
    write_text_atomically(dir / "fragments.csv", fragments);
    write_fragment_lineage(dir, run, options.fragments);
  }
}

}  // namespace gouge::analysis
