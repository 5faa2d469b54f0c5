#pragma once
// The fracture events of a run folder (docs/analysis-files.md, "fracture_events.csv"):
// RUN_DIR/bond_breaks.h5, replayed from the last snapshot's intact bonds and set against
// timeseries.csv, -> RUN_DIR/analysis/fracture_events.csv and fracture_summary.csv; with the
// in-run series (analysis_series.csv) also the network around each split,
// fracture_networks.csv and fracture_network_change.csv.
#include <filesystem>
#include <optional>

#include "analysis/fracture_events.h"
#include "analysis/fracture_networks.h"

namespace gouge::analysis {

struct FractureSummary {
  std::size_t breaks = 0, events = 0;
  std::size_t splitting_events = 0;  // events with at least one split
  std::size_t unplaced_events = 0;   // with a break after the last snapshot: splits unknown
  double max_distance_m = 0.0;
  std::int64_t max_gap_steps = 0;
  EventsAgainstFriction friction;
  bool has_series = false;                      // RUN_DIR/analysis_series.csv was there
  std::vector<NetworkChangeAtSplits> network_changes;  // with the series
};

// Nothing (and no file) for a run without bond_breaks.h5. Throws gouge::Error naming the file
// for an unreadable one.
std::optional<FractureSummary> write_fracture_events(const std::filesystem::path& run_dir,
                                                     const FractureEventOptions& options);

}  // namespace gouge::analysis
