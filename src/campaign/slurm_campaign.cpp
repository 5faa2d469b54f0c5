#include "campaign/slurm_campaign.h"

#include <fmt/format.h>

#include <cctype>
#include <ctime>
#include <ostream>
#include <set>

#include "campaign/campaign_results.h"
#include "campaign/command_output.h"
#include "campaign/paper_tables.h"
#include "campaign/run_log.h"
#include "campaign/run_plan.h"
#include "campaign/run_position.h"
#include "campaign/slurm_queue.h"
#include "campaign/slurm_record.h"
#include "campaign/slurm_script.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/folder_lock.h"

namespace gouge::campaign {

namespace fs = std::filesystem;

namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm t{};
  ::gmtime_r(&now, &t);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &t);
  return text;
}

std::map<std::string, SlurmRunStatus> statuses_from(const CampaignSpec& spec, const fs::path& folder,
                                                    const SlurmRecord& record) {
  const auto latest = record.latest_task_of_runs();
  std::set<std::string> jobs;
  for (const auto& [run, task] : latest) jobs.insert(task.substr(0, task.find('_')));
  const QueueView queue = jobs.empty() ? QueueView{} : query_slurm({jobs.begin(), jobs.end()});
  std::map<std::string, SlurmRunStatus> statuses;
  for (const auto& r : spec.runs) {
    RunEvidence e;
    const fs::path dir = folder / "runs" / r.name;
    e.folder = inspect_run_folder(dir);
    e.log = folder / "logs" / (r.name + ".log");
    if (const auto t = latest.find(r.name); t != latest.end()) {
      e.task = t->second;
      e.slurm_output = folder / "slurm" / fmt::format("task_{}.out", e.task);
      if (const auto q = queue.tasks.find(e.task); q != queue.tasks.end()) e.scheduler = q->second;
      e.forgotten = queue.forgotten_jobs.count(e.task.substr(0, e.task.find('_'))) > 0;
      e.unreachable = queue.unreachable;
      if (auto rec = read_task_record(folder, r.name); rec && rec->task == e.task) e.record = rec;
      if (e.scheduler && e.scheduler->state == "RUNNING") e.position = run_position(dir);
      if (e.folder.kind != RunFolderKind::finished) e.log_error = last_error_line(e.log);
    }
    statuses[r.name] = slurm_run_status(e);
  }
  return statuses;
}

// The command line a --chain follow-up runs: this one, one link shorter.
std::vector<std::string> chain_arguments(const CampaignSpec& spec, const fs::path& folder,
                                         const CampaignOptions& o, const SlurmOptions& s, int threads) {
  std::vector<std::string> a{"campaign", fs::absolute(spec.file).string(), "-o", folder.string(),
                             "--scheduler", "slurm", "--threads", std::to_string(threads),
                             "--ranks", std::to_string(s.ranks), "--signal-before-limit",
                             std::to_string(s.signal_before_limit_s), "--chain", std::to_string(s.chain - 1)};
  const auto add = [&](const char* option, const std::string& value) {
    if (value.empty()) return;
    a.push_back(option);
    a.push_back(value);
  };
  add("--partition", s.partition);
  add("--time", s.time_limit);
  add("--account", s.account);
  for (const auto& extra : s.sbatch_args) a.push_back("--sbatch-arg=" + extra);
  if (o.jobs) add("--jobs", std::to_string(*o.jobs));
  for (const auto& only : o.only) add("--only", only);
  if (o.stop_after_steps >= 0) add("--stop-after-steps", std::to_string(o.stop_after_steps));
  if (!o.analyse) a.push_back("--no-analysis");
  return a;
}

// sbatch --parsable SCRIPT: the job id ("12", or "12;cluster" on a federation).
std::string submit(const fs::path& script) {
  const CommandOutput r = run_command({"sbatch", "--parsable", script.string()});
  if (!r.succeeded()) {
    std::string said = r.text;  // one line, as every gouge error
    while (!said.empty() && said.back() == '\n') said.pop_back();
    for (std::size_t k = said.find('\n'); k != std::string::npos; k = said.find('\n', k)) said.replace(k, 1, "; ");
    throw Error(fmt::format("sbatch {} failed{}: {}", script.string(),
                            r.started ? fmt::format(" (exit status {})", r.exit_code) : "", said));
  }
  std::string id = r.text.substr(0, r.text.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw Error(fmt::format("sbatch {}: expected a job id, got: {}", script.string(), r.text));
  return id;
}

fs::path program_path(const CampaignOptions& o) {
  return o.program.empty() ? fs::read_symlink("/proc/self/exe") : fs::absolute(o.program);
}

}  // namespace

std::map<std::string, SlurmRunStatus> slurm_run_statuses(const CampaignSpec& spec, const fs::path& folder) {
  const auto record = read_slurm_record(folder);
  if (!record) return {};
  return statuses_from(spec, folder, *record);
}

int submit_slurm_campaign(const CampaignSpec& spec, const CampaignOptions& options,
                          const SlurmOptions& slurm, std::ostream& out) {
  check_slurm_options(slurm);
  const fs::path folder = fs::absolute(options.output.value_or(spec.output)).lexically_normal();
  const int threads = options.threads_per_job.value_or(spec.threads_per_job);
  if (threads < 1 || (options.jobs && *options.jobs < 1))
    throw Error("gouge campaign: --jobs and --threads must be >= 1");
  std::set<std::string> selected(options.only.begin(), options.only.end());
  for (const auto& name : selected) {
    bool known = false;
    for (const auto& r : spec.runs) known = known || r.name == name;
    if (!known) throw Error(fmt::format("--only {}: no run of that name in {}", name, spec.file.string()));
  }
  if (folder.string().find_first_of(" \t\n'\"\\") != std::string::npos)
    throw Error(fmt::format("-o {}: a Slurm campaign folder's path must have no spaces or quotes "
                            "(it goes into #SBATCH lines, which sbatch splits at spaces)", folder.string()));
  std::optional<PaperTables> paper;
  if (!spec.paper_tables.empty()) paper = PaperTables::read(spec.paper_tables);
  for (const char* sub : {"runs", "logs", "slurm/tasks"}) fs::create_directories(folder / sub);
  // OUT/campaign.lock, inherited by the runs: held while any of them lives, even if this
  // campaign was killed.
  const FolderLock lock(folder, "campaign.lock", "another gouge campaign (or runs it started, still finishing)",
                        "wait for it, or stop it", FolderLock::Inherit::yes);

  SlurmRecord record = read_slurm_record(folder).value_or(SlurmRecord{});
  record.campaign_file = fs::absolute(spec.file);
  const auto statuses = statuses_from(spec, folder, record);
  std::vector<Planned> plans;
  std::size_t waiting = 0;
  for (const auto& r : spec.runs) {
    if (!selected.empty() && !selected.count(r.name)) continue;
    const SlurmRunStatus& s = statuses.at(r.name);
    if (s.status == "unknown")
      throw Error(fmt::format("run {}: {}; not submitting anything while its task {} may still be queued",
                              r.name, s.detail, s.scheduler));
    if (s.active) {
      Planned p;
      p.run = &r;
      p.dir = folder / "runs" / r.name;
      p.action = fmt::format("{} as Slurm task {}", s.status, s.scheduler);
      plans.push_back(p);
      ++waiting;
      continue;
    }
    plans.push_back(plan_run(r, folder / "runs" / r.name, options.retry_failed));
  }

  ArrayScript script;
  script.job_name = "gouge-" + fs::path(spec.file).stem().string();
  for (char& c : script.job_name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  script.program = program_path(options);
  script.folder = folder;
  script.threads = threads;
  script.max_running = options.jobs;
  script.slurm = slurm;
  for (std::size_t k = 0; k < spec.runs.size(); ++k)
    for (const auto& p : plans)
      if (p.run == &spec.runs[k] && p.what != Planned::Do::nothing)
        script.tasks.push_back({int(k), p.run->name, run_arguments(p, threads, options.stop_after_steps)});

  out << fmt::format("gouge campaign: {} runs in {} ({} to submit to Slurm, {} queued or running)\n",
                     plans.size(), folder.string(), script.tasks.size(), waiting);
  for (const auto& p : plans)
    if (p.what == Planned::Do::nothing)
      out << fmt::format("  {}: {}{}\n", p.run->name, p.action, p.message.empty() ? "" : ": " + p.message);

  if (script.tasks.empty()) {
    if (waiting > 0) {
      out << fmt::format("gouge campaign: nothing to submit; see `gouge campaign --status {}`, and run "
                         "this command again when they have ended\n", folder.string());
      return 0;
    }
    return finish_campaign(spec, folder, plans, paper ? &*paper : nullptr, options.analyse, threads, out);
  }

  SlurmSubmission sub;
  const std::size_t n = record.submissions.size() + 1;
  sub.script = fmt::format("slurm/array_{}.sh", n);
  write_text_atomically(folder / sub.script, array_script_text(script));
  sub.job = submit(folder / sub.script);
  sub.submitted = utc_now();
  for (auto& p : plans) {
    if (p.what == Planned::Do::nothing) continue;
    for (const auto& t : script.tasks)
      if (t.run_name == p.run->name) {
        sub.tasks.push_back({t.index, t.run_name, p.action});
        p.action = fmt::format("submitted as Slurm task {}_{} ({})", sub.job, t.index, p.action);
      }
  }
  // Recorded before anything else can fail: an unrecorded array would be submitted again.
  record.submissions.push_back(sub);
  write_slurm_record(folder, record);
  write_campaign_status(folder, plans, run_folder_states(spec, folder));
  if (slurm.chain > 0) {
    const std::string chain = fmt::format("slurm/chain_{}.sh", n);
    write_text_atomically(folder / chain,
                          follow_up_script_text(script, sub.job, chain_arguments(spec, folder, options, slurm, threads)));
    try {
      sub.follow_up_job = record.submissions.back().follow_up_job = submit(folder / chain);
    } catch (const Error& e) {
      throw Error(fmt::format("job array {} is submitted, but its follow-up (--chain) is not: {}", sub.job, e.what()));
    }
    write_slurm_record(folder, record);
  }
  for (const auto& p : plans)
    if (p.what != Planned::Do::nothing) out << fmt::format("  {}: {}\n", p.run->name, p.action);
  out << fmt::format("gouge campaign: submitted job array {} ({}){}; `gouge campaign --status {}` shows "
                     "where each run stands, and this command again resubmits what did not finish\n",
                     sub.job, (folder / sub.script).string(),
                     sub.follow_up_job.empty() ? "" : fmt::format(", then job {} (--chain)", sub.follow_up_job),
                     folder.string());
  return 0;
}

int show_slurm_status(const fs::path& folder, const fs::path& campaign_file, std::ostream& out) {
  const auto record = read_slurm_record(folder);
  if (!record)
    throw Error(fmt::format("{}: no {} here: --status shows campaigns submitted with --scheduler slurm "
                            "(for a local campaign: gouge campaign FILE -o {} --list)",
                            folder.string(), slurm_record_file(folder).lexically_relative(folder).string(),
                            folder.string()));
  const CampaignSpec spec = read_campaign_file(campaign_file.empty() ? record->campaign_file : campaign_file);
  const auto statuses = statuses_from(spec, folder, *record);
  const SlurmSubmission& last = record->submissions.back();
  out << fmt::format("gouge campaign: {} runs in {} ({}; {} submission{}, the latest job {} at {})\n",
                     spec.runs.size(), folder.string(), spec.file.string(), record->submissions.size(),
                     record->submissions.size() == 1 ? "" : "s", last.job, last.submitted);
  std::size_t width = 4;
  for (const auto& r : spec.runs) width = std::max(width, r.name.size());
  std::map<std::string, int> counts;
  for (const auto& r : spec.runs) {
    const SlurmRunStatus& s = statuses.at(r.name);
    ++counts[s.status];
    out << fmt::format("  {:<{}}  {:<13}  {}\n", r.name, width, s.status, s.scheduler);
    if (!s.detail.empty()) out << fmt::format("  {:<{}}  {}\n", "", width, s.detail);
  }
  std::string summary;
  for (const auto& [status, count] : counts) summary += fmt::format("{}{} {}", summary.empty() ? "" : ", ", count, status);
  out << "gouge campaign: " << summary << "\n";
  if (!last.follow_up_job.empty()) out << fmt::format("gouge campaign: follow-up job {} (--chain) runs the campaign command again\n", last.follow_up_job);
  return counts["done"] == int(spec.runs.size()) ? 0 : 1;
}

}  // namespace gouge::campaign
