#include "analysis/snapshot_measures.h"

#include <cmath>

#include <fmt/format.h>

#include "analysis/csv_cell.h"

namespace gouge::analysis {


std::vector<MeasureCell> snapshot_measures(const SnapshotAnalysis& a) {
  std::vector<MeasureCell> row;
  const auto add = [&](std::string name, std::string text) { row.push_back({std::move(name), std::move(text)}); };
  const auto count = [](std::size_t n) { return std::to_string(n); };
  const bool p = a.sweep.percolates();
  add("n_particles", count(a.n_particles));
  add("n_gouge_particles", count(a.n_gouge_particles));
  add("n_contacts", count(a.graph.n_contacts_total));
  add("n_force_contacts", count(a.forces.n));
  add("n_gouge_contacts", count(a.graph.n_edges));
  add("n_top_contacts", count(a.graph.n_top));
  add("n_bottom_contacts", count(a.graph.n_bottom));
  add("F_mean", csv_cell(a.forces.F_mean));
  add("F_max", csv_cell(a.forces.F_max));
  add("F_median", csv_cell(a.forces.F_median));
  add("strong_fraction", csv_cell(a.forces.strong_fraction));
  add("strong_force_share", csv_cell(a.forces.strong_force_share));
  add("F_c", csv_cell(a.sweep.F_c));
  add("F_c_rel", csv_cell(a.forces.F_max > 0 ? a.sweep.F_c / a.forces.F_max : NAN));
  add("F_c_over_F_mean", csv_cell(a.forces.F_mean > 0 ? a.sweep.F_c / a.forces.F_mean : NAN));
  add("K_plus_1", p ? count(a.sweep.K_plus_1()) : std::string());
  const SpanningPaths* paths = kp1_spanning_paths(a);  // inside the K+1 cluster
  add("chain_length", paths ? count(paths->chain_length) : std::string());
  add("backbone", paths ? count(paths->backbone) : std::string());
  add("dangling", paths ? count(paths->dangling()) : std::string());
  add("spanning_clusters_at_F_c", count(a.sweep.spanning_sizes_at_F_c.size()));
  add("network_contacts_at_F_c", count(a.sweep.network_contacts_at_F_c));
  for (const auto& t : a.thresholds)
    add("spanning_clusters_" + t.spec.name, t.F_t ? count(t.clusters.spanning_clusters) : std::string());
  for (const auto& t : a.thresholds)
    add("largest_spanning_" + t.spec.name,
        t.F_t ? count(t.clusters.spanning_clusters ? t.clusters.clusters[0].size : 0) : std::string());
  const auto& f = a.orientation.fabric_strong;
  const ThresholdResult* k = find_threshold(a, "1Fc");
  const ClusterGeometry* g = k && !k->spanning_geometry.empty() ? &k->spanning_geometry[0] : nullptr;
  add("fabric_angle_deg", csv_cell(f.angle_deg));
  add("fabric_angle_acute_deg", csv_cell(f.angle_acute_deg));
  add("fabric_anisotropy", csv_cell(f.anisotropy));
  add("kp1_linearity", csv_cell(g ? g->linearity : NAN));
  add("kp1_planarity", csv_cell(g ? g->planarity : NAN));
  add("kp1_isotropy", csv_cell(g ? g->isotropy : NAN));
  add("kp1_long_axis_angle_deg", csv_cell(g ? g->long_axis_angle_deg : NAN));
  return row;
}

std::vector<std::string> snapshot_measure_names(const AnalysisOptions& options) {
  SnapshotAnalysis empty;
  for (const auto& spec : options.thresholds) {
    ThresholdResult t;
    t.spec = spec;  // (no F_t: every cell empty, the names as an analysis with these options gives them)
    empty.thresholds.push_back(std::move(t));
  }
  std::vector<std::string> names;
  for (auto& c : snapshot_measures(empty)) names.push_back(std::move(c.name));
  return names;
}

}  // namespace gouge::analysis
