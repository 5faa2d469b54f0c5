#include "bench/gouge_steady_shear.h"

#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "engine/communicator.h"
#include "engine/resolved_config.h"
#include "engine/shear_cell_run.h"
#include "io/config_toml.h"

namespace gouge::bench {

namespace fs = std::filesystem;

namespace {

double process_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

bool holds_benchmark_run(const fs::path& run_dir) {
  if (!fs::exists(run_dir / "checkpoint.h5") || !fs::exists(run_dir / "config.toml")) return false;
  try {
    return same_run_configuration(benchmark_config(), parse_config_toml(run_dir / "config.toml"));
  } catch (const Error&) {
    return false;  // an older format: made again
  }
}

// Mean of the `contacts` column over the rows with first_step < step <= last_step.
double mean_contacts(const fs::path& timeseries, std::int64_t first_step, std::int64_t last_step) {
  std::ifstream in(timeseries);
  std::string line;
  if (!std::getline(in, line)) throw Error(timeseries.string() + " is empty");
  int step_col = -1, contacts_col = -1;
  {
    std::stringstream header(line);
    std::string name;
    for (int k = 0; std::getline(header, name, ','); ++k) {
      if (name == "step") step_col = k;
      if (name == "contacts") contacts_col = k;
    }
  }
  if (step_col < 0 || contacts_col < 0)
    throw Error(timeseries.string() + " has no step or contacts column");
  double sum = 0.0;
  std::int64_t rows = 0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    std::int64_t step = -1;
    double contacts = 0.0;
    for (int k = 0; std::getline(row, cell, ','); ++k) {
      if (k == step_col) step = std::stoll(cell);
      if (k == contacts_col) contacts = std::stod(cell);
    }
    if (step > first_step && step <= last_step) {
      sum += contacts;
      ++rows;
    }
  }
  return rows ? sum / static_cast<double>(rows) : 0.0;
}

}  // namespace

nlohmann::json read_prepared_marker(const fs::path& run_dir) {
  const fs::path file = run_dir / kPreparedMarkerName;
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": missing");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(file.string() + ": not JSON (" + e.what() + ")");
  }
}

SimulationConfig benchmark_config() {
  return parse_config_text("", "<gouge bench>",
                           {"run.shear_strain=100.0", "output.snapshot_every_steps=0",
                            "output.snapshot_after_compaction=false",
                            "output.checkpoint_every_steps=0"});
}

bool prepared_state_is_usable(const fs::path& run_dir, double target_strain) {
  if (!fs::exists(run_dir / kPreparedMarkerName) || !holds_benchmark_run(run_dir)) return false;
  try {
    return read_prepared_marker(run_dir).at("target_shear_strain").get<double>() == target_strain;
  } catch (const std::exception&) {
    return false;
  }
}

void prepare_sheared_state(const fs::path& run_dir, double target_strain) {
  const SimulationConfig config = benchmark_config();
  const bool resumable = holds_benchmark_run(run_dir);
  if (!resumable && fs::exists(run_dir)) {
    if (!fs::is_empty(run_dir) && !fs::exists(run_dir / "config.toml"))
      throw Error(run_dir.string() + " exists and is not a gouge run folder: remove it or choose another --work");
    fs::remove_all(run_dir);  // an older benchmark state: the configuration or format changed
  }
  const auto t0 = std::chrono::steady_clock::now();
  constexpr std::int64_t kChunkSteps = 2000;
  RunControl control;
  control.progress = false;
  control.stop_after_steps = kChunkSteps;
  RunSummary s = resumable ? resume_run(config, run_dir, control)
                           : start_run(config, run_dir, control);
  RunSummary previous = s;
  std::int64_t last_report = 0;
  while (s.shear_strain < target_strain) {
    if (s.state != "stopped")
      throw Error(fmt::format("preparing {}: the run ended ({}) at shear strain {:.3f} before {}",
                              run_dir.string(), s.state, s.shear_strain, target_strain));
    // Once shear runs, strain grows by the same amount every step: land on the target.
    control.stop_after_steps = kChunkSteps;
    if (previous.shear_strain > 0.0 && s.shear_strain > previous.shear_strain) {
      const double per_step = (s.shear_strain - previous.shear_strain) /
                              static_cast<double>(s.steps - previous.steps);
      const double left = std::ceil((target_strain - s.shear_strain) / per_step);
      control.stop_after_steps = std::clamp<std::int64_t>(static_cast<std::int64_t>(left), 1, kChunkSteps);
    }
    if (s.steps - last_report >= 10000) {
      last_report = s.steps;
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << fmt::format("gouge bench: preparing the sheared state: step {}, shear strain {:.3f}/{:.3f} ({:.0f} s)\n",
                               s.steps, s.shear_strain, target_strain, seconds);
    }
    previous = s;
    s = resume_run(config, run_dir, control);
  }
  write_text_atomically(run_dir / kPreparedMarkerName,
                        nlohmann::json{{"target_shear_strain", target_strain},
                                       {"shear_strain", s.shear_strain},
                                       {"step", s.steps}}.dump(2) + "\n");
}

void copy_prepared_state(const fs::path& prepared_dir, const fs::path& copy_dir) {
  if (!fs::exists(prepared_dir / kPreparedMarkerName))
    throw Error(prepared_dir.string() + " holds no prepared benchmark state");
  fs::remove_all(copy_dir);
  fs::create_directories(copy_dir.parent_path());
  fs::copy(prepared_dir, copy_dir, fs::copy_options::recursive);
}

ThroughputSample measure_steady_shear(const fs::path& copy_dir, int threads,
                                      std::int64_t warmup_steps, std::int64_t steps) {
  Communicator& comm = world_communicator();
  omp_set_num_threads(threads);
  // The configuration stored in the run folder, as gouge run --resume uses it.
  const SimulationConfig config = parse_config_toml(copy_dir / "config.toml");
  // One call: the warm-up and then the timed steps, so that these start from the warm-up's
  // list, sort and caches, and the closing checkpoint is not timed (as a peer's "Loop time").
  RunControl control;
  control.progress = false;
  control.stop_after_steps = warmup_steps + steps;
  control.untimed_steps = warmup_steps;
  const double cpu0 = process_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  const RunSummary timed = resume_run(config, copy_dir, control);
  const double call_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // CPU time of every rank (integer nanoseconds: the communicator sums integers exactly)
  std::int64_t cpu_ns = std::llround(1e9 * (process_cpu_seconds() - cpu0));
  comm.sum_in_place({&cpu_ns, 1});
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  double peak_rss_bytes = static_cast<double>(usage.ru_maxrss) * 1024;  // Linux: KiB
  comm.max_in_place({&peak_rss_bytes, 1});
  const std::int64_t first_timed_step = timed.steps - timed.timed_steps;
  if (timed.state != "stopped" || timed.timed_steps != steps)
    throw Error(fmt::format("the timed segment in {} ended early ({} at step {}, expected {})",
                            copy_dir.string(), timed.state, timed.steps, first_timed_step + steps));
  ThroughputSample sample;
  sample.particles = static_cast<std::int64_t>(timed.particles);
  sample.steps = steps;
  sample.wall_seconds = timed.timed_seconds;
  sample.particle_steps_per_second = timed.particle_steps_per_second;
  sample.cpu_share = 1e-9 * static_cast<double>(cpu_ns) / (call_seconds * omp_get_max_threads() * comm.size());
  sample.peak_rss_bytes = static_cast<std::int64_t>(peak_rss_bytes);
  sample.ranks = comm.size();
  if (comm.is_root()) {  // rank 0 writes the time series
    sample.mean_contacts = mean_contacts(copy_dir / "timeseries.csv", first_timed_step, timed.steps);
    sample.contacts_per_second = sample.mean_contacts * static_cast<double>(steps) / timed.timed_seconds;
  }
  return sample;
}

}  // namespace gouge::bench
