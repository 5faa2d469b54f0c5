#pragma once
// output.snapshot_on_friction_drop: keeps the step at which the friction has fallen by at least
// the given amount since the previous row of timeseries.csv, by the rule the offline analysis
// counts drops with (analysis/friction_drops: is_friction_drop), so that the two cannot disagree.
#include <cmath>

#include "engine/snapshot_trigger.h"

namespace gouge {

class FrictionDropTrigger final : public SnapshotTrigger {
 public:
  FrictionDropTrigger(double min_drop, std::int64_t steps_before)
      : m_min_drop(min_drop), m_steps_before(steps_before) {}
  std::string name() const override { return "friction_drop"; }
  std::int64_t steps_before() const override { return m_steps_before; }
  bool keep(const TimeseriesRow& row) override;

 private:
  double m_min_drop;
  std::int64_t m_steps_before;
  double m_previous_friction = NAN;  // of the row before (none yet: no drop)
};

}  // namespace gouge
