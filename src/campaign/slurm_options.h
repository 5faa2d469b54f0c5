#pragma once
// What `gouge campaign --scheduler slurm` asks of Slurm for every run's array task
// (docs/campaign.md): where, how long, with how many MPI ranks and threads.
#include <optional>
#include <string>
#include <vector>

namespace gouge::campaign {

struct SlurmOptions {
  std::string partition;                  // sbatch --partition ("" = the cluster's default)
  std::string time_limit;                 // sbatch --time, as Slurm writes it ("" = the partition's)
  std::string account;                    // sbatch --account ("" = the user's default)
  int ranks = 1;                          // MPI ranks of each run (> 1: launched by srun)
  std::vector<std::string> sbatch_args;   // more #SBATCH lines, each as given
  int signal_before_limit_s = 300;        // SIGUSR1 this long before the time limit: checkpoint
  int chain = 0;                          // follow-up jobs that resubmit what is unfinished
};

// Seconds of a Slurm time limit ("MM", "MM:SS", "HH:MM:SS", "D-HH", "D-HH:MM", "D-HH:MM:SS");
// nothing when the text is none of these.
std::optional<long> slurm_time_limit_seconds(const std::string& text);

// Throws gouge::Error naming the option when a value is out of range or malformed.
void check_slurm_options(const SlurmOptions& options);

}  // namespace gouge::campaign
