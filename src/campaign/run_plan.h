#pragma once
// What one invocation of `gouge campaign` does with one run, decided from its folder
// (docs/campaign.md): start it, resume it from its checkpoint, or leave it (finished, failed,
// started with another configuration); and the `gouge run` arguments that do it. Shared by the
// local mode (child processes) and the Slurm mode (one array task per run).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "campaign/campaign_file.h"

namespace gouge::campaign {

struct Planned {
  const CampaignRun* run = nullptr;
  std::filesystem::path dir;
  enum class Do { start, resume, nothing } what = Do::nothing;
  std::string action;   // what this invocation did / does
  std::string message;  // why not, when it does nothing
  double wall_seconds = 0.0;
};

// Removes the folder of a run killed before its first checkpoint (and of a failed run, with
// retry_failed), so that the run starts again. Errors about this run land in the plan.
Planned plan_run(const CampaignRun& run, const std::filesystem::path& dir, bool retry_failed);

// The arguments after the program name: `run CONFIG -o DIR --set ... --threads N` or
// `run --resume DIR --threads N`, plus --stop-after-steps when stop_after_steps >= 0.
std::vector<std::string> run_arguments(const Planned& p, int threads, std::int64_t stop_after_steps);

}  // namespace gouge::campaign
