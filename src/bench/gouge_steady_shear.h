#pragma once
// gouge's half of the benchmark, run inside a worker process (one per measurement, so that
// each has its own thread pool and peak memory; under mpirun, one job of N ranks): a sheared
// state of the default cell made once and cached, then timed resumes of copies of it.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/throughput_sample.h"
#include "core/simulation_config.h"

namespace gouge::bench {

// The file that marks a run folder as a complete starting state (a prepared or a tiled one),
// and what it says (Error for a missing or malformed file).
inline constexpr const char* kPreparedMarkerName = "bench_prepared.json";
nlohmann::json read_prepared_marker(const std::filesystem::path& run_dir);

// The built-in default cell (the peers' cell), with outputs that a timing should not see:
// no snapshots, a checkpoint only when a call ends, and a target strain it never reaches.
// The time series (every output.timeseries_every_steps) stays: it gives the contact count.
SimulationConfig benchmark_config();

// True when `run_dir` holds a finished preparation to `target_strain` with the current
// benchmark configuration.
bool prepared_state_is_usable(const std::filesystem::path& run_dir, double target_strain);

// Runs the default cell through approach and compaction and shears it to `target_strain`
// (within one step) in `run_dir`, continuing an interrupted preparation there.
void prepare_sheared_state(const std::filesystem::path& run_dir, double target_strain);

// Copies the prepared run to `copy_dir` (replacing what is there), for one measurement.
void copy_prepared_state(const std::filesystem::path& prepared_dir, const std::filesystem::path& copy_dir);

// Resumes the copy in `copy_dir` for `warmup_steps` untimed, then for `steps` timed, on
// `threads` OpenMP threads per rank. Under mpirun every rank calls it (the run is on all
// ranks); the sample (CPU time of all ranks, the largest rank's memory) is complete on rank 0.
ThroughputSample measure_steady_shear(const std::filesystem::path& copy_dir, int threads,
                                      std::int64_t warmup_steps, std::int64_t steps);

}  // namespace gouge::bench
