#pragma once
// Snapshots written because of an event rather than the clock (docs/run-folder.md, "Snapshots
// at events"). The shear-cell runner offers every trigger each row of timeseries.csv during
// shear, on every rank (the row's numbers are the same on all of them); a trigger that keeps the
// step gets the snapshot of that step written, and the one steps_before() steps earlier, which
// the runner holds in memory: the snapshots of the time series' steps of the last
// steps_before() steps, kept only while a trigger is configured. Another event (a grain split
// in a run of breakable grains: the row's broken-bond counts) is another class of this kind,
// made in make_snapshot_triggers.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/simulation_config.h"
#include "io/timeseries_csv.h"

namespace gouge {

class SnapshotTrigger {
 public:
  virtual ~SnapshotTrigger() = default;
  // What triggered_snapshots.csv names the event ("friction_drop").
  virtual std::string name() const = 0;
  // How far before the event the earlier snapshot is: a multiple of the time series' interval.
  virtual std::int64_t steps_before() const = 0;
  // Whether the step of `row` is one to keep. Called with every row of shear, in order; a row
  // the run wrote before a resume is not offered again (a trigger starts afresh there).
  virtual bool keep(const TimeseriesRow& row) = 0;
};

// The triggers the configuration asks for (none: an empty list, and the runner keeps nothing).
std::vector<std::unique_ptr<SnapshotTrigger>> make_snapshot_triggers(const SimulationConfig& config);

}  // namespace gouge
