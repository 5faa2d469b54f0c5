#include "core/child_process.h"

#include <fcntl.h>
#include <sched.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/error.h"

extern char** environ;

namespace gouge {

namespace fs = std::filesystem;

std::string ChildResult::describe() const {
  if (timed_out) return fmt::format("timed out after {:.0f} s and was killed", wall_seconds);
  if (signal != 0) return fmt::format("killed by signal {} ({})", signal, ::strsignal(signal));
  return fmt::format("exit code {}", exit_code);
}

namespace {

std::string joined(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

// A file descriptor closed on every path out.
class Descriptor {
 public:
  explicit Descriptor(int fd = -1) : m_fd(fd) {}
  ~Descriptor() { reset(); }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return m_fd; }
  void reset(int fd = -1) {
    if (m_fd >= 0) ::close(m_fd);
    m_fd = fd;
  }

 private:
  int m_fd;
};

// This process's environment with the command's variables set (replacing their old values).
std::vector<std::string> child_environment(const std::vector<std::string>& settings) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string_view entry(*e);
    bool replaced = false;
    for (const auto& s : settings) {
      const auto equals = s.find('=');
      if (equals == std::string::npos) continue;
      replaced = replaced || entry.substr(0, equals + 1) == std::string_view(s).substr(0, equals + 1);
    }
    if (!replaced) env.emplace_back(entry);
  }
  env.insert(env.end(), settings.begin(), settings.end());
  return env;
}

std::vector<char*> pointers_to(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// In the child: errno to the parent through `error_fd`, then out.
[[noreturn]] void child_failed(int error_fd) {
  const int err = errno;
  [[maybe_unused]] auto ignored = ::write(error_fd, &err, sizeof err);
  ::_exit(127);
}

// In the child, after fork: async-signal-safe calls only.
[[noreturn]] void exec_child(const ChildCommand& c, const char* program, char* const* argv,
                             char* const* envp, int output_fd, int null_fd, int error_fd,
                             pid_t parent, const cpu_set_t* cpus) {
  if (cpus && ::sched_setaffinity(0, sizeof(cpu_set_t), cpus) != 0) child_failed(error_fd);
  if (c.die_with_parent) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
  }
  if (!c.working_dir.empty() && ::chdir(c.working_dir.c_str()) != 0) child_failed(error_fd);
  if (output_fd >= 0) {
    if (::dup2(output_fd, STDOUT_FILENO) < 0 || ::dup2(output_fd, STDERR_FILENO) < 0) child_failed(error_fd);
    if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
  }
  ::execve(program, argv, envp);
  child_failed(error_fd);
}

}  // namespace

std::vector<int> cpus_of_this_process() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (::sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
    if (CPU_ISSET(cpu, &set)) cpus.push_back(cpu);
  return cpus;
}

ChildProcess::ChildProcess(pid_t pid, double timeout_s)
    : m_pid(pid), m_timeout_s(timeout_s), m_start(std::chrono::steady_clock::now()) {}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : m_pid(other.m_pid), m_timeout_s(other.m_timeout_s), m_killed(other.m_killed),
      m_start(other.m_start) {
  other.m_pid = -1;
}

ChildProcess::~ChildProcess() {
  if (m_pid <= 0) return;
  // SIGTERM first (mpirun passes it on to its ranks), SIGKILL if it is still there after 10 s
  ::kill(m_pid, SIGTERM);
  int status = 0;
  for (int k = 0; k < 500 && ::waitpid(m_pid, &status, WNOHANG) == 0; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (::waitpid(m_pid, &status, WNOHANG) == 0) {
    ::kill(m_pid, SIGKILL);
    ::waitpid(m_pid, &status, 0);
  }
}

ChildProcess ChildProcess::start(const ChildCommand& command) {
  if (command.argv.empty()) throw Error("internal: empty command");
  // Everything the child needs is made before fork.
  fs::path program = command.program;
  if (program.empty()) {
    const auto found = find_executable(command.argv.front());
    if (!found) throw Error(fmt::format("cannot start `{}`: {} not found", joined(command.argv), command.argv.front()));
    program = *found;
  }
  const std::string program_text = program.string();
  std::vector<std::string> argv_strings = command.argv;
  std::vector<std::string> env_strings = child_environment(command.environment);
  const std::vector<char*> argv = pointers_to(argv_strings), envp = pointers_to(env_strings);
  Descriptor output, null_input;
  if (!command.output_file.empty()) {
    const int mode = O_WRONLY | O_CREAT | O_CLOEXEC | (command.append_output ? O_APPEND : O_TRUNC);
    output.reset(::open(command.output_file.c_str(), mode, 0644));
    if (output.get() < 0)
      throw Error(fmt::format("{}: cannot open for the output of `{}`: {}", command.output_file.string(),
                              joined(command.argv), std::strerror(errno)));
    null_input.reset(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  }
  // The child writes its errno here if it cannot exec; a successful exec closes it.
  int error_pipe[2];
  if (::pipe2(error_pipe, O_CLOEXEC) != 0)
    throw Error(fmt::format("cannot start `{}`: {}", joined(command.argv), std::strerror(errno)));
  Descriptor error_read(error_pipe[0]), error_write(error_pipe[1]);
  const pid_t parent = ::getpid();
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  for (const int cpu : command.cpus) {
    if (cpu < 0 || cpu >= CPU_SETSIZE)
      throw Error(fmt::format("cannot start `{}`: no CPU {}", joined(command.argv), cpu));
    CPU_SET(cpu, &cpus);
  }

  const pid_t pid = ::fork();
  if (pid < 0)
    throw Error(fmt::format("cannot start `{}`: fork failed: {}", joined(command.argv), std::strerror(errno)));
  if (pid == 0)
    exec_child(command, program_text.c_str(), argv.data(), envp.data(), output.get(),
               null_input.get(), error_write.get(), parent, command.cpus.empty() ? nullptr : &cpus);
  error_write.reset();
  int child_errno = 0;
  ssize_t n = 0;
  while ((n = ::read(error_read.get(), &child_errno, sizeof child_errno)) < 0 && errno == EINTR) {}
  if (n > 0) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    throw Error(fmt::format("cannot start `{}`{}: {}", joined(command.argv),
                            command.working_dir.empty() ? "" : " in " + command.working_dir.string(),
                            std::strerror(child_errno)));
  }
  return ChildProcess(pid, command.timeout_s);
}

std::optional<ChildResult> ChildProcess::poll() {
  if (m_pid <= 0) throw Error("internal: waiting for a child twice");
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  int status = 0;
  rusage usage{};
  const pid_t done = ::wait4(m_pid, &status, WNOHANG, &usage);
  if (done < 0 && errno != EINTR) throw Error(std::string("waiting for a child: ") + std::strerror(errno));
  if (done != m_pid) {
    if (m_timeout_s > 0 && !m_killed && elapsed > m_timeout_s) {
      ::kill(m_pid, SIGTERM);
      m_killed = true;
    } else if (m_killed && elapsed > m_timeout_s + 10.0) {
      ::kill(m_pid, SIGKILL);
    }
    return std::nullopt;
  }
  m_pid = -1;
  ChildResult result;
  result.timed_out = m_killed;
  result.wall_seconds = elapsed;
  result.cpu_seconds = usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec +
                       usage.ru_stime.tv_sec + 1e-6 * usage.ru_stime.tv_usec;
  result.peak_rss_bytes = static_cast<std::int64_t>(usage.ru_maxrss) * 1024;  // Linux: KiB
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

ChildResult ChildProcess::wait() {
  for (;;) {
    if (auto result = poll()) return *result;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

ChildResult run_child(const ChildCommand& command) { return ChildProcess::start(command).wait(); }

std::optional<fs::path> find_executable(const std::string& name) {
  if (name.find('/') != std::string::npos)
    return ::access(name.c_str(), X_OK) == 0 ? std::optional<fs::path>(name) : std::nullopt;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
  }
  return std::nullopt;
}

std::string tail_of_file(const fs::path& file, std::size_t max_chars) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  return s.size() <= max_chars ? s : "..." + s.substr(s.size() - max_chars);
}

}  // namespace gouge
