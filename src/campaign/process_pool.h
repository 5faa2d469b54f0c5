#pragma once
// Child processes of the campaign: each a `gouge run` of the same binary (/proc/self/exe),
// its output appended to a log file, OMP_NUM_THREADS set, and SIGTERM sent to it if the
// campaign itself dies (so that no orphan keeps writing a run folder). Started and reaped by
// core/child_process, as every child of gouge is.
#include <sys/types.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/child_process.h"

namespace gouge::campaign {

struct ChildSpec {
  std::string name;
  std::vector<std::string> args;  // after the program name, e.g. {"run", "cfg.toml", "-o", ...}
  std::filesystem::path log;      // stdout and stderr are appended here
  int threads = 1;                // OMP_NUM_THREADS of the child
};

struct ChildExit {
  std::string name;
  bool signalled = false;
  int code = 0;                   // exit status, or the signal number when signalled
  double wall_seconds = 0.0;
};

class ProcessPool {
 public:
  // `program`: the executable to run (default: this process's own binary).
  explicit ProcessPool(std::filesystem::path program = {});
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;
  ~ProcessPool();  // sends SIGTERM to the children still running and waits for them

  // Starts a child; throws gouge::Error when it cannot (log not writable, exec failed).
  pid_t start(const ChildSpec& spec);
  // Reaps one child that has ended, if any, without blocking.
  std::optional<ChildExit> reap();
  void signal_all(int signal);
  std::size_t running() const { return m_children.size(); }
  std::vector<std::string> running_names() const;

 private:
  struct Child {
    std::string name;
    ChildProcess process;
  };
  std::filesystem::path m_program;
  std::map<pid_t, Child> m_children;
};

}  // namespace gouge::campaign
