#pragma once
// Everything the analysis computes for one snapshot, wherever the snapshot came from (a gouge
// HDF5 file, a foreign dump, the engine's memory).
#include <optional>
#include <string>
#include <vector>

#include "analysis/cluster_geometry.h"
#include "analysis/cluster_set.h"
#include "analysis/contact_graph.h"
#include "analysis/contact_orientation.h"
#include "analysis/force_statistics.h"
#include "analysis/percolation_sweep.h"
#include "analysis/spanning_paths.h"
#include "analysis/threshold_spec.h"
#include "core/snapshot.h"

namespace gouge::analysis {

struct AnalysisOptions {
  // Named thresholds, 1Fc first (with_F_c_first): clusters, labels and geometry at each.
  std::vector<ThresholdSpec> thresholds = with_F_c_first(default_thresholds());
  std::size_t max_spanning_events = 10000;
  ForceMeasure force = ForceMeasure::total;  // what F is (--force)
};

struct ThresholdResult {
  ThresholdSpec spec;
  std::optional<double> F_t;                      // nothing: relative to an F_c that does not exist
  ClusterSet clusters;                            // empty without F_t
  std::vector<ClusterGeometry> spanning_geometry; // one per spanning label
  // Chain length and backbone of each spanning label: at the threshold 1Fc only (the cluster
  // of K+1 is label 0 there); empty at the others.
  std::vector<SpanningPaths> spanning_paths;
};

struct SnapshotAnalysis {
  std::int64_t step = 0;
  double time_s = 0.0, shear_strain = 0.0;
  std::string source;
  ForceMeasure force = ForceMeasure::total;  // what F is in every number below
  int shear_axis = 0, normal_axis = 2;
  Box box;
  std::size_t n_particles = 0, n_gouge_particles = 0;

  ContactGraph graph;                // per-contact arrays cleared by release_per_contact_data
  std::vector<std::uint32_t> order;  // graph contacts, strongest first
  ForceStatistics forces;
  PercolationSweep sweep;
  ContactOrientation orientation;
  std::vector<ThresholdResult> thresholds;

  // Frees what grows with the number of contacts (graph, order, labels, the info of the
  // clusters that do not span, the sweep's curve and events), keeping every per-snapshot
  // number (counts, F_c, K+1, thresholds, the spanning clusters and their geometry).
  void release_per_contact_data();
};

// Throws gouge::Error when the snapshot is inconsistent (array lengths, axes, unknown ids).
SnapshotAnalysis analyze_snapshot(const Snapshot& snapshot, const AnalysisOptions& options = {});

// The result at the named threshold ("1Fc", "0.9Fc", ...), or null when the analysis has none.
const ThresholdResult* find_threshold(const SnapshotAnalysis& analysis, const std::string& name);

// Chain length and backbone of the cluster of K+1 (threshold 1Fc, label 0), or null when the
// snapshot never percolates.
const SpanningPaths* kp1_spanning_paths(const SnapshotAnalysis& analysis);

// The checks analyze_snapshot makes before it starts; throws gouge::Error.
void check_snapshot(const Snapshot& snapshot);

}  // namespace gouge::analysis
