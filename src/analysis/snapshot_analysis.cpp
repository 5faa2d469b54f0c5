#include "analysis/snapshot_analysis.h"

#include "analysis/force_order.h"
#include <algorithm>
#include <limits>

#include "core/error.h"
#include "core/large_buffer.h"

namespace gouge::analysis {

void SnapshotAnalysis::release_per_contact_data() {
  release_memory(graph.particle_of_node);
  release_memory(graph.node_of_particle);
  release_memory(graph.contact_index);
  release_memory(graph.force_n);
  release_memory(graph.node_a);
  release_memory(graph.node_b);
  release_memory(graph.branch_m);
  release_memory(graph.force_vector_n);
  release_memory(order);
  release_memory(sweep.curve);
  release_memory(sweep.events);
  for (auto& t : thresholds) {
    release_memory(t.clusters.label_of_contact);
    release_memory(t.clusters.label_of_node);
    // The spanning clusters' info stays (labels 0 .. spanning_clusters-1); the many small
    // clusters' would pile up over a run's snapshots.
    t.clusters.clusters.resize(t.clusters.spanning_clusters);
    t.clusters.clusters.shrink_to_fit();
  }
}

void check_snapshot(const Snapshot& s) {
  const std::string where = "snapshot step " + std::to_string(s.step) +
                            (s.source.empty() ? "" : " (" + s.source + ")");
  const auto& p = s.particles;
  const auto& c = s.contacts;
  const auto expect = [&](std::size_t got, std::size_t want, const char* what, const char* ref) {
    if (got != want)
      throw Error(where + ": " + what + " has " + std::to_string(got) + " entries, but " + ref +
                  " has " + std::to_string(want));
  };
  expect(p.position_m.size(), p.size(), "particles.position", "particles.id");
  expect(p.role.size(), p.size(), "particles.role", "particles.id");
  expect(c.id_j.size(), c.size(), "contacts.id_j", "contacts.id_i");
  expect(c.force_normal_n.size(), c.size(), "contacts.force_normal", "contacts.id_i");
  expect(c.force_tangential_n.size(), c.size(), "contacts.force_tangential", "contacts.id_i");
  expect(c.branch_m.size(), c.size(), "contacts.branch", "contacts.id_i");
  if (s.shear_axis < 0 || s.shear_axis > 2 || s.normal_axis < 0 || s.normal_axis > 2 ||
      s.shear_axis == s.normal_axis)
    throw Error(where + ": shear_axis " + std::to_string(s.shear_axis) + " and normal_axis " +
                std::to_string(s.normal_axis) + " must be two different axes of 0, 1, 2");
  if (p.size() >= std::size_t(std::numeric_limits<std::uint32_t>::max() - 2) ||
      c.size() >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
    throw Error(where + ": more than 4e9 particles or contacts");
}

SnapshotAnalysis analyze_snapshot(const Snapshot& s, const AnalysisOptions& options) {
  check_snapshot(s);
  SnapshotAnalysis out;
  out.step = s.step;
  out.time_s = s.time_s;
  out.shear_strain = s.shear_strain;
  out.source = s.source;
  out.shear_axis = s.shear_axis;
  out.normal_axis = s.normal_axis;
  out.box = s.box;
  out.n_particles = s.particles.size();
  out.force = options.force;
  out.graph = build_contact_graph(s, options.force);
  out.n_gouge_particles = out.graph.n_nodes;
  ForceSortedContacts sorted;  // one thread: snapshots are analysed in parallel instead
  out.sweep = sort_and_sweep(out.graph, sorted, 1, SweepOptions{options.max_spanning_events});
  release_memory(sorted.key);  // the thresholds read the order and the ends, not the keys
  out.forces = force_statistics(out.graph, sorted.order);
  out.orientation = contact_orientation(out.graph, out.forces.F_mean, s.shear_axis, s.normal_axis);
  std::vector<double> levels;  // the resolved thresholds, labelled in one pass
  for (const ThresholdSpec& spec : options.thresholds) {
    ThresholdResult t;
    t.spec = spec;
    t.F_t = spec.resolve(out.sweep.F_c, out.forces.F_max, out.forces.F_mean);
    if (t.F_t) t.clusters.F_t = *t.F_t;
    if (t.F_t && out.graph.size() > 0) levels.push_back(*t.F_t);
    out.thresholds.push_back(std::move(t));
  }
  std::vector<ClusterSet> sets = clusters_at_thresholds(out.graph, sorted, levels);
  // One adjacency, strongest first, for the walks of every threshold with a spanning cluster.
  std::uint32_t walked = 0;
  for (const ClusterSet& set : sets)
    if (set.spanning_clusters > 0) walked = std::max(walked, set.network_contacts);
  const ForceAdjacency adjacency =
      walked > 0 ? force_adjacency(out.graph, sorted, walked) : ForceAdjacency{};
  std::size_t next = 0;
  for (ThresholdResult& t : out.thresholds) {
    if (!t.F_t || out.graph.size() == 0) continue;
    t.clusters = std::move(sets[next++]);
    t.spanning_geometry = spanning_cluster_geometry(s, out.graph, adjacency, t.clusters);
    // The inside of the clusters at F_c (K+1 among them): chain length and backbone.
    if (t.spec.name == "1Fc") t.spanning_paths = spanning_cluster_paths(out.graph, sorted, t.clusters);
  }
  out.order = std::move(sorted.order);
  return out;
}

const ThresholdResult* find_threshold(const SnapshotAnalysis& a, const std::string& name) {
  for (const auto& t : a.thresholds)
    if (t.spec.name == name) return &t;
  return nullptr;
}

const SpanningPaths* kp1_spanning_paths(const SnapshotAnalysis& a) {
  const ThresholdResult* t = find_threshold(a, "1Fc");
  return t && !t->spanning_paths.empty() ? &t->spanning_paths.front() : nullptr;
}

}  // namespace gouge::analysis
