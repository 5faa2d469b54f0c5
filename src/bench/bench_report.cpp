#include "bench/bench_report.h"

#include "engine/lane_kernels.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/utsname.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <regex>
#include <string_view>
#include <thread>

extern char** environ;

namespace gouge::bench {

MachineInfo describe_machine() {
  MachineInfo m;
  m.gouge_kernels = name_of(best_kernel());
  utsname u{};
  if (::uname(&u) == 0) m.system = fmt::format("{} {} {}", u.sysname, u.release, u.machine);
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0 && m.cpu_model.empty()) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) m.cpu_model = line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  m.logical_cpus = static_cast<int>(std::thread::hardware_concurrency());
  for (const char* name : {"OMP_NUM_THREADS", "OMP_WAIT_POLICY", "GOMP_SPINCOUNT", "OMP_PROC_BIND", "OMP_PLACES"})
    if (const char* value = std::getenv(name)) m.openmp_environment.push_back(fmt::format("{}={}", name, value));
  // Open MPI's settings (OMPI_MCA_mpi_yield_when_idle=1: ranks that wait yield their core)
  for (char** e = environ; *e; ++e)
    if (std::string_view(*e).starts_with("OMPI_MCA_")) m.openmp_environment.emplace_back(*e);
  return m;
}

double load_average_1min() {
  double load[1] = {0.0};
  return ::getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

std::string now_utc_iso8601() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string short_version(const std::string& banner) {
  std::smatch m;
  static const std::regex liggghts(R"(Version ([^,)]+))");
  static const std::regex lammps(R"(^LAMMPS \(([^)]+)\))");
  if (std::regex_search(banner, m, liggghts)) return m[1].str();
  if (std::regex_search(banner, m, lammps)) return m[1].str();
  return banner;
}

namespace {

std::string count_label(int n, WorkerKind kind) {
  return fmt::format("{} {}{}", n, kind == WorkerKind::threads ? "thread" : "rank", n == 1 ? "" : "s");
}

std::string mib(std::int64_t bytes) { return fmt::format("{:.0f} MiB", bytes / 1048576.0); }

const ThroughputSeries* find_series(const BenchResults& r, const std::string& code, WorkerKind kind,
                                    int workers) {
  for (const auto& s : r.series)
    if (s.code == code && s.kind == kind && s.workers == workers && !s.samples.empty()) return &s;
  return nullptr;
}

// The peers' codes, in the order of their first series.
std::vector<std::string> peer_codes(const BenchResults& r) {
  std::vector<std::string> codes;
  for (const auto& s : r.series)
    if (s.code != "gouge" && std::find(codes.begin(), codes.end(), s.code) == codes.end()) codes.push_back(s.code);
  return codes;
}

// gouge on N threads or ranks against a peer on N ranks, at every count both have.
struct PeerRatio {
  std::string peer;
  WorkerKind gouge_kind;
  int workers;
  double gouge_over_peer;
  // The median over the repeats of gouge's k-th run over the peer's k-th (0: not the same
  // number of runs). The runs of one round are a minute or two apart, so a slow or a fast spell
  // of a shared host falls on both; the medians of each code may come from different spells.
  double round_by_round = 0.0;
};

double round_by_round(const ThroughputSeries& gouge, const ThroughputSeries& peer) {
  if (gouge.samples.empty() || gouge.samples.size() != peer.samples.size()) return 0.0;
  std::vector<double> ratios;
  for (std::size_t k = 0; k < gouge.samples.size(); ++k)
    ratios.push_back(gouge.samples[k].particle_steps_per_second / peer.samples[k].particle_steps_per_second);
  return median(std::move(ratios));
}

PeerRatio ratio_of(const ThroughputSeries& gouge, const ThroughputSeries& peer, WorkerKind kind, int workers) {
  return {peer.code, kind, workers, gouge.median_particle_steps_per_second() / peer.median_particle_steps_per_second(),
          round_by_round(gouge, peer)};
}

// ": 2.02 (round by round 1.98)"
std::string ratio_text(const PeerRatio& q) {
  return q.round_by_round > 0 ? fmt::format(": {:.2f} (round by round {:.2f})", q.gouge_over_peer, q.round_by_round)
                              : fmt::format(": {:.2f}", q.gouge_over_peer);
}

std::vector<PeerRatio> peer_ratios(const BenchResults& r) {
  std::vector<PeerRatio> out;
  for (const std::string& peer : peer_codes(r))
    for (const WorkerKind kind : {WorkerKind::threads, WorkerKind::ranks})
      for (int w : kind == WorkerKind::threads ? r.settings.gouge_threads : r.settings.gouge_ranks) {
        const auto* g = find_series(r, "gouge", kind, w);
        const auto* p = find_series(r, peer, WorkerKind::ranks, w);
        if (g && p) out.push_back(ratio_of(*g, *p, kind, w));
      }
  return out;
}

// gouge on N threads or ranks against the fastest peer (largest median) on N ranks.
std::vector<PeerRatio> fastest_peer_ratios(const BenchResults& r) {
  std::vector<PeerRatio> out;
  for (const WorkerKind kind : {WorkerKind::threads, WorkerKind::ranks})
    for (int w : kind == WorkerKind::threads ? r.settings.gouge_threads : r.settings.gouge_ranks) {
      const auto* g = find_series(r, "gouge", kind, w);
      const ThroughputSeries* fastest = nullptr;
      for (const std::string& peer : peer_codes(r))
        if (const auto* p = find_series(r, peer, WorkerKind::ranks, w);
            p && (!fastest || p->median_particle_steps_per_second() > fastest->median_particle_steps_per_second()))
          fastest = p;
      if (g && fastest) out.push_back(ratio_of(*g, *fastest, kind, w));
    }
  return out;
}

// gouge on N > 1 threads (ranks) over gouge on 1 thread (rank).
struct SpeedUp {
  WorkerKind kind;
  int workers;
  double over_one;
};

std::vector<SpeedUp> speed_ups(const BenchResults& r) {
  std::vector<SpeedUp> out;
  for (const WorkerKind kind : {WorkerKind::threads, WorkerKind::ranks}) {
    const auto* one = find_series(r, "gouge", kind, 1);
    if (!one) continue;
    for (int w : kind == WorkerKind::threads ? r.settings.gouge_threads : r.settings.gouge_ranks)
      if (const auto* g = find_series(r, "gouge", kind, w); g && w > 1)
        out.push_back({kind, w, g->median_particle_steps_per_second() / one->median_particle_steps_per_second()});
  }
  return out;
}

const char* kind_name(WorkerKind kind) { return kind == WorkerKind::threads ? "threads" : "ranks"; }

}  // namespace

std::string results_table(const BenchResults& r) {
  std::string out = fmt::format(
      "gouge bench: steady shear of the default cell (from shear strain {:.3g}), {} warm-up + {} timed "
      "steps, {} repeat(s)\nmachine: {}, {} logical CPUs ({}), load average {:.2f} at the start, "
      "{:.2f} at the end; gouge's lane kernels: {}\n\n",
      r.settings.prepare_strain, r.settings.warmup_steps, r.settings.steps, r.settings.repeats,
      r.machine.system, r.machine.logical_cpus, r.machine.cpu_model, r.machine.load_average_start,
      r.machine.load_average_end, r.machine.gouge_kernels);
  if (!r.settings.cpus.empty())
    out = out.substr(0, out.size() - 1) +
          (r.settings.pinned && r.settings.cpus.size() > 1
               ? fmt::format("a run on N workers, of every code, kept on the first N of CPUs {} (--no-pin: not)\n\n",
                             fmt::join(r.settings.cpus, ","))
               : fmt::format("runs left to the scheduler on CPUs {}\n\n", fmt::join(r.settings.cpus, ",")));
  if (!r.machine.openmp_environment.empty())
    out = out.substr(0, out.size() - 1) + fmt::format("environment: {}\n\n", fmt::join(r.machine.openmp_environment, " "));
  if (!r.sizes.empty()) out += size_table(r.sizes);
  if (!r.series.empty())
    out += fmt::format("{:<27} {:<10} {:>14}  {:<38} {:>9} {:>12} {:>9}  {}\n", "code", "workers",
                       "median p-st/s", "all repeats (particle-steps/s)", "cpu share", "contacts/s",
                       "peak RSS", "version");
  for (const auto& s : r.series) {
    std::string repeats;
    for (const auto& x : s.samples) repeats += fmt::format("{}{:.3e}", repeats.empty() ? "" : " ", x.particle_steps_per_second);
    // a peer that could not run says why in its row (the first line; the note has the rest)
    if (!s.failure.empty()) repeats += repeats.empty() ? s.status() : " (then failed)";
    out += fmt::format("{:<27} {:<10} {:>14}  {:<38} {:>9} {:>12} {:>9}  {}\n", s.code, count_label(s.workers, s.kind),
                       s.samples.empty() ? "-" : fmt::format("{:.3e}", s.median_particle_steps_per_second()),
                       repeats, s.samples.empty() ? "-" : fmt::format("{:.2f}", s.median_cpu_share()),
                       s.median_contacts_per_second() > 0 ? fmt::format("{:.3e}", s.median_contacts_per_second()) : "-",
                       s.samples.empty() ? "-" : mib(s.max_peak_rss_bytes()), s.version);
  }
  std::string ratios;
  for (const auto& q : peer_ratios(r))
    ratios += fmt::format("  gouge {} / {} {}{}\n", count_label(q.workers, q.gouge_kind), q.peer,
                          count_label(q.workers, WorkerKind::ranks), ratio_text(q));
  for (const auto& q : fastest_peer_ratios(r))
    ratios += fmt::format("  gouge {} / fastest peer at {} ({}){}\n", count_label(q.workers, q.gouge_kind),
                          count_label(q.workers, WorkerKind::ranks), q.peer, ratio_text(q));
  if (!ratios.empty())
    out += "\nratio of the medians (particle-steps/s; round by round: the median of the ratios of the runs of each "
           "round):\n" + ratios;
  std::string speedups;
  for (const auto& u : speed_ups(r))
    speedups += fmt::format("  gouge {} / gouge {}: {:.2f}\n", count_label(u.workers, u.kind),
                            count_label(1, u.kind), u.over_one);
  if (!speedups.empty()) out += "\nspeed-up of gouge (ratio of the medians):\n" + speedups;
  for (const auto& n : r.notes) out += "\nnote: " + n;
  if (!r.notes.empty()) out += "\n";
  out += fmt::format("\n(cpu share = CPU seconds / (wall seconds x threads or ranks); well under 1 means "
                     "the host took the cores away and the numbers are low. {:.0f} s in all.)\n",
                     r.wall_seconds);
  return out;
}

nlohmann::json results_json(const BenchResults& r) {
  nlohmann::json series = nlohmann::json::array();
  for (const auto& s : r.series) series.push_back(to_json(s));
  nlohmann::json ratios = nlohmann::json::array();
  for (const auto& q : peer_ratios(r))
    ratios.push_back({{"peer", q.peer},
                      {"workers", q.workers},
                      {"gouge_workers_are", kind_name(q.gouge_kind)},
                      {"gouge_over_peer", q.gouge_over_peer},
                      {"round_by_round", q.round_by_round}});
  nlohmann::json fastest = nlohmann::json::array();
  for (const auto& q : fastest_peer_ratios(r))
    fastest.push_back({{"fastest_peer", q.peer},
                       {"workers", q.workers},
                       {"gouge_workers_are", kind_name(q.gouge_kind)},
                       {"gouge_over_fastest_peer", q.gouge_over_peer},
                       {"round_by_round", q.round_by_round}});
  nlohmann::json speedups = nlohmann::json::array();
  for (const auto& u : speed_ups(r))
    speedups.push_back({{"workers", u.workers}, {"workers_are", kind_name(u.kind)}, {"over_one", u.over_one}});
  const auto& st = r.settings;
  return {{"format", "gouge-bench"},
          {"format_version", 3},
          {"date_utc", r.date_utc},
          {"command", r.command},
          {"wall_seconds", r.wall_seconds},
          {"machine",
           {{"system", r.machine.system},
            {"cpu_model", r.machine.cpu_model},
            {"gouge_kernels", r.machine.gouge_kernels},
            {"logical_cpus", r.machine.logical_cpus},
            {"load_average_start", r.machine.load_average_start},
            {"load_average_end", r.machine.load_average_end},
            {"openmp_environment", r.machine.openmp_environment}}},
          {"settings",
           {{"threads", st.gouge_threads},
            {"ranks", st.gouge_ranks},
            {"peer_ranks", st.peer_ranks},
            {"repeats", st.repeats},
            {"warmup_steps", st.warmup_steps},
            {"steps", st.steps},
            {"prepare_shear_strain", st.prepare_strain},
            {"work_dir", st.work_dir.string()},
            {"peers", st.peers},
            {"sizes", st.sizes},
            {"cpus", st.cpus},
            {"pinned", st.pinned}}},
          {"throughput_unit", "particle-steps per second: all particles (plates included) x steps / wall seconds"},
          {"series", series},
          {"ratios_of_medians", ratios},
          {"ratios_to_the_fastest_peer", fastest},
          {"gouge_speed_ups", speedups},
          {"size_scaling", to_json(r.sizes)},
          {"notes", r.notes}};
}

}  // namespace gouge::bench
