#pragma once
// The sbatch script of a Slurm campaign submission (docs/campaign.md shows one): a job array,
// one task per run, each running its `gouge run` (under `srun --mpi=pmix` with several ranks),
// passing Slurm's time-limit warning and scancel's SIGTERM on to it (gouge run checkpoints and
// stops), and recording how the task ended in OUT/slurm/tasks/RUN.json.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "campaign/slurm_options.h"

namespace gouge::campaign {

struct ArrayTask {
  int index = 0;                        // the array index: the run's place in the campaign file
  std::string run_name;
  std::vector<std::string> run_args;    // after the program: "run", CONFIG, "-o", ...
};

struct ArrayScript {
  std::string job_name;
  std::filesystem::path program;        // the gouge binary, absolute
  std::filesystem::path folder;         // the campaign folder, absolute
  std::vector<ArrayTask> tasks;
  int threads = 1;                      // OpenMP threads of each rank
  std::optional<int> max_running;       // at most this many tasks at once (--array=...%N)
  SlurmOptions slurm;
};

std::string array_script_text(const ArrayScript& script);

// A job that runs `PROGRAM ARGS...` once the array `after_job` has ended (whatever its tasks'
// states): the next link of --chain.
std::string follow_up_script_text(const ArrayScript& script, const std::string& after_job,
                                  const std::vector<std::string>& campaign_args);

// "0-2,5,7-8" from sorted indices (sbatch --array).
std::string array_indices_text(const std::vector<int>& indices);

// A word the shell reads back as `text` exactly: as it is when it holds only safe characters,
// else '...' with every ' escaped.
std::string shell_quoted(const std::string& text);

}  // namespace gouge::campaign
