// gouge bench: gouge's steady-shear throughput on the default cell, next to LIGGGHTS and
// LAMMPS on their decks of the same cell, measured in the same run; or gouge alone on bigger
// cells of the same layer (--sizes) (docs/benchmarks.md).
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
#include "bench/peer_set.h"
#include "bench/size_scaling.h"
#include "bench/tiled_state.h"
#include "bench/worker_counts.h"
#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/child_process.h"
#include "core/error.h"
#include "engine/checkpoint.h"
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
  std::string peers = "liggghts,lammps-granular,lammps-classic";
  bool no_peers = false;
  bool with_lammps = false;  // accepted for old command lines: LAMMPS is in the default set
  std::vector<std::int64_t> sizes;
  bool steps_given = false, warmup_given = false;
  double process_timeout_s = 1800.0;
  bool no_pin = false;
  // The worker: a child `gouge bench` that does one gouge preparation or measurement, so
  // that each has its own process (thread pool, peak memory) and the parent starts no threads.
  // A measurement on ranks is `mpirun -np N gouge bench --worker measure --threads 1`.
  std::string worker;
  std::string worker_dir, worker_result;
  std::string worker_source;  // tile: the prepared run folder, and how many copies
  int worker_copies = 1;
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
  } else if (a.worker == "tile") {
    make_tiled_state(a.worker_source, a.worker_dir, a.worker_copies);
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

// The CPUs a run on `workers` threads or ranks gets: the first `workers` of ours, so that every
// code's runs at one count share the same cores (those of a shared or virtual machine are seldom
// equally fast: a run left to the scheduler lands on either); all of ours with --no-pin or when
// it needs them all.
std::vector<int> cpus_for(int workers, const BenchArgs& a) {
  std::vector<int> cpus = cpus_of_this_process();
  if (a.no_pin || workers <= 0 || static_cast<std::size_t>(workers) >= cpus.size()) return {};
  cpus.resize(static_cast<std::size_t>(workers));
  return cpus;
}

// One gouge measurement of the prepared run folder `state` (copied first): `workers` threads
// in one process, or (kind ranks) `workers` ranks of one thread under mpirun.
ThroughputSample measure_gouge(const fs::path& state, const fs::path& gouge_dir, const std::string& name,
                               WorkerKind kind, int workers, const RankLauncher& launcher, const BenchArgs& a) {
  const bool on_ranks = kind == WorkerKind::ranks;
  const fs::path copy = gouge_dir / "measure" / name;
  const fs::path logs = gouge_dir / "logs";
  fs::create_directories(logs);
  copy_prepared_state(state, copy);
  ChildCommand c;
  if (on_ranks) c.argv = launcher.argv(workers);
  for (const std::string& s : worker_argv("measure", copy, on_ranks ? 1 : workers, a)) c.argv.push_back(s);
  const fs::path result_file = logs / (name + ".json");
  fs::remove(result_file);
  for (const std::string& s : {std::string("--worker-result"), result_file.string()}) c.argv.push_back(s);
  c.output_file = logs / (name + ".log");
  c.timeout_s = a.process_timeout_s;
  c.cpus = cpus_for(workers, a);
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
  if (!a.sizes.empty()) s += fmt::format(" --sizes {}", fmt::join(a.sizes, ","));
  else if (a.no_peers) s += " --no-peers";
  else s += " --peers " + a.peers;
  if (!a.liggghts_state.empty()) s += " --liggghts-state " + a.liggghts_state;
  if (a.no_pin) s += " --no-pin";
  if (!a.json.empty()) s += " --json " + a.json;
  return s;
}

// A peer code that will be measured, or why not (the first line is what its rows say).
struct PeerPlan {
  PeerSpec spec;
  std::optional<PeerBench> bench;
  std::string unavailable;
};

void validate(const BenchArgs& a) {
  if (a.repeats < 1) throw UsageError("--repeats must be at least 1");
  if (a.steps < 1) throw UsageError("--steps must be at least 1");
  if (a.warmup_steps < 0) throw UsageError("--warmup-steps must be >= 0");
  if (!(a.prepare_strain > 0.0)) throw UsageError("--prepare-strain must be > 0");
  if (!a.sizes.empty() && !a.ranks.empty())
    throw UsageError("--sizes measures gouge on OpenMP threads only: give --threads, not --ranks");
}

// The peers asked for, each with its program and deck, or the reason it cannot run.
std::vector<PeerPlan> plan_peers(const BenchArgs& a, const fs::path& work) {
  std::vector<PeerPlan> plans;
  if (a.no_peers || !a.sizes.empty()) return plans;
  const fs::path peers(a.peers_dir);
  for (const PeerSpec& spec : parse_peer_list(a.peers)) {
    PeerPlan plan{spec, std::nullopt, ""};
    const fs::path deck = peers / spec.deck_folder / "bench.in";
    if (const auto exe = find_executable(spec.executable); !exe) {
      plan.unavailable = fmt::format("not installed: {} not in PATH\n(Debian: apt-get install {}; "
                                     "scripts/install-deps.sh installs it)",
                                     spec.executable, spec.executable == "lmp" ? "lammps" : spec.executable);
    } else if (!fs::exists(deck)) {
      plan.unavailable = fmt::format("no deck: {} is missing (give --peers-dir)", deck.string());
    } else {
      const fs::path dir = work / spec.name;
      fs::create_directories(dir);
      fs::copy_file(deck, dir / "bench.in", fs::copy_options::overwrite_existing);
      plan.bench = PeerBench{spec.label, *exe, dir / "bench.in", a.liggghts_state, spec.extra_args};
    }
    plans.push_back(std::move(plan));
  }
  return plans;
}

void mark_unavailable(std::vector<PeerPlan>& plans, const std::string& why) {
  for (auto& p : plans)
    if (p.bench) {
      p.bench.reset();
      p.unavailable = why;
    }
}

// Runs `measure` for every entry and repeat, repeats interleaved so that a slow spell of the
// host hits every series alike. A peer's failure ends its series; gouge's ends the bench.
template <class Entry, class Measure>
void measure_interleaved(std::vector<Entry>& entries, int repeats, Measure measure) {
  for (int r = 1; r <= repeats; ++r)
    for (auto& e : entries) {
      ThroughputSeries& s = e.series;
      if (!s.failure.empty()) continue;
      const std::optional<ThroughputSample> sample = measure(e, r);
      if (!sample) continue;
      s.samples.push_back(*sample);
      std::cerr << fmt::format("  {:<27} {} {}{} repeat {}/{}: {:.3e} particle-steps/s ({:.1f} s, cpu share {:.2f})\n",
                               s.code, s.workers, s.kind == WorkerKind::ranks ? "rank" : "thread",
                               s.workers == 1 ? "" : "s", r, repeats, sample->particle_steps_per_second,
                               sample->wall_seconds, sample->cpu_share);
    }
}

// --sizes: gouge alone on the default cell tiled along x, each size at each thread count.
void measure_sizes(const BenchArgs& a, const fs::path& gouge_dir, const RankLauncher& launcher,
                   BenchResults& results) {
  const std::vector<int> threads = a.threads_given ? a.threads : std::vector<int>{1};
  results.settings.gouge_threads = threads;
  results.settings.peer_ranks.clear();
  results.settings.steps = a.steps;
  results.settings.warmup_steps = a.warmup_steps;
  prepare_gouge_state(gouge_dir / "sheared", *std::max_element(threads.begin(), threads.end()), a);
  const ShearCell cell = read_checkpoint_cell(gouge_dir / "sheared" / "checkpoint.h5");
  struct Entry { ThroughputSeries series; CellSize size; fs::path state; };
  std::vector<Entry> entries;
  for (const CellSize& size : cell_sizes(a.sizes, static_cast<std::int64_t>(cell.gouge_count),
                                         static_cast<std::int64_t>(cell.particles.size()))) {
    fs::path state = gouge_dir / "sheared";
    if (size.copies > 1) {
      state = gouge_dir / fmt::format("tiled_x{}", size.copies);
      if (!tiled_state_is_usable(gouge_dir / "sheared", state, size.copies)) {
        std::cerr << fmt::format("gouge: tiling the sheared state {} times along x into {} ({} particles)\n",
                                 size.copies, state.string(), size.particles);
        ChildCommand c;
        c.argv = worker_argv("tile", state, 1, a);
        for (const std::string& s : {std::string("--worker-source"), (gouge_dir / "sheared").string(),
                                     std::string("--worker-copies"), std::to_string(size.copies)})
          c.argv.push_back(s);
        c.timeout_s = a.process_timeout_s;
        c.die_with_parent = true;
        if (const ChildResult r = run_child(c); !r.succeeded())
          throw Error("tiling the sheared state into " + state.string() + " failed (" + r.describe() + ")");
      }
    }
    if (size.copies == 1 && size.asked_grains != size.grains)
      results.notes.push_back(fmt::format("--sizes {}: the default cell itself ({} grains)", size.asked_grains, size.grains));
    else if (size.grains != size.asked_grains)
      results.notes.push_back(fmt::format("--sizes {}: {} copies of the default cell, {} grains ({} particles)",
                                          size.asked_grains, size.copies, size.grains, size.particles));
    for (int t : threads)
      entries.push_back({ThroughputSeries{"gouge", "0.1.0", t, {}, "", WorkerKind::threads}, size, state});
  }
  measure_interleaved(entries, a.repeats, [&](Entry& e, int r) -> std::optional<ThroughputSample> {
    const std::string name = fmt::format("x{}_t{}_r{}", e.size.copies, e.series.workers, r);
    return measure_gouge(e.state, gouge_dir, name, WorkerKind::threads, e.series.workers, launcher, a);
  });
  for (auto& e : entries) results.sizes.push_back({e.size, std::move(e.series)});
}

// gouge and the peers on the default cell, at every worker count.
void measure_against_peers(const BenchArgs& a, const WorkerCounts& counts, const fs::path& work,
                           const RankLauncher& launcher, BenchResults& results) {
  const fs::path gouge_dir = work / "gouge";
  // The peers: what can run. Every peer restarts from LIGGGHTS' sheared state, made by
  // shear.in in the background while gouge prepares its own.
  std::vector<PeerPlan> peers = plan_peers(a, work);
  for (const auto& p : peers) results.settings.peers.push_back(p.spec.name);
  const bool any_peer = std::any_of(peers.begin(), peers.end(), [](const PeerPlan& p) { return p.bench.has_value(); });
  std::optional<LiggghtsStatePreparation> liggghts_state;
  if (any_peer && !a.liggghts_state.empty()) {
    if (!fs::exists(a.liggghts_state)) throw Error("--liggghts-state " + a.liggghts_state + " does not exist");
  } else if (any_peer) {
    const auto liggghts = find_executable("liggghts");
    const fs::path dir = work / "liggghts";
    if (!liggghts) {
      mark_unavailable(peers, "not measured: its starting state is made by LIGGGHTS' shear.in, and liggghts "
                              "is not in PATH\n(install liggghts, or give --liggghts-state)");
    } else {
      try {
        liggghts_state.emplace(*liggghts, fs::path(a.peers_dir) / "liggghts", dir, a.process_timeout_s);
        if (liggghts_state->started())
          std::cerr << "LIGGGHTS: making the peers' sheared state with shear.in in the background "
                       "(about 95 s of one core; log "
                    << (dir / "prepare" / "log.shear").string() << ")\n";
        else
          std::cerr << "LIGGGHTS: reusing the peers' sheared state " << (dir / "sheared.data").string() << "\n";
      } catch (const Error& e) {
        mark_unavailable(peers, std::string("failed: no starting state: ") + e.what());
      }
    }
  }
  // (the preparation is one process: as many threads as any measurement uses)
  const int most_threads =
      counts.gouge_threads.empty() ? 1 : *std::max_element(counts.gouge_threads.begin(), counts.gouge_threads.end());
  prepare_gouge_state(gouge_dir / "sheared", liggghts_state && liggghts_state->started() ? 1 : most_threads, a);
  if (liggghts_state) {
    try {
      if (liggghts_state->started()) std::cerr << "LIGGGHTS: waiting for shear.in to finish\n";
      const fs::path data = liggghts_state->finish();
      for (auto& p : peers)
        if (p.bench) p.bench->data_file = data;
    } catch (const Error& e) {
      mark_unavailable(peers, std::string("failed: making the starting state: ") + e.what());
    }
  }
  for (const auto& p : peers)
    if (!p.bench) {
      results.notes.push_back(p.spec.label + " " + p.unavailable);
      std::cerr << "note: " << results.notes.back() << "\n";
    }

  // One series per code and worker count, a peer that cannot run included (its rows say why).
  struct Entry { ThroughputSeries series; const PeerPlan* peer; };
  std::vector<Entry> entries;
  auto has = [](const std::vector<int>& v, int n) { return std::find(v.begin(), v.end(), n) != v.end(); };
  for (int w : counts.peer_ranks) {
    if (has(counts.gouge_threads, w))
      entries.push_back({ThroughputSeries{"gouge", "0.1.0", w, {}, "", WorkerKind::threads}, nullptr});
    if (has(counts.gouge_ranks, w))
      entries.push_back({ThroughputSeries{"gouge", "0.1.0", w, {}, "", WorkerKind::ranks}, nullptr});
    for (const auto& p : peers)
      entries.push_back({ThroughputSeries{p.spec.label, "", w, {}, p.unavailable, WorkerKind::ranks}, &p});
  }
  measure_interleaved(entries, a.repeats, [&](Entry& e, int r) -> std::optional<ThroughputSample> {
    ThroughputSeries& s = e.series;
    const std::string name = fmt::format("{}{}_r{}", s.kind == WorkerKind::ranks ? "np" : "t", s.workers, r);
    if (!e.peer) return measure_gouge(gouge_dir / "sheared", gouge_dir, name, s.kind, s.workers, launcher, a);
    try {
      const fs::path run_dir = e.peer->bench->deck.parent_path() / "runs" / fmt::format("np{}_r{}", s.workers, r);
      PeerRun run = run_peer_bench(*e.peer->bench, launcher.mpirun, s.workers, a.warmup_steps, a.steps, run_dir,
                                   a.process_timeout_s, cpus_for(s.workers, a));
      s.version = short_version(run.version);
      return run.sample;
    } catch (const Error& err) {
      s.failure = std::string("failed: ") + err.what();
      results.notes.push_back(fmt::format("{} on {} rank(s) {}", s.code, s.workers, s.failure));
      std::cerr << "note: " << results.notes.back() << "\n";
      return std::nullopt;
    }
  });
  for (auto& e : entries) results.series.push_back(std::move(e.series));
}

void execute(const BenchArgs& given) {
  if (!given.worker.empty()) { run_worker(given); return; }
  BenchArgs a = given;
  if (!a.sizes.empty()) {  // bigger cells: fewer steps by default (docs/benchmarks.md)
    if (!a.steps_given) a.steps = 2000;
    if (!a.warmup_given) a.warmup_steps = 500;
  }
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
  results.settings.sizes = a.sizes;
  results.settings.cpus = cpus_of_this_process();
  results.settings.pinned = !a.no_pin;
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
  if (!a.sizes.empty())
    measure_sizes(a, work / "gouge", launcher, results);
  else
    measure_against_peers(a, counts, work, launcher, results);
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
      "I = 1e-3), next to LIGGGHTS and LAMMPS (two contact styles) on their decks of the same cell, in "
      "the same run (or, with --sizes, on bigger cells of the same layer): particle-steps/s "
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
  cmd->add_option_function<std::int64_t>(
         "--steps", [a](std::int64_t n) { a->steps = n; a->steps_given = true; },
         "time steps of each timed segment (default 20000; 2000 with --sizes)");
  cmd->add_option_function<std::int64_t>(
         "--warmup-steps", [a](std::int64_t n) { a->warmup_steps = n; a->warmup_given = true; },
         "untimed steps before each timed segment (default 2000; 500 with --sizes)");
  cmd->add_option("--prepare-strain", a->prepare_strain, "shear strain of the cached gouge starting state")->capture_default_str();
  cmd->add_option("--work", a->work, "folder for the cached sheared states and the runs' logs (default: TMPDIR/gouge-bench, reused)");
  cmd->add_option("--json", a->json, "write the results to this JSON file");
  cmd->add_option("--peers", a->peers,
                  "peer codes to measure, comma-separated: liggghts, lammps-granular (pair_style granular), "
                  "lammps-classic (gran/hertz/history); all, or none")
      ->capture_default_str();
  cmd->add_flag("--no-peers", a->no_peers, "measure gouge only (the same as --peers none)");
  cmd->add_flag("--with-lammps", a->with_lammps, "(LAMMPS is measured by default now; kept for old command lines)");
  cmd->add_option("--sizes", a->sizes,
                  "gouge alone on bigger cells of the same sheared layer (the default cell tiled along x), "
                  "comma-separated numbers of grains, e.g. 5000,50000,500000: throughput and memory per "
                  "particle at each (1 thread unless --threads)")
      ->delimiter(',');
  cmd->add_option("--peers-dir", a->peers_dir, "the peers' decks (liggghts/, lammps/), read only")->capture_default_str();
  cmd->add_option("--liggghts-state", a->liggghts_state,
                  "use this LIGGGHTS data file as the sheared state instead of making it with shear.in "
                  "(e.g. PEERS/liggghts/out_sigma15e6/sheared.data)");
  cmd->add_option("--process-timeout-s", a->process_timeout_s, "kill any one run after this long")->capture_default_str();
  cmd->add_flag("--no-pin", a->no_pin,
                "leave every run to the scheduler (by default a run on N workers, of any code, is kept on the "
                "first N CPUs this bench may use, when there are more)");
  // internal: the worker processes the bench starts (hidden from --help)
  cmd->add_option("--worker", a->worker)->group("");
  cmd->add_option("--worker-dir", a->worker_dir)->group("");
  cmd->add_option("--worker-result", a->worker_result)->group("");
  cmd->add_option("--worker-source", a->worker_source)->group("");
  cmd->add_option("--worker-copies", a->worker_copies)->group("");
  cmd->callback([a] { execute(*a); });
}

}  // namespace gouge::cli
