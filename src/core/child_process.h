#pragma once
// The one way gouge starts another program: `gouge bench` (the peer DEM codes, gouge
// workers) and `gouge campaign` (its `gouge run` children). A child is started by fork + exec
// with only async-signal-safe calls in between, so a parent with threads can start it safely;
// it is measured from outside: wall time, CPU time and peak memory of the process and
// everything it waited for.
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gouge {

struct ChildCommand {
  std::vector<std::string> argv;         // argv[0] is looked up in PATH when it has no '/'
  std::filesystem::path program;         // when set: the file run (argv[0] then only names it)
  std::filesystem::path working_dir;     // empty: this process's
  std::filesystem::path output_file;     // stdout and stderr go here, stdin is /dev/null;
                                         // empty: this terminal
  bool append_output = false;            // append to output_file rather than truncate it
  std::vector<std::string> environment;  // "NAME=value": set in the child, replacing NAME
  bool die_with_parent = false;          // the child gets SIGTERM when this process dies
  double timeout_s = 0.0;                // killed after this long; 0: no limit
  std::vector<int> cpus;                 // the CPUs it (and all it starts) may run on; empty: ours
};

// The CPUs this process may run on (sched_getaffinity), in increasing order.
std::vector<int> cpus_of_this_process();

struct ChildResult {
  int exit_code = -1;     // -1 when killed by a signal
  int signal = 0;         // the signal that ended it, or 0
  bool timed_out = false;
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;          // user + system, its waited-for children included
  std::int64_t peak_rss_bytes = 0;   // largest resident set of it or any waited-for child
  bool succeeded() const { return exit_code == 0 && !timed_out; }
  std::string describe() const;      // "exit code 2", "killed by signal 9", "timed out after 600 s"
};

// A started child; wait() or a poll() that returns its result reaps it. Destroying an
// unreaped child sends it SIGTERM, then SIGKILL if it is still there 10 s later.
class ChildProcess {
 public:
  // Throws gouge::Error when the program cannot be found or run, or the output file opened.
  static ChildProcess start(const ChildCommand& command);
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ~ChildProcess();
  // Blocks until the child ends (killing it past its timeout).
  ChildResult wait();
  // Its result when it has ended, without blocking (and the timeout enforced).
  std::optional<ChildResult> poll();
  pid_t pid() const { return m_pid; }

 private:
  ChildProcess(pid_t pid, double timeout_s);
  pid_t m_pid = -1;
  double m_timeout_s = 0.0;
  bool m_killed = false;
  std::chrono::steady_clock::time_point m_start;
};

ChildResult run_child(const ChildCommand& command);

// The full path of `name` in PATH, if it is there and executable.
std::optional<std::filesystem::path> find_executable(const std::string& name);

// The last `max_chars` characters of a text file ("" if unreadable): for error messages.
std::string tail_of_file(const std::filesystem::path& file, std::size_t max_chars = 1500);

}  // namespace gouge
