#include "campaign/slurm_record.h"

#include <fmt/format.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

namespace gouge::campaign {

namespace fs = std::filesystem;

std::map<std::string, std::string> SlurmRecord::latest_task_of_runs() const {
  std::map<std::string, std::string> latest;
  for (const auto& s : submissions)
    for (const auto& t : s.tasks) latest[t.run] = fmt::format("{}_{}", s.job, t.index);
  return latest;
}

fs::path slurm_record_file(const fs::path& folder) { return folder / "slurm" / "submissions.json"; }

std::optional<SlurmRecord> read_slurm_record(const fs::path& folder) {
  const fs::path file = slurm_record_file(folder);
  if (!fs::exists(file)) return std::nullopt;
  std::ifstream in(file);
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    SlurmRecord r;
    r.campaign_file = j.at("campaign_file").get<std::string>();
    for (const auto& s : j.at("submissions")) {
      SlurmSubmission sub;
      sub.job = s.at("job").get<std::string>();
      sub.submitted = s.at("submitted").get<std::string>();
      sub.script = s.at("script").get<std::string>();
      sub.follow_up_job = s.value("follow_up_job", "");
      for (const auto& t : s.at("tasks"))
        sub.tasks.push_back({t.at("index").get<int>(), t.at("run").get<std::string>(), t.value("action", "")});
      r.submissions.push_back(std::move(sub));
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: not a gouge Slurm submission record ({}); it is written by gouge "
                            "campaign --scheduler slurm", file.string(), e.what()));
  }
}

void write_slurm_record(const fs::path& folder, const SlurmRecord& r) {
  nlohmann::json subs = nlohmann::json::array();
  for (const auto& s : r.submissions) {
    nlohmann::json tasks = nlohmann::json::array();
    for (const auto& t : s.tasks) tasks.push_back({{"index", t.index}, {"run", t.run}, {"action", t.action}});
    subs.push_back({{"job", s.job}, {"submitted", s.submitted}, {"script", s.script},
                    {"follow_up_job", s.follow_up_job}, {"tasks", tasks}});
  }
  const nlohmann::json j = {{"campaign_file", r.campaign_file.string()}, {"submissions", subs}};
  write_text_atomically(slurm_record_file(folder), j.dump(1) + "\n");
}

std::optional<TaskRecord> read_task_record(const fs::path& folder, const std::string& run) {
  std::ifstream in(folder / "slurm" / "tasks" / (run + ".json"));
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    TaskRecord t;
    t.task = j.at("task").get<std::string>();
    t.host = j.value("host", "");
    t.state = j.at("state").get<std::string>();
    if (j.contains("exit_code") && j["exit_code"].is_number_integer()) t.exit_code = j["exit_code"].get<int>();
    t.time = j.value("time", "");
    return t;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace gouge::campaign
