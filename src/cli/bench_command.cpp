// gouge bench: gouge's steady-shear throughput on the default cell, next to LIGGGHTS (and
// LAMMPS) on their decks of the same cell, measured in the same run (docs/benchmarks.md).
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "bench/bench_report.h"
#include "bench/gouge_steady_shear.h"
#include "bench/peer_runs.h"
#include "bench/worker_counts.h"
#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/child_process.h"
#include "core/error.h"
#include "engine/communicator.h"
#include "engine/mpi_session.h"

namespace gouge::cli {

namespace fs = std::filesystem;
using namespace gouge::bench;

namespace {

struct BenchArgs {
  std::vector<int> threads{1, 2};
  bool threads_given = false;  // --ranks alone measures ranks only
  std::vector<int> ranks;
  int repeats = 3;
  std::int64_t steps = 20000;
  std::int64_t warmup_steps = 2000;
  double prepare_strain = 0.2;
  std::string work;
  std::string json;
  // The decks are part of the source tree (bench/peers/README.md).
  std::string peers_dir = (std::filesystem::path(GOUGE_SOURCE_DIR) / "bench" / "peers").lexically_normal().string();
  std::string liggghts_state;
  bool no_peers = false;
  bool with_lammps = false;
  double process_timeout_s = 1800.0;
  // The worker: a child `gouge bench` that does one gouge preparation or measurement, so
  // that each has its own process (thread pool, peak memory) and the parent starts no threads.
  // A measurement on ranks is `mpirun -np N gouge bench --worker measure --threads 1`.
  std::string worker;
  std::string worker_dir, worker_result;
};

fs::path self_executable() {
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  // (mpirun starts the workers by path, which a rebuild of gouge replaces)
  if (exe.ends_with(" (deleted)"))
    throw Error(exe + ": gouge was rebuilt while the bench ran: start the bench again");
  return exe;
}

void run_worker(const BenchArgs& a) {
  const int threads = a.threads.empty() ? 1 : a.threads.front();
  omp_set_num_threads(threads);
  if (a.worker == "prepare") {
    prepare_sheared_state(a.worker_dir, a.prepare_strain);
  } else if (a.worker == "measure") {
    const ThroughputSample s = measure_steady_shear(a.worker_dir, threads, a.warmup_steps, a.steps);
    if (world_communicator().is_root()) write_text_atomically(a.worker_result, to_json(s).dump(2) + "\n");
  } else {
    throw Error("unknown --worker " + a.worker);
  }
}

std::vector<std::string> worker_argv(const std::string& mode, const fs::path& dir, int threads,
                                     const BenchArgs& a) {
  return {self_executable().string(), "bench", "--worker", mode, "--worker-dir", dir.string(),
          "--threads", std::to_string(threads), "--prepare-strain", fmt::format("{:.17g}", a.prepare_strain),
          "--warmup-steps", std::to_string(a.warmup_steps), "--steps", std::to_string(a.steps)};
}

// How a gouge measurement on ranks is started: Open MPI's mpirun, as the peers are run.
struct RankLauncher {
  std::optional<fs::path> mpirun;
  std::vector<std::string> argv(int ranks) const {
    return {mpirun->string(), "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(ranks)};
  }
};

void prepare_gouge_state(const fs::path& dir, int threads, const BenchArgs& a) {
  if (prepared_state_is_usable(dir, a.prepare_strain)) {
    std::cerr << "gouge: reusing the sheared state in " << dir.string() << "\n";
    return;
  }
  std::cerr << fmt::format("gouge: shearing the default cell to strain {} into {} ({} thread{}, once; "
                           "about 70000 steps)\n",
                           a.prepare_strain, dir.string(), threads, threads == 1 ? "" : "s");
  ChildCommand c;
  c.argv = worker_argv("prepare", dir, threads, a);
  c.timeout_s = 4 * a.process_timeout_s;
  c.die_with_parent = true;  // a killed bench leaves no worker behind
  const ChildResult r = run_child(c);
  if (!r.succeeded()) throw Error("preparing the gouge sheared state in " + dir.string() + " failed (" + r.describe() + ")");
  std::cerr << fmt::format("gouge: sheared state ready ({:.0f} s)\n", r.wall_seconds);
}

// One gouge measurement: `threads` threads in one process, or (kind ranks) `workers` ranks of
// one thread under mpirun.
ThroughputSample measure_gouge(const fs::path& gouge_dir, WorkerKind kind, int workers, int repeat,
                               const RankLauncher& launcher, const BenchArgs& a) {
  const bool on_ranks = kind == WorkerKind::ranks;
  const std::string name = fmt::format("{}{}_r{}", on_ranks ? "np" : "t", workers, repeat);
  const fs::path copy = gouge_dir / "measure" / name;
  const fs::path logs = gouge_dir / "logs";
  fs::create_directories(logs);
  copy_prepared_state(gouge_dir / "sheared", copy);
  ChildCommand c;
  if (on_ranks) c.argv = launcher.argv(workers);
  for (const std::string& s : worker_argv("measure", copy, on_ranks ? 1 : workers, a)) c.argv.push_back(s);
  const fs::path result_file = logs / (name + ".json");
  fs::remove(result_file);
  for (const std::string& s : {std::string("--worker-result"), result_file.string()}) c.argv.push_back(s);
  c.output_file = logs / (name + ".log");
  c.timeout_s = a.process_timeout_s;
  c.die_with_parent = true;  // mpirun passes the SIGTERM on to its ranks
  const ChildResult r = run_child(c);
  fs::remove_all(copy);
  if (!r.succeeded() || !fs::exists(result_file))
    throw Error(fmt::format("gouge on {} failed ({}); its output {}:\n{}",
                            fmt::format("{} {}(s)", workers, on_ranks ? "rank" : "thread"), r.describe(),
                            c.output_file.string(), tail_of_file(c.output_file)));
  std::ifstream in(result_file);
  ThroughputSample s = sample_from_json(nlohmann::json::parse(in));
  s.log = c.output_file.string();
  return s;
}

std::string command_line(const BenchArgs& a) {
  std::string s = "gouge bench";
  if (a.threads_given || a.ranks.empty()) s += fmt::format(" --threads {}", fmt::join(a.threads, ","));
  if (!a.ranks.empty()) s += fmt::format(" --ranks {}", fmt::join(a.ranks, ","));
  s += fmt::format(" --repeats {} --steps {} --warmup-steps {} --prepare-strain {}", a.repeats, a.steps,
                   a.warmup_steps, a.prepare_strain);
  if (!a.work.empty()) s += " --work " + a.work;
  if (a.no_peers) s += " --no-peers";
  if (a.with_lammps) s += " --with-lammps";
  if (!a.liggghts_state.empty()) s += " --liggghts-state " + a.liggghts_state;
  if (!a.json.empty()) s += " --json " + a.json;
  return s;
}

// A peer code that will be measured, or why not.
struct PeerPlan {
  std::optional<PeerBench> bench;
  std::string skipped_because;
};

void validate(const BenchArgs& a) {
  if (a.repeats < 1) throw Error("--repeats must be at least 1");
  if (a.steps < 1) throw Error("--steps must be at least 1");
  if (a.warmup_steps < 0) throw Error("--warmup-steps must be >= 0");
  if (!(a.prepare_strain > 0.0)) throw Error("--prepare-strain must be > 0");
}

void execute(const BenchArgs& a) {
  if (!a.worker.empty()) { run_worker(a); return; }
  validate(a);
  const WorkerCounts counts = worker_counts(a.threads, a.threads_given, a.ranks);
  const RankLauncher launcher{find_executable("mpirun")};
  if (!counts.gouge_ranks.empty()) {
    if (!built_with_mpi())
      throw Error("--ranks: this gouge was built without MPI (gouge --version says so): install "
                  "libopenmpi-dev (scripts/install-deps.sh) and build again");
    if (!launcher.mpirun) throw Error("--ranks needs mpirun, which is not in PATH (Debian: apt-get install openmpi-bin)");
  }
  const auto t0 = std::chrono::steady_clock::now();
  BenchResults results;
  results.settings.gouge_threads = counts.gouge_threads;
  results.settings.gouge_ranks = counts.gouge_ranks;
  results.settings.peer_ranks = counts.peer_ranks;
  results.settings.repeats = a.repeats;
  results.settings.warmup_steps = a.warmup_steps;
  results.settings.steps = a.steps;
  results.settings.prepare_strain = a.prepare_strain;
  results.settings.peers = !a.no_peers;
  results.settings.lammps = a.with_lammps;
  const fs::path work = a.work.empty() ? fs::temp_directory_path() / "gouge-bench" : fs::path(a.work);
  results.settings.work_dir = fs::absolute(work);
  results.date_utc = now_utc_iso8601();
  results.command = command_line(a);
  results.machine = describe_machine();
  results.machine.load_average_start = load_average_1min();
  fs::create_directories(work);
  std::cerr << "gouge bench: working in " << results.settings.work_dir.string() << "\n";
  if (results.machine.load_average_start > 0.5 * results.machine.logical_cpus) {
    results.notes.push_back(fmt::format(
        "the host was busy when the bench started (load average {:.2f} on {} logical CPUs): expect "
        "low numbers, lowest for the runs on several threads or ranks",
        results.machine.load_average_start, results.machine.logical_cpus));
    std::cerr << "note: " << results.notes.back() << "\n";
  }

  // The peers: what can run, started first so that LIGGGHTS' shear.in overlaps gouge's preparation.
  PeerPlan liggghts, lammps;
  const fs::path peers(a.peers_dir);
  std::optional<LiggghtsStatePreparation> liggghts_state;
  if (a.no_peers) {
    liggghts.skipped_because = "LIGGGHTS not measured: --no-peers";
  } else if (const auto exe = find_executable("liggghts"); !exe) {
    liggghts.skipped_because = "LIGGGHTS not measured: `liggghts` is not in PATH (Debian: apt-get install liggghts)";
  } else if (!fs::exists(peers / "liggghts" / "bench.in")) {
    liggghts.skipped_because = "LIGGGHTS not measured: no deck at " + (peers / "liggghts" / "bench.in").string() +
                               " (give --peers-dir)";
  } else {
    const fs::path dir = work / "liggghts";
    fs::create_directories(dir);
    fs::copy_file(peers / "liggghts" / "bench.in", dir / "bench.in", fs::copy_options::overwrite_existing);
    liggghts.bench = PeerBench{"LIGGGHTS", *exe, dir / "bench.in", a.liggghts_state, {}};
    if (a.liggghts_state.empty()) {
      liggghts_state.emplace(*exe, peers / "liggghts", dir, a.process_timeout_s);
      if (liggghts_state->started())
        std::cerr << "LIGGGHTS: making its sheared state with the peers' shear.in in the background "
                     "(about 95 s of one core; log "
                  << (dir / "prepare" / "log.shear").string() << ")\n";
      else
        std::cerr << "LIGGGHTS: reusing its sheared state " << (dir / "sheared.data").string() << "\n";
    } else if (!fs::exists(a.liggghts_state)) {
      throw Error("--liggghts-state " + a.liggghts_state + " does not exist");
    }
  }

  const fs::path gouge_dir = work / "gouge";
  // (the preparation is one process: as many threads as any measurement uses)
  const int most_threads =
      counts.gouge_threads.empty() ? 1 : *std::max_element(counts.gouge_threads.begin(), counts.gouge_threads.end());
  prepare_gouge_state(gouge_dir / "sheared",
                      liggghts_state && liggghts_state->started() ? 1 : most_threads, a);
  if (liggghts_state) {
    try {
      if (liggghts_state->started()) std::cerr << "LIGGGHTS: waiting for shear.in to finish\n";
      liggghts.bench->data_file = liggghts_state->finish();
    } catch (const Error& e) {
      liggghts.skipped_because = std::string("LIGGGHTS not measured: ") + e.what();
      liggghts.bench.reset();
    }
  }
  if (!liggghts.skipped_because.empty()) std::cerr << "note: " << liggghts.skipped_because << "\n";

  if (a.with_lammps) {
    if (a.no_peers) lammps.skipped_because = "LAMMPS not measured: --no-peers";
    else if (const auto exe = find_executable("lmp"); !exe)
      lammps.skipped_because = "LAMMPS not measured: `lmp` is not in PATH (Debian: apt-get install lammps)";
    else if (!liggghts.bench)
      lammps.skipped_because = "LAMMPS not measured: it restarts from LIGGGHTS' sheared.data, which is not there";
    else if (!fs::exists(peers / "lammps" / "bench.in"))
      lammps.skipped_because = "LAMMPS not measured: no deck at " + (peers / "lammps" / "bench.in").string();
    else {
      const fs::path dir = work / "lammps";
      fs::create_directories(dir);
      fs::copy_file(peers / "lammps" / "bench.in", dir / "bench.in", fs::copy_options::overwrite_existing);
      lammps.bench = PeerBench{"LAMMPS", *exe, dir / "bench.in", liggghts.bench->data_file,
                               {"-var", "pstyle", "granular"}};
    }
    if (!lammps.skipped_because.empty()) std::cerr << "note: " << lammps.skipped_because << "\n";
  }
  for (const auto* plan : {&liggghts, &lammps})
    if (!plan->skipped_because.empty()) results.notes.push_back(plan->skipped_because);

  // One series per code and worker count; repeats interleaved so that a slow spell of the
  // host hits every series alike.
  struct Entry { ThroughputSeries series; const PeerPlan* peer; };
  std::vector<Entry> entries;
  auto has = [](const std::vector<int>& v, int n) { return std::find(v.begin(), v.end(), n) != v.end(); };
  for (int w : counts.peer_ranks) {
    if (has(counts.gouge_threads, w))
      entries.push_back({ThroughputSeries{"gouge", "0.1.0", w, {}, "", WorkerKind::threads}, nullptr});
    if (has(counts.gouge_ranks, w))
      entries.push_back({ThroughputSeries{"gouge", "0.1.0", w, {}, "", WorkerKind::ranks}, nullptr});
    for (const auto* plan : {&liggghts, &lammps})
      if (plan->bench) entries.push_back({ThroughputSeries{plan->bench->code, "", w, {}, "", WorkerKind::ranks}, plan});
  }
  for (int r = 1; r <= a.repeats; ++r) {
    for (auto& e : entries) {
      auto& s = e.series;
      if (!s.failure.empty()) continue;
      ThroughputSample sample;
      if (!e.peer) {
        sample = measure_gouge(gouge_dir, s.kind, s.workers, r, launcher, a);
      } else {
        try {
          const fs::path run_dir = e.peer->bench->deck.parent_path() / "runs" / fmt::format("np{}_r{}", s.workers, r);
          PeerRun run = run_peer_bench(*e.peer->bench, launcher.mpirun, s.workers, a.warmup_steps, a.steps,
                                       run_dir, a.process_timeout_s);
          s.version = short_version(run.version);
          sample = run.sample;
        } catch (const Error& err) {
          s.failure = err.what();
          results.notes.push_back(fmt::format("{} on {} rank(s) failed: {}", s.code, s.workers, err.what()));
          std::cerr << "note: " << results.notes.back() << "\n";
          continue;
        }
      }
      s.samples.push_back(sample);
      std::cerr << fmt::format("  {:<9} {} {}{} repeat {}/{}: {:.3e} particle-steps/s ({:.1f} s, cpu share {:.2f})\n",
                               s.code, s.workers, s.kind == WorkerKind::ranks ? "rank" : "thread",
                               s.workers == 1 ? "" : "s", r, a.repeats, sample.particle_steps_per_second,
                               sample.wall_seconds, sample.cpu_share);
    }
  }
  for (auto& e : entries) results.series.push_back(std::move(e.series));
  results.machine.load_average_end = load_average_1min();
  results.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "\n" << results_table(results);
  if (!a.json.empty()) {
    write_text_atomically(a.json, results_json(results).dump(2) + "\n");
    std::cout << "wrote " << a.json << "\n";
  }
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand(
      "bench",
      "Steady-shear throughput of gouge on the default cell (5280 particles incl. plates, 15 MPa, "
      "I = 1e-3), next to LIGGGHTS on its deck of the same cell, in the same run: particle-steps/s "
      "at each thread count (--threads) or MPI rank count (--ranks), medians of repeats, the ratios "
      "and gouge's speed-up. See docs/benchmarks.md.");
  cmd->add_option_function<std::vector<int>>(
         "--threads", [a](const std::vector<int>& v) { a->threads = v; a->threads_given = true; },
         "gouge OpenMP threads (one process) and peer MPI ranks to measure, comma-separated (default 1,2; "
         "with --ranks alone, none)")
      ->delimiter(',');
  cmd->add_option("--ranks", a->ranks,
                  "gouge MPI ranks of one thread each (mpirun -np N) and peer MPI ranks to measure, "
                  "comma-separated, e.g. 1,2")
      ->delimiter(',');
  cmd->add_option("--repeats", a->repeats, "timed runs per code and thread count (the median is reported)")->capture_default_str();
  cmd->add_option("--steps", a->steps, "time steps of each timed segment")->capture_default_str();
  cmd->add_option("--warmup-steps", a->warmup_steps, "untimed steps before each timed segment")->capture_default_str();
  cmd->add_option("--prepare-strain", a->prepare_strain, "shear strain of the cached gouge starting state")->capture_default_str();
  cmd->add_option("--work", a->work, "folder for the cached sheared states and the runs' logs (default: TMPDIR/gouge-bench, reused)");
  cmd->add_option("--json", a->json, "write the results to this JSON file");
  cmd->add_flag("--no-peers", a->no_peers, "measure gouge only");
  cmd->add_flag("--with-lammps", a->with_lammps, "also LAMMPS (lmp, pair_style granular) on the peers' LAMMPS deck");
  cmd->add_option("--peers-dir", a->peers_dir, "the peers' decks (liggghts/, lammps/), read only")->capture_default_str();
  cmd->add_option("--liggghts-state", a->liggghts_state,
                  "use this LIGGGHTS data file as the sheared state instead of making it with shear.in "
                  "(e.g. PEERS/liggghts/out_sigma15e6/sheared.data)");
  cmd->add_option("--process-timeout-s", a->process_timeout_s, "kill any one run after this long")->capture_default_str();
  // internal: the worker processes the bench starts (hidden from --help)
  cmd->add_option("--worker", a->worker)->group("");
  cmd->add_option("--worker-dir", a->worker_dir)->group("");
  cmd->add_option("--worker-result", a->worker_result)->group("");
  cmd->callback([a] { execute(*a); });
}

}  // namespace gouge::cli
