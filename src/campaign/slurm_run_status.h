#pragma once
// Where one run of a Slurm campaign stands, from what its folder, Slurm and the task's own
// record say: not submitted, pending, running, stopped (resumable, e.g. at the time limit),
// done or failed, with Slurm's state, reason and exit code and where the logs are. A pure
// function of that evidence, so every combination is tested by hand.
#include <filesystem>
#include <optional>
#include <string>

#include "campaign/run_folder_state.h"
#include "campaign/slurm_queue.h"
#include "campaign/slurm_record.h"

namespace gouge::campaign {

struct RunEvidence {
  RunFolderState folder;
  std::string task;                        // its latest array task "JOB_INDEX" ("" never submitted)
  std::optional<SchedulerTask> scheduler;  // what Slurm says about that task
  bool forgotten = false;                  // Slurm no longer knows the task's job
  std::string unreachable;                 // why Slurm could not be asked ("" it could)
  std::optional<TaskRecord> record;        // the task's own record, when it is of that task
  std::filesystem::path log, slurm_output; // the run's log, the task's Slurm output
  std::string position;                    // where the run is ("strain 0.43"), for a running one
  std::string log_error;                   // the log's last "gouge run: error:" message
};

struct SlurmRunStatus {
  std::string status;     // "not submitted", "pending", "running", "stopped", "done", "failed", "unknown"
  std::string scheduler;  // "12_3 RUNNING", "12_3 FAILED (NonZeroExitCode) exit 1:0", ...
  std::string detail;     // why it failed, where it stands, what the next submission does
  bool active = false;    // pending or running in Slurm: not to be submitted again
};

SlurmRunStatus slurm_run_status(const RunEvidence& evidence);

}  // namespace gouge::campaign
