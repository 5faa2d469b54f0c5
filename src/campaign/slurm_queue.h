#pragma once
// What Slurm says about the array tasks of a campaign: `scontrol show job` while slurmctld
// still holds them (MinJobAge after their end), else `sacct` where the cluster keeps
// accounting. The parsers take the commands' text, so that they are tested on hand-written
// output.
#include <map>
#include <set>
#include <string>
#include <vector>

namespace gouge::campaign {

struct SchedulerTask {
  std::string state;      // Slurm's job state: PENDING, RUNNING, COMPLETED, FAILED, CANCELLED, ...
  std::string reason;     // why pending or ended: Resources, NonZeroExitCode, ... ("None": none)
  std::string exit_code;  // "EXIT:SIGNAL": "0:0", "1:0", "0:15" ("" unknown)
};

// Tasks by "ARRAYJOB_INDEX" from `scontrol show job -o` (one job a line, key=value words). A
// line of still pending tasks (ArrayTaskId=2-3,5%2) gives one entry per index.
std::map<std::string, SchedulerTask> parse_scontrol_jobs(const std::string& text);

// Tasks by "ARRAYJOB_INDEX" from `sacct -n -P -X -o JobID,State,ExitCode,Reason`
// ("12_[4-5]" for pending ones; "CANCELLED by 0" is CANCELLED).
std::map<std::string, SchedulerTask> parse_sacct_jobs(const std::string& text);

// The indices of "2-3,5", "0-6:2%4", "7".
std::vector<int> expand_array_indices(const std::string& text);

// Pending, running or about to be either: a task whose run must not be submitted again.
bool is_active_state(const std::string& state);
bool is_pending_state(const std::string& state);

struct QueueView {
  std::map<std::string, SchedulerTask> tasks;  // by "ARRAYJOB_INDEX"
  std::set<std::string> forgotten_jobs;        // array jobs that neither command knows (any more)
  std::string unreachable;                     // why Slurm could not be asked ("" when it was)
};

// Asks scontrol about each array job, and sacct about those scontrol no longer knows.
QueueView query_slurm(const std::vector<std::string>& array_jobs);

}  // namespace gouge::campaign
