#include "engine/snapshot_trigger.h"

#include "engine/friction_drop_trigger.h"

namespace gouge {

std::vector<std::unique_ptr<SnapshotTrigger>> make_snapshot_triggers(const SimulationConfig& config) {
  std::vector<std::unique_ptr<SnapshotTrigger>> triggers;
  if (config.output.snapshot_on_friction_drop > 0)
    triggers.push_back(std::make_unique<FrictionDropTrigger>(config.output.snapshot_on_friction_drop,
                                                             config.output.snapshot_before_drop_steps));
  return triggers;
}

}  // namespace gouge
