#pragma once
// A short command (sbatch, scontrol, sacct) run to its end, its stdout and stderr read back.
#include <string>
#include <vector>

namespace gouge::campaign {

struct CommandOutput {
  bool started = false;   // false: the program is not there, or could not run (text says why)
  int exit_code = -1;     // -1 when a signal or the timeout ended it
  std::string text;       // stdout and stderr together
  bool succeeded() const { return started && exit_code == 0; }
};

// argv[0] is looked up in PATH. Killed after timeout_s (a scheduler that does not answer).
CommandOutput run_command(const std::vector<std::string>& argv, double timeout_s = 120.0);

}  // namespace gouge::campaign
