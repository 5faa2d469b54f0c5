#pragma once
// What a Slurm campaign folder remembers (docs/campaign.md): OUT/slurm/submissions.json, every
// sbatch submission with its job id and which run each array task is; and OUT/slurm/tasks/
// RUN.json, written by the task itself as it starts and ends (state, exit status, host), which
// outlives Slurm's memory of the task.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gouge::campaign {

struct SubmittedTask {
  int index = 0;         // the array index
  std::string run;       // the run's name
  std::string action;    // what the task does: "started", "resumed (from strain 0.120)", ...
};

struct SlurmSubmission {
  std::string job;            // the array job id sbatch gave
  std::string submitted;      // UTC, ISO 8601
  std::string script;         // relative to the campaign folder
  std::string follow_up_job;  // --chain: the job that runs the campaign command again ("" none)
  std::vector<SubmittedTask> tasks;
};

struct SlurmRecord {
  std::filesystem::path campaign_file;  // absolute: what `gouge campaign --status OUT` reads
  std::vector<SlurmSubmission> submissions;
  // The latest task of each run ("JOB_INDEX"), by run name.
  std::map<std::string, std::string> latest_task_of_runs() const;
};

std::filesystem::path slurm_record_file(const std::filesystem::path& folder);

// Nothing when the folder has no record. Throws gouge::Error naming the file when it is not
// what write_slurm_record writes.
std::optional<SlurmRecord> read_slurm_record(const std::filesystem::path& folder);
void write_slurm_record(const std::filesystem::path& folder, const SlurmRecord& record);

struct TaskRecord {
  std::string task;              // "JOB_INDEX"
  std::string host;
  std::string state;             // "running", "ended", "terminated", "stopped before the time limit"
  std::optional<int> exit_code;  // of gouge run (of srun with several ranks); none while running
  std::string time;              // UTC of the last change
};

// OUT/slurm/tasks/RUN.json, as the array script writes it; nothing when absent or unreadable
// (a task killed while writing it).
std::optional<TaskRecord> read_task_record(const std::filesystem::path& folder, const std::string& run);

}  // namespace gouge::campaign
