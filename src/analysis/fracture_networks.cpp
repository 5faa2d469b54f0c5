#include "analysis/fracture_networks.h"

#include <algorithm>

#include <fmt/format.h>

#include "analysis/csv_cell.h"
#include "analysis/friction_drops.h"

namespace gouge::analysis {

const std::vector<std::string>& fracture_network_metrics() {
  static const std::vector<std::string> names = {
      "F_mean", "F_max", "F_c", "F_c_rel", "F_c_over_F_mean", "K_plus_1", "spanning_clusters_at_F_c",
      "chain_length", "backbone"};
  return names;
}

FractureNetworks networks_around_splits(const FractureEvents& events, const TimeseriesTable& series) {
  FractureNetworks out;
  for (const auto& m : fracture_network_metrics())
    if (series.has(m)) out.metrics.push_back(m);
  const std::vector<double>& steps = series.column("step");
  for (std::size_t k = 0; k < events.events.size(); ++k) {
    const FractureEvent& e = events.events[k];
    if (e.splits <= 0) continue;
    // The series' steps ascend (one row a sample, as the run appends them).
    const auto before = std::lower_bound(steps.begin(), steps.end(), double(e.first_step));
    const auto after = std::upper_bound(steps.begin(), steps.end(), double(e.last_step));
    if (before == steps.begin() || after == steps.end()) continue;
    const std::size_t b = std::size_t(before - steps.begin()) - 1, a = std::size_t(after - steps.begin());
    NetworkAroundEvent n;
    n.event = k;
    n.step_before = std::int64_t(steps[b]);
    n.step_after = std::int64_t(steps[a]);
    for (const auto& m : out.metrics) {
      n.before.push_back(series.column(m)[b]);
      n.after.push_back(series.column(m)[a]);
    }
    out.events.push_back(std::move(n));
  }
  for (std::size_t j = 0; j < out.metrics.size(); ++j) {
    NetworkChangeAtSplits c;
    c.metric = out.metrics[j];
    double sum_before = 0, sum_after = 0;
    for (const auto& n : out.events) {
      if (!std::isfinite(n.before[j]) || !std::isfinite(n.after[j])) continue;
      ++c.events;
      c.rises += n.after[j] > n.before[j];
      c.falls += n.after[j] < n.before[j];
      sum_before += n.before[j];
      sum_after += n.after[j];
    }
    if (c.events > 0) {
      c.mean_before = sum_before / double(c.events);
      c.mean_after = sum_after / double(c.events);
      c.sign_test_p = sign_test_two_sided_p(c.rises, c.rises + c.falls);
    }
    out.changes.push_back(c);
  }
  return out;
}

std::string fracture_networks_csv(const FractureNetworks& networks, const FractureEvents& events) {
  std::string csv = "event,first_step,last_step,stage,splits,breaks,step_before,step_after";
  for (const auto& m : networks.metrics) csv += fmt::format(",{0}_before,{0}_after", m);
  csv += "\n";
  for (const auto& n : networks.events) {
    const FractureEvent& e = events.events[n.event];
    csv += fmt::format("{},{},{},{},{},{},{},{}", n.event, e.first_step, e.last_step, e.stage, e.splits,
                       e.breaks, n.step_before, n.step_after);
    for (std::size_t j = 0; j < networks.metrics.size(); ++j)
      csv += fmt::format(",{},{}", csv_cell(n.before[j]), csv_cell(n.after[j]));
    csv += "\n";
  }
  return csv;
}

std::string fracture_network_change_csv(const FractureNetworks& networks) {
  std::string csv = "metric,splitting_events,rises,falls,sign_test_p,mean_before,mean_after\n";
  for (const auto& c : networks.changes)
    csv += fmt::format("{},{},{},{},{},{},{}\n", c.metric, c.events, c.rises, c.falls,
                       csv_cell(c.sign_test_p), csv_cell(c.mean_before), csv_cell(c.mean_after));
  return csv;
}

}  // namespace gouge::analysis
