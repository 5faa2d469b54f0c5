#include "engine/friction_drop_trigger.h"

#include "analysis/friction_drops.h"

namespace gouge {

bool FrictionDropTrigger::keep(const TimeseriesRow& row) {
  const bool drop = analysis::is_friction_drop(m_previous_friction, row.friction, m_min_drop);
  m_previous_friction = row.friction;
  return drop;
}

}  // namespace gouge
