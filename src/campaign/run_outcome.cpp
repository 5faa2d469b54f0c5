#include "campaign/run_outcome.h"

#include <algorithm>

#include "core/error.h"
#include "engine/resolved_config.h"
#include "io/config_toml.h"

namespace gouge::campaign {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

}  // namespace

void collect_outcome(RunOutcome& o, double steady_state_strain, int analysis_threads) {
  try {
    // The run's configuration as the campaign gives it (auto values left at 0, so that the
    // tables can tell an inertial-number run from a set-velocity one).
    o.config = undo_derived_values(parse_config_toml(o.dir / "config.toml"),
                                   parse_config_toml(o.run.config, o.run.overrides));
    o.friction = friction_statistics(o.dir / "timeseries.csv", steady_state_strain);
    if (!std::filesystem::is_directory(o.dir / "snapshots")) {
      o.error = "no snapshots";
      return;
    }
    analysis::RunOptions options;
    options.threads = analysis_threads;
    const analysis::RunAnalysis a = analysis::analyze_run(o.dir, options);
    analysis::write_run_files(o.dir / "analysis", a, options);
    o.table2 = a.table2;
    o.statements = statement_measures(a);
    std::vector<double> increments;
    const analysis::SnapshotRecord* previous = nullptr;
    const analysis::SnapshotRecord* last = nullptr;
    for (const auto& r : a.snapshots) {
      if (!r.selected) continue;
      if (previous) increments.push_back(r.analysis.shear_strain - previous->analysis.shear_strain);
      previous = last = &r;
    }
    o.strain_increment = median(increments);
    if (last) {
      LastSnapshot s;
      const auto& an = last->analysis;
      s.shear_strain = an.shear_strain;
      if (an.sweep.percolates()) {
        s.F_c_rel = an.forces.F_max > 0 ? an.sweep.F_c / an.forces.F_max : NAN;
        s.K_plus_1 = an.sweep.K_plus_1();
      }
      for (const auto& t : an.thresholds) s.spanning_clusters.emplace_back(t.spec.name, t.clusters.spanning_clusters);
      o.last_snapshot = s;
    }
  } catch (const std::exception& e) {  // gouge::Error, or an HDF5 / filesystem failure
    o.error = e.what();
  }
}

}  // namespace gouge::campaign
