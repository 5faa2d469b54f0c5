#include "campaign/campaign.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "campaign/campaign_page.h"
#include "campaign/campaign_tables.h"
#include "campaign/paper_tables.h"
#include "campaign/process_pool.h"
#include "campaign/run_outcome.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "engine/resolved_config.h"
#include "io/config_toml.h"
#include "io/readers/text_file.h"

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

// flock on OUT/campaign.lock. The descriptor is inherited by the runs (no O_CLOEXEC), so the
// lock is held while any of them lives, even if the campaign itself was killed.
class CampaignLock {
 public:
  explicit CampaignLock(const fs::path& out) {
    const fs::path file = out / "campaign.lock";
    m_fd = ::open(file.c_str(), O_RDWR | O_CREAT, 0644);
    if (m_fd < 0) throw Error(file.string() + ": cannot create the campaign lock");
    if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(m_fd);
      throw Error(fmt::format("{}: another gouge campaign is running in this folder (or runs it "
                              "started are still finishing): wait for it, or stop it",
                              out.string()));
    }
  }
  ~CampaignLock() { ::close(m_fd); }
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;

 private:
  int m_fd = -1;
};

struct Planned {
  const CampaignRun* run = nullptr;
  fs::path dir;
  enum class Do { start, resume, nothing } what = Do::nothing;
  std::string action;   // what this invocation did / does
  std::string message;  // why not, when it does nothing
  double wall_seconds = 0.0;
};

std::string duration_text(double s) {
  const long t = long(s + 0.5);
  return t >= 3600 ? fmt::format("{}h{:02d}m{:02d}s", t / 3600, (t / 60) % 60, t % 60)
                   : fmt::format("{}m{:02d}s", t / 60, t % 60);
}

// The configuration the campaign asks for, against the one the run folder was started with
// (which holds the values the run derived).
bool same_configuration(const CampaignRun& run, const fs::path& dir) {
  return same_run_configuration(parse_config_toml(run.config, run.overrides),
                                parse_config_toml(dir / "config.toml"));
}

Planned plan(const CampaignRun& run, const fs::path& dir, bool retry_failed) {
  Planned p;
  p.run = &run;
  p.dir = dir;
  const RunFolderState s = inspect_run_folder(dir);
  if (s.kind != RunFolderKind::absent && fs::exists(dir / "config.toml") && !same_configuration(run, dir)) {
    p.action = "config changed";
    p.message = fmt::format("{} was started with another configuration than {} (with its --set "
                            "overrides) gives now: remove the folder to start it again",
                            dir.string(), run.config.string());
    return p;
  }
  switch (s.kind) {
    case RunFolderKind::absent: p.what = Planned::Do::start; p.action = "started"; break;
    case RunFolderKind::incomplete:
      remove_incomplete_run(dir);
      p.what = Planned::Do::start;
      p.action = "restarted (killed before its first checkpoint)";
      break;
    case RunFolderKind::resumable:
      p.what = Planned::Do::resume;
      p.action = fmt::format("resumed (from strain {:.3f})", s.shear_strain);
      break;
    case RunFolderKind::finished: p.action = "skipped (finished)"; break;
    case RunFolderKind::failed:
      if (retry_failed) {
        remove_failed_run(dir);
        p.what = Planned::Do::start;
        p.action = "restarted (failed before)";
      } else {
        p.action = "failed before (not retried; --retry-failed starts it again)";
        p.message = s.message;
      }
      break;
  }
  return p;
}

ChildSpec child_for(const Planned& p, int threads, std::int64_t stop_after, const fs::path& logs) {
  ChildSpec c;
  c.name = p.run->name;
  c.threads = threads;
  c.log = logs / (p.run->name + ".log");
  if (p.what == Planned::Do::resume) {
    c.args = {"run", "--resume", p.dir.string()};
  } else {
    c.args = {"run", p.run->config.string(), "-o", p.dir.string()};
    for (const auto& o : p.run->overrides) {
      c.args.push_back("--set");
      c.args.push_back(o);
    }
  }
  c.args.push_back("--threads");
  c.args.push_back(std::to_string(threads));
  if (stop_after >= 0) {
    c.args.push_back("--stop-after-steps");
    c.args.push_back(std::to_string(stop_after));
  }
  return c;
}

// The last row of a run's timeseries.csv, as "strain 0.43" or "compaction". Only the end of
// the file is read (this runs every few seconds on files that grow for days); the cells are
// split as io/timeseries_table splits them, and a row still being written is left out.
std::string where_is(const fs::path& dir) {
  std::ifstream in(dir / "timeseries.csv", std::ios::binary);
  std::string header;
  if (!in || !std::getline(in, header)) return "starting";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(std::max<std::streamoff>(0, size - 4096));
  std::string tail((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto end = tail.rfind('\n');
  tail.erase(end == std::string::npos ? 0 : end);  // the final newline and anything after it
  while (!tail.empty() && tail.back() == '\n') tail.pop_back();
  const auto nl = tail.rfind('\n');
  const std::string last = nl == std::string::npos ? tail : tail.substr(nl + 1);
  if (last == header) return "starting";
  const auto names = readers::split_csv(header);
  const auto cells = readers::split_csv(last);
  std::map<std::string, std::string, std::less<>> row;
  for (std::size_t k = 0; k < std::min(names.size(), cells.size()); ++k) row[std::string(names[k])] = cells[k];
  if (row["stage"] != "shear") return row["stage"].empty() ? "starting" : row["stage"];
  double strain = 0;
  if (!readers::try_parse_double(row["shear_strain"], strain)) return "shear";
  return fmt::format("strain {:.3f}", strain);
}

// The last "gouge run: error: ..." line of a run's log, for a run that left no status behind.
std::string last_error_line(const fs::path& log) {
  static const std::string prefix = "gouge run: error: ";
  std::ifstream in(log);
  std::string line, found;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) found = line.substr(prefix.size());
  return found;
}

void write_status_file(const fs::path& out, const std::vector<Planned>& plans,
                       const std::map<std::string, RunFolderState>& states) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& p : plans) {
    const RunFolderState& s = states.at(p.run->name);
    runs.push_back({{"name", p.run->name}, {"paper_row", p.run->paper_row},
                    {"folder", fs::relative(p.dir, out).string()}, {"state", s.state},
                    {"kind", kind_name(s.kind)}, {"shear_strain", s.shear_strain},
                    {"action", p.action}, {"wall_seconds", p.wall_seconds},
                    {"message", !p.message.empty() ? p.message : s.message}});
  }
  write_text_atomically(out / "campaign_status.json", nlohmann::json{{"runs", runs}}.dump(1) + "\n");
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
      out << fmt::format("{:<20} {:<11} {:<10} strain {:.3f}  {}{}\n", r.name, kind_name(s.kind),
                         s.state, s.shear_strain, r.config.filename().string(),
                         is_selected(r) ? "" : "  (not selected)");
    }
    return 0;
  }

  fs::create_directories(folder / "runs");
  fs::create_directories(folder / "logs");
  CampaignLock lock(folder);
  SignalGuard signals;

  std::vector<Planned> plans;
  for (const auto& r : spec.runs) {
    if (!is_selected(r)) continue;
    try {
      plans.push_back(plan(r, folder / "runs" / r.name, options.retry_failed));
    } catch (const Error& e) {  // e.g. a folder with foreign files: this run only
      Planned p;
      p.run = &r;
      p.dir = folder / "runs" / r.name;
      p.action = "not run";
      p.message = e.what();
      plans.push_back(p);
    }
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
          line += fmt::format("{}{} ({})", line.empty() ? "" : ", ", name, where_is(by_name[name]->dir));
        out << "  running: " << line << "\n";
        out.flush();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }

  std::map<std::string, RunFolderState> states;
  for (const auto& r : spec.runs) states[r.name] = inspect_run_folder(folder / "runs" / r.name);
  write_status_file(folder, plans, states);
  if (interrupted) {
    out << fmt::format("gouge campaign: interrupted; run the same command again to continue "
                       "(finished runs are skipped, the others resume from their checkpoints)\n");
    return 130;
  }

  bool all_good = true;
  for (const auto& r : spec.runs)
    if (states[r.name].kind != RunFolderKind::finished) all_good = false;
  for (const auto& p : plans)
    if (p.action == "config changed" || p.action == "not run") all_good = false;
  if (options.analyse) {
    std::vector<RunOutcome> outcomes;
    for (const auto& r : spec.runs) {
      RunOutcome o;
      o.run = r;
      o.dir = folder / "runs" / r.name;
      o.state = states[r.name];
      for (const auto& p : plans)
        if (p.run->name == r.name) o.action = p.action;
      if (o.state.kind == RunFolderKind::finished) {
        out << fmt::format("  analysing {}\n", r.name);
        out.flush();
        collect_outcome(o, spec.steady_state_strain, jobs * threads);
        if (!o.error.empty()) {
          out << fmt::format("  {}: analysis: {}\n", r.name, o.error);
          all_good = false;
        }
      }
      outcomes.push_back(std::move(o));
    }
    const CampaignTables tables = campaign_tables(outcomes, paper ? &*paper : nullptr, spec.steady_state_strain);
    write_campaign_tables(folder, tables, spec.steady_state_strain);
    const fs::path page = write_campaign_page(folder, spec, tables, outcomes);
    out << fmt::format("gouge campaign: tables in {} (table1, table2, figs_s1_s2, figs_7_8, statements .csv/.md), "
                       "page {}\n", folder.string(), page.string());
  }
  std::size_t finished = 0;
  for (const auto& [name, s] : states) finished += s.kind == RunFolderKind::finished;
  out << fmt::format("gouge campaign: {} of {} runs finished\n", finished, spec.runs.size());
  for (const auto& r : spec.runs) {
    const RunFolderState& s = states[r.name];
    if (s.kind == RunFolderKind::failed) out << fmt::format("  {}: FAILED: {}\n", r.name, s.message);
    else if (s.kind != RunFolderKind::finished)
      out << fmt::format("  {}: {} ({})\n", r.name, kind_name(s.kind), s.state.empty() ? "not started" : s.state);
  }
  return all_good ? 0 : 1;
}

}  // namespace gouge::campaign
