#include "campaign/campaign.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <map>
#include <ostream>
#include <set>
#include <thread>

#include "campaign/campaign_results.h"
#include "campaign/paper_tables.h"
#include "campaign/process_pool.h"
#include "campaign/run_log.h"
#include "campaign/run_plan.h"
#include "campaign/run_position.h"
#include "campaign/slurm_campaign.h"
#include "core/error.h"
#include "core/folder_lock.h"

namespace gouge::campaign {

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_signals = 0;
extern "C" void on_campaign_signal(int) { g_signals = g_signals + 1; }

// SIGINT / SIGTERM counted while the campaign runs; the previous handlers come back after.
class SignalGuard {
 public:
  SignalGuard() {
    g_signals = 0;
    struct sigaction sa {};
    sa.sa_handler = on_campaign_signal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &m_int);
    ::sigaction(SIGTERM, &sa, &m_term);
  }
  ~SignalGuard() {
    ::sigaction(SIGINT, &m_int, nullptr);
    ::sigaction(SIGTERM, &m_term, nullptr);
  }

 private:
  struct sigaction m_int {}, m_term {};
};

std::string duration_text(double s) {
  const long t = long(s + 0.5);
  return t >= 3600 ? fmt::format("{}h{:02d}m{:02d}s", t / 3600, (t / 60) % 60, t % 60)
                   : fmt::format("{}m{:02d}s", t / 60, t % 60);
}

ChildSpec child_for(const Planned& p, int threads, std::int64_t stop_after, const fs::path& logs) {
  ChildSpec c;
  c.name = p.run->name;
  c.threads = threads;
  c.log = logs / (p.run->name + ".log");
  c.args = run_arguments(p, threads, stop_after);
  return c;
}

}  // namespace

int run_campaign(const CampaignSpec& spec, const CampaignOptions& options, std::ostream& out) {
  const fs::path folder = options.output.value_or(spec.output);
  const int jobs = options.jobs.value_or(spec.jobs);
  const int threads = options.threads_per_job.value_or(spec.threads_per_job);
  if (jobs < 1 || threads < 1) throw Error("gouge campaign: --jobs and --threads-per-job must be >= 1");
  std::set<std::string> selected(options.only.begin(), options.only.end());
  for (const auto& name : selected) {
    bool known = false;
    for (const auto& r : spec.runs) known = known || r.name == name;
    if (!known) throw Error(fmt::format("--only {}: no run of that name in {}", name, spec.file.string()));
  }
  const auto is_selected = [&](const CampaignRun& r) { return selected.empty() || selected.count(r.name); };
  std::optional<PaperTables> paper;
  if (!spec.paper_tables.empty()) paper = PaperTables::read(spec.paper_tables);

  if (options.list_only) {
    for (const auto& r : spec.runs) {
      const RunFolderState s = inspect_run_folder(folder / "runs" / r.name);
      out << fmt::format("{:<20} {:<11} {:<10} strain {:.3f}  {}{}{}\n", r.name, kind_name(s.kind),
                         s.state, s.shear_strain, r.config.filename().string(),
                         is_selected(r) ? "" : "  (not selected)",
                         s.kind == RunFolderKind::live ? "  (running: " + s.holder + ")" : "");
    }
    return 0;
  }

  fs::create_directories(folder / "runs");
  fs::create_directories(folder / "logs");
  // OUT/campaign.lock, inherited by the runs: held while any of them lives, even if this
  // campaign was killed.
  const FolderLock lock(folder, "campaign.lock", "another gouge campaign (or runs it started, still finishing)",
                        "wait for it, or stop it", FolderLock::Inherit::yes);
  // A folder submitted to Slurm: its queued or running tasks would write the same run folders.
  for (const auto& [name, s] : slurm_run_statuses(spec, folder))
    if (s.active)
      throw Error(fmt::format("{}: run {} is {} as Slurm task {}: let the Slurm campaign end (gouge "
                              "campaign --status {}), or scancel it, before running here",
                              folder.string(), name, s.status, s.scheduler, folder.string()));
  SignalGuard signals;

  std::vector<Planned> plans;
  for (const auto& r : spec.runs) {
    if (!is_selected(r)) continue;
    plans.push_back(plan_run(r, folder / "runs" / r.name, options.retry_failed));
  }
  std::size_t to_run = 0;
  for (const auto& p : plans) to_run += p.what != Planned::Do::nothing;
  out << fmt::format("gouge campaign: {} runs in {} ({} to run, {} at a time, {} thread{} each)\n",
                     plans.size(), folder.string(), to_run, jobs, threads, threads == 1 ? "" : "s");
  for (const auto& p : plans)
    if (p.what == Planned::Do::nothing)
      out << fmt::format("  {}: {}{}\n", p.run->name, p.action, p.message.empty() ? "" : ": " + p.message);
  out.flush();

  // Run them.
  bool interrupted = false;
  {
    ProcessPool pool(options.program);
    std::map<std::string, Planned*> by_name;
    for (auto& p : plans) by_name[p.run->name] = &p;
    std::size_t next = 0, done = 0;
    int forwarded = 0;
    auto last_progress = std::chrono::steady_clock::now();
    while (true) {
      if (g_signals > forwarded) {
        interrupted = true;
        forwarded = g_signals;
        // First signal: the runs checkpoint and stop. Another: they are killed.
        pool.signal_all(forwarded == 1 ? SIGTERM : SIGKILL);
        out << fmt::format("gouge campaign: interrupted: {} the running runs\n",
                           forwarded == 1 ? "stopping (with a checkpoint)" : "killing");
        out.flush();
      }
      while (!interrupted && pool.running() < std::size_t(jobs) && next < plans.size()) {
        Planned& p = plans[next++];
        if (p.what == Planned::Do::nothing) continue;
        ++done;
        pool.start(child_for(p, threads, options.stop_after_steps, folder / "logs"));
        out << fmt::format("[{}/{}] {}: {} (log: {})\n", done, to_run, p.run->name, p.action,
                           (folder / "logs" / (p.run->name + ".log")).string());
        out.flush();
      }
      if (pool.running() == 0 && (interrupted || next >= plans.size())) break;
      if (auto e = pool.reap()) {
        Planned& p = *by_name[e->name];
        p.wall_seconds = e->wall_seconds;
        const RunFolderState s = inspect_run_folder(p.dir);
        std::string what;
        if (s.kind == RunFolderKind::finished) what = "finished";
        else if (s.kind == RunFolderKind::failed) what = "FAILED: " + s.message;
        else if (s.state == "stopped") what = fmt::format("stopped at strain {:.3f} (resumable)", s.shear_strain);
        else if (e->signalled) what = fmt::format("killed by signal {} (resumable from its last checkpoint)", e->code);
        else {
          p.message = last_error_line(folder / "logs" / (p.run->name + ".log"));
          what = fmt::format("exited with status {}: {}", e->code,
                             p.message.empty() ? "see its log" : p.message);
        }
        out << fmt::format("  {}: {} after {}\n", p.run->name, what, duration_text(e->wall_seconds));
        out.flush();
        continue;
      }
      const auto now = std::chrono::steady_clock::now();
      if (pool.running() > 0 && std::chrono::duration<double>(now - last_progress).count() >= options.progress_every_s) {
        last_progress = now;
        std::string line;
        for (const auto& name : pool.running_names())
          line += fmt::format("{}{} ({})", line.empty() ? "" : ", ", name, run_position(by_name[name]->dir));
        out << "  running: " << line << "\n";
        out.flush();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }

  if (interrupted) {
    write_campaign_status(folder, plans, run_folder_states(spec, folder));
    out << fmt::format("gouge campaign: interrupted; run the same command again to continue "
                       "(finished runs are skipped, the others resume from their checkpoints)\n");
    return 130;
  }
  return finish_campaign(spec, folder, plans, paper ? &*paper : nullptr, options.analyse, jobs * threads, out);
}

}  // namespace gouge::campaign
