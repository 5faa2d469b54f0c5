#include "campaign/process_pool.h"

#include <fmt/format.h>

#include <csignal>

namespace gouge::campaign {

namespace fs = std::filesystem;

ProcessPool::ProcessPool(fs::path program) : m_program(std::move(program)) {
  // The binary itself, resolved now: a rebuild during a long campaign does not change the
  // program its later runs use (exec of /proc/self/exe works even if the file was replaced).
  if (m_program.empty()) m_program = "/proc/self/exe";
}

ProcessPool::~ProcessPool() {
  if (m_children.empty()) return;
  signal_all(SIGTERM);
  for (auto& [pid, child] : m_children) {
    try {
      child.process.wait();  // they checkpoint and exit
    } catch (const std::exception&) {
      // already gone: nothing to wait for
    }
  }
}

pid_t ProcessPool::start(const ChildSpec& spec) {
  ChildCommand command;
  command.program = m_program;
  command.argv = {"gouge"};
  command.argv.insert(command.argv.end(), spec.args.begin(), spec.args.end());
  command.output_file = spec.log;
  command.append_output = true;
  command.environment = {fmt::format("OMP_NUM_THREADS={}", spec.threads)};
  // Dies with the campaign (SIGTERM lets gouge run checkpoint before it exits).
  command.die_with_parent = true;
  ChildProcess process = ChildProcess::start(command);
  const pid_t pid = process.pid();
  m_children.emplace(pid, Child{spec.name, std::move(process)});
  return pid;
}

std::optional<ChildExit> ProcessPool::reap() {
  for (auto it = m_children.begin(); it != m_children.end(); ++it) {
    const std::optional<ChildResult> result = it->second.process.poll();
    if (!result) continue;
    ChildExit e;
    e.name = it->second.name;
    e.wall_seconds = result->wall_seconds;
    e.signalled = result->signal != 0;
    e.code = e.signalled ? result->signal : result->exit_code;
    m_children.erase(it);
    return e;
  }
  return std::nullopt;
}

void ProcessPool::signal_all(int signal) {
  for (const auto& [pid, child] : m_children) ::kill(pid, signal);
}

std::vector<std::string> ProcessPool::running_names() const {
  std::vector<std::string> names;
  for (const auto& [pid, child] : m_children) names.push_back(child.name);
  return names;
}

}  // namespace gouge::campaign
