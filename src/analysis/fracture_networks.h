#pragma once
// The force network immediately before and after each grain split (docs/analysis.md, "Fracture
// events"): for every fracture event that split a fragment, the in-run series' sample
// (RUN_DIR/analysis_series.csv, `analysis.every_steps`) just before its first break and the one
// just after its last, and over all such events whether each measure rises or falls (a sign
// test, as at friction drops).
#include <string>
#include <vector>

#include "analysis/fracture_events.h"
#include "io/timeseries_table.h"

namespace gouge::analysis {

// The measures compared, when the series has them.
const std::vector<std::string>& fracture_network_metrics();

struct NetworkAroundEvent {
  std::size_t event = 0;                  // index into FractureEvents::events
  std::int64_t step_before = 0, step_after = 0;
  std::vector<double> before, after;      // one per metric (NaN where the series has none)
};

struct NetworkChangeAtSplits {
  std::string metric;
  std::size_t events = 0;             // splitting events with the metric known on both sides
  std::size_t rises = 0, falls = 0;   // equal values: neither
  double sign_test_p = NAN;           // two-sided, rises against falls
  double mean_before = NAN, mean_after = NAN;
};

struct FractureNetworks {
  std::vector<std::string> metrics;   // those of fracture_network_metrics() the series has
  std::vector<NetworkAroundEvent> events;
  std::vector<NetworkChangeAtSplits> changes;  // one per metric
};

// Events with splits > 0 only; the sample before is the last with step < first_step, the one
// after the first with step > last_step (so that every break of the event lies between them).
// An event without a sample on either side is left out.
FractureNetworks networks_around_splits(const FractureEvents& events, const TimeseriesTable& series);

// analysis/fracture_networks.csv (one row a splitting event) and
// analysis/fracture_network_change.csv (one row a metric); docs/analysis-files.md.
std::string fracture_networks_csv(const FractureNetworks& networks, const FractureEvents& events);
std::string fracture_network_change_csv(const FractureNetworks& networks);

}  // namespace gouge::analysis
