#pragma once
// The analysis of a whole run: every snapshot (in parallel, output in step order), joined with
// the friction of timeseries.csv, the Table-2 summary and the correlations with friction.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/correlation.h"
#include "analysis/fragment_analysis.h"
#include "analysis/friction_drops.h"
#include "analysis/run_fracture_events.h"
#include "analysis/network_level.h"
#include "analysis/snapshot_analysis.h"
#include "analysis/friction_series.h"
#include "io/snapshot_hdf5.h"

namespace gouge::analysis {

// Where a snapshot comes from: a gouge HDF5 file, a foreign dump, memory. `load` is called
// from worker threads, one snapshot at a time per thread.
struct SnapshotSource {
  std::string name;  // shown in messages and in the "file" column (relative to the run)
  std::function<Snapshot()> load;
};

SnapshotSource hdf5_snapshot_source(const std::filesystem::path& path, const std::string& name,
                                    SnapshotContent content = SnapshotContent::analysis);

struct RunOptions {
  AnalysisOptions analysis;
  int threads = 0;                    // 0: OpenMP's default
  std::vector<int> lags{-3, -2, -1, 0, 1, 2, 3};
  double min_strain = 0.0;            // summary and correlations: only snapshots at >= this strain
  int network_every = 1;              // write a network file for every k-th snapshot (0: none)
  std::size_t network_max_contacts = 200000;
  // Breakable grains: what the fragments of a snapshot with bonds are measured with (analyze_run
  // fills `breaks` from RUN_DIR/bond_breaks.h5).
  FragmentOptions fragments;
  // Force networks of breakable grains (--network-level): the levels measured besides the
  // contacts of analysis.*, each a row of analysis/network_levels.csv (none: no such file).
  std::vector<NetworkLevel> network_levels;
  // Breakable grains: how analyze_run groups the run's breaks into fracture events.
  FractureEventOptions fracture_events;
  // Called from one thread; total is 0 while it is not known (StreamedRunAnalysis).
  std::function<void(std::size_t done, std::size_t total)> progress;
};

// One snapshot's numbers, light (no per-contact data), in run order.
struct SnapshotRecord {
  std::string file;
  SnapshotAnalysis analysis;            // after release_per_contact_data
  std::optional<FrictionSample> timeseries;
  std::optional<FragmentSummary> fragments;  // snapshots of breakable grains only
  std::vector<NetworkLevelAnalysis> levels;  // RunOptions::network_levels, in order (released)
  bool selected = true;                 // in the summary and the correlations
};

struct Table2Row {
  std::string run;
  std::size_t snapshots = 0, non_percolating = 0;
  double step_increment = NAN;
  double F_mean = NAN, F_max = NAN, F_max_max = NAN;
  double Fc_abs_mean = NAN, Fc_abs_std = NAN, Fc_rel_mean = NAN, Fc_rel_std = NAN;
  double Kp1_mean = NAN, Kp1_std = NAN, friction_mean = NAN, friction_std = NAN;
  // Inside the cluster of K+1 (analysis/spanning_paths), over the same snapshots as K+1.
  double chain_length_mean = NAN, chain_length_std = NAN, backbone_mean = NAN, backbone_std = NAN,
         dangling_mean = NAN, dangling_std = NAN;
};

struct CorrelationRow {
  std::string metric, versus, method;
  int lag = 0;
  Correlation value;
};

struct RunAnalysis {
  std::vector<SnapshotRecord> snapshots;
  std::vector<std::string> json_lines;  // snapshots.jsonl, one per snapshot
  Table2Row table2;
  std::vector<CorrelationRow> correlations;
  std::vector<FrictionDropResponse> friction_drops;  // F_c, F_c_rel, K_plus_1
  std::optional<FractureSummary> fracture_events;    // analyze_run of a run with bond breaks
};

// Analyses the sources (sorted by step in the result). With network_dir, writes
// network/snapshot_<step>.json files there as it goes.
RunAnalysis analyze_snapshots(const std::vector<SnapshotSource>& sources,
                              const std::optional<FrictionSeries>& timeseries,
                              const RunOptions& options, const std::string& run_name,
                              const std::optional<std::filesystem::path>& network_dir);

// The two halves of analyze_snapshots, for callers that get their snapshots another way (a
// stream of foreign dumps: StreamedRunAnalysis). analyze_run_snapshot: one snapshot's record
// and snapshots.jsonl line, writing its network file into network_dir when given (and, for
// breakable grains, its fragment table into the fragments/ folder beside it).
// summarize_run: the run, in step order, with Table 2 and the correlations.
struct AnalysedSnapshot {
  SnapshotRecord record;
  std::string json_line;
};
AnalysedSnapshot analyze_run_snapshot(const Snapshot& snapshot, const std::string& name,
                                      const std::optional<FrictionSeries>& timeseries,
                                      const RunOptions& options,
                                      const std::optional<std::filesystem::path>& network_dir);
// Whether the index-th snapshot of a run (step order) gets a network file (--network-every).
bool writes_network_file(const RunOptions& options, std::size_t index);
RunAnalysis summarize_run(std::vector<AnalysedSnapshot> snapshots, const RunOptions& options,
                          const std::string& run_name);

// RUN_DIR/snapshots/*.h5 (+ timeseries.csv) -> RUN_DIR/analysis/ (docs/analysis-files.md).
RunAnalysis analyze_run(const std::filesystem::path& run_dir, const RunOptions& options);

// Writes per_snapshot.csv, snapshots.jsonl, summary_table2.{csv,md}, correlations.csv,
// friction_drops.csv, and fragments.csv when a snapshot had bonds.
void write_run_files(const std::filesystem::path& analysis_dir, const RunAnalysis& run,
                     const RunOptions& options);

// The file name of a snapshot's network file, and of its fragment table.
std::string network_file_name(std::int64_t step);
std::string fragment_table_file_name(std::int64_t step);

}  // namespace gouge::analysis
