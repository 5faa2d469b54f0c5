#include "analysis/run_fracture_events.h"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "analysis/analysis_series.h"
#include "analysis/csv_cell.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "io/bond_breaks_hdf5.h"
#include "io/snapshot_hdf5.h"

namespace gouge::analysis {

namespace fs = std::filesystem;

namespace {

// The last snapshot of the run: the replay's reference (its intact bonds end the breaks).
std::optional<fs::path> last_snapshot(const fs::path& run_dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(run_dir / "snapshots"))
    for (const auto& entry : fs::directory_iterator(run_dir / "snapshots"))
      if (entry.is_regular_file() && entry.path().extension() == ".h5") files.push_back(entry.path());
  if (files.empty()) return std::nullopt;
  // Snapshot file names carry the step with leading zeros: the last name is the last step.
  return *std::max_element(files.begin(), files.end());
}

}  // namespace

std::optional<FractureSummary> write_fracture_events(const fs::path& run_dir,
                                                     const FractureEventOptions& options) {
  const fs::path breaks_file = run_dir / "bond_breaks.h5";
  if (!fs::exists(breaks_file)) return std::nullopt;
  const std::vector<BondBreakRecord> breaks = read_bond_breaks(breaks_file);
  std::vector<BreakSplit> splits;
  Box box;
  if (const auto reference_file = last_snapshot(run_dir)) {
    const Snapshot reference = read_snapshot_hdf5(*reference_file, SnapshotContent::analysis);
    box = reference.box;
    try {
      splits = replay_breaks(breaks, reference);
    } catch (const Error& e) {
      throw Error(breaks_file.string() + " against " + reference_file->string() + ": " + e.what());
    }
  }
  std::optional<FrictionSeries> friction;
  if (fs::exists(run_dir / "timeseries.csv")) friction = FrictionSeries::read(run_dir / "timeseries.csv");
  const FractureEvents events =
      group_fracture_events(breaks, box, splits, options, friction ? &*friction : nullptr);

  FractureSummary s;
  s.breaks = breaks.size();
  s.events = events.events.size();
  s.max_distance_m = events.max_distance_m;
  s.max_gap_steps = events.max_gap_steps;
  for (const FractureEvent& e : events.events) {
    s.splitting_events += e.splits > 0;
    s.unplaced_events += e.splits < 0;
  }
  if (friction) s.friction = events_against_friction(events, *friction);

  const fs::path dir = run_dir / "analysis";
  fs::create_directories(dir);
  write_text_atomically(dir / "fracture_events.csv", fracture_events_csv(events));
  if (fs::exists(run_dir / kAnalysisSeriesFile)) {
    s.has_series = true;
    const FractureNetworks networks =
        networks_around_splits(events, read_timeseries_csv(run_dir / kAnalysisSeriesFile));
    s.network_changes = networks.changes;
    write_text_atomically(dir / "fracture_networks.csv", fracture_networks_csv(networks, events));
    write_text_atomically(dir / "fracture_network_change.csv", fracture_network_change_csv(networks));
  }
  const EventsAgainstFriction& f = s.friction;
  write_text_atomically(
      dir / "fracture_summary.csv",
      "breaks,events,splitting_events,unplaced_events,max_gap_steps,max_distance_m,"
      "events_with_friction,events_in_friction_drops,friction_drop_share,binomial_p\n" +
          fmt::format("{},{},{},{},{},{},{},{},{},{}\n", s.breaks, s.events, s.splitting_events,
                      s.unplaced_events, s.max_gap_steps, csv_cell(s.max_distance_m), f.events,
                      f.in_drops, csv_cell(f.drop_share), csv_cell(f.binomial_p)));
  return s;
}

}  // namespace gouge::analysis
