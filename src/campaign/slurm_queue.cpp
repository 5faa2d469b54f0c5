#include "campaign/slurm_queue.h"

#include <fmt/format.h>

#include <sstream>

#include "campaign/command_output.h"

namespace gouge::campaign {

namespace {

std::map<std::string, std::string> key_values(const std::string& line) {
  std::map<std::string, std::string> kv;
  std::istringstream words(line);
  std::string w;
  while (words >> w) {
    const auto eq = w.find('=');
    if (eq != std::string::npos) kv.emplace(w.substr(0, eq), w.substr(eq + 1));
  }
  return kv;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, by)) parts.push_back(part);
  if (!text.empty() && text.back() == by) parts.push_back("");
  return parts;
}

bool read_int(const std::string& text, int& value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 9) return false;
  value = std::stoi(text);
  return true;
}

}  // namespace

std::vector<int> expand_array_indices(const std::string& text) {
  std::vector<int> indices;
  const std::string ranges = text.substr(0, text.find('%'));  // "%4": at most 4 at once
  for (const auto& range : split(ranges, ',')) {
    const auto colon = range.find(':');
    const std::string span = range.substr(0, colon);
    int step = 1;
    if (colon != std::string::npos && (!read_int(range.substr(colon + 1), step) || step < 1)) continue;
    const auto dash = span.find('-');
    int first = 0, last = 0;
    if (dash == std::string::npos) {
      if (read_int(span, first)) indices.push_back(first);
    } else if (read_int(span.substr(0, dash), first) && read_int(span.substr(dash + 1), last)) {
      for (int k = first; k <= last; k += step) indices.push_back(k);
    }
  }
  return indices;
}

std::map<std::string, SchedulerTask> parse_scontrol_jobs(const std::string& text) {
  std::map<std::string, SchedulerTask> tasks;
  for (const auto& line : lines_of(text)) {
    const auto kv = key_values(line);
    const auto array = kv.find("ArrayJobId"), index = kv.find("ArrayTaskId"), state = kv.find("JobState");
    if (array == kv.end() || index == kv.end() || state == kv.end()) continue;
    SchedulerTask t;
    t.state = state->second;
    if (kv.count("Reason")) t.reason = kv.at("Reason");
    if (kv.count("ExitCode")) t.exit_code = kv.at("ExitCode");
    for (int k : expand_array_indices(index->second)) tasks[fmt::format("{}_{}", array->second, k)] = t;
  }
  return tasks;
}

std::map<std::string, SchedulerTask> parse_sacct_jobs(const std::string& text) {
  std::map<std::string, SchedulerTask> tasks;
  for (const auto& line : lines_of(text)) {
    const auto cells = split(line, '|');
    if (cells.size() < 3) continue;
    const auto underscore = cells[0].find('_');
    if (underscore == std::string::npos) continue;
    SchedulerTask t;
    t.state = cells[1].substr(0, cells[1].find(' '));  // "CANCELLED by 0"
    t.exit_code = cells[2];
    if (cells.size() > 3) t.reason = cells[3];
    const std::string job = cells[0].substr(0, underscore);
    std::string index = cells[0].substr(underscore + 1);
    if (!index.empty() && index.front() == '[' && index.back() == ']') index = index.substr(1, index.size() - 2);
    for (int k : expand_array_indices(index)) tasks[fmt::format("{}_{}", job, k)] = t;
  }
  return tasks;
}

bool is_pending_state(const std::string& state) {
  return state == "PENDING" || state == "REQUEUED" || state == "REQUEUE_HOLD" ||
         state == "REQUEUE_FED" || state == "RESV_DEL_HOLD" || state == "CONFIGURING";
}

bool is_active_state(const std::string& state) {
  return is_pending_state(state) || state == "RUNNING" || state == "COMPLETING" ||
         state == "SUSPENDED" || state == "STOPPED" || state == "SIGNALING" ||
         state == "STAGE_OUT" || state == "RESIZING";
}

QueueView query_slurm(const std::vector<std::string>& array_jobs) {
  QueueView view;
  for (const auto& job : array_jobs) {
    const CommandOutput shown = run_command({"scontrol", "show", "job", "-o", job});
    if (shown.succeeded()) {
      for (auto& [id, t] : parse_scontrol_jobs(shown.text)) view.tasks[id] = t;
      continue;
    }
    if (!shown.started) {
      view.unreachable = "scontrol: " + shown.text;
      return view;
    }
    if (shown.text.find("Invalid job id") == std::string::npos) {
      view.unreachable = fmt::format("scontrol show job {}: {}", job, shown.text);
      return view;
    }
    // slurmctld has forgotten the job (MinJobAge): the accounting may still know it.
    const CommandOutput accounted =
        run_command({"sacct", "-n", "-P", "-X", "-j", job, "-o", "JobID,State,ExitCode,Reason"});
    const auto tasks = accounted.succeeded() ? parse_sacct_jobs(accounted.text)
                                             : std::map<std::string, SchedulerTask>{};
    if (tasks.empty()) view.forgotten_jobs.insert(job);
    for (const auto& [id, t] : tasks) view.tasks[id] = t;
  }
  return view;
}

}  // namespace gouge::campaign
