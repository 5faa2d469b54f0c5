#pragma once
// What `gouge bench` measured, as the table it prints and the JSON it writes.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/size_scaling.h"
#include "bench/throughput_sample.h"

namespace gouge::bench {

struct BenchSettings {
  std::vector<int> gouge_threads;  // gouge series on N OpenMP threads
  std::vector<int> gouge_ranks;    // gouge series on N MPI ranks of one thread each
  std::vector<int> peer_ranks;     // peer series on N MPI ranks
  int repeats = 3;
  std::int64_t warmup_steps = 2000;
  std::int64_t steps = 20000;
  double prepare_strain = 0.2;
  std::filesystem::path work_dir;
  std::vector<std::string> peers;  // as --peers names them (none: empty)
  std::vector<std::int64_t> sizes; // --sizes: grains asked for (empty: the peer comparison)
  std::vector<int> cpus;           // the CPUs the bench may use
  bool pinned = true;              // a run on N workers kept on the first N of them (--no-pin: not)
};

struct MachineInfo {
  std::string system;     // uname: "Linux 6.1.0 x86_64"
  std::string cpu_model;  // /proc/cpuinfo "model name"
  int logical_cpus = 0;
  std::string gouge_kernels;  // the instruction set of gouge's lane kernels (engine/lane_kernels.h)
  double load_average_start = 0.0, load_average_end = 0.0;  // 1-minute
  // OpenMP and Open MPI (OMPI_MCA_*) settings from the environment that change how the
  // workers run (name=value, if set)
  std::vector<std::string> openmp_environment;
};

MachineInfo describe_machine();
double load_average_1min();

struct BenchResults {
  BenchSettings settings;
  MachineInfo machine;
  std::string date_utc;    // when it started, ISO 8601
  std::string command;     // the equivalent command line
  double wall_seconds = 0.0;
  std::vector<ThroughputSeries> series;
  std::vector<SizeSeries> sizes;   // --sizes: gouge on the tiled cells, smallest first
  std::vector<std::string> notes;  // peers skipped or failed, and why
};

std::string now_utc_iso8601();

// The printed table: one row per series (a peer that could not run says why in its row), then
// the gouge / peer ratios at each count (gouge on N threads and on N ranks against each peer
// on N ranks, and against the fastest peer there), then gouge's speed-ups over its own
// 1-thread and 1-rank series; with --sizes, the size-scaling table instead.
std::string results_table(const BenchResults& results);
nlohmann::json results_json(const BenchResults& results);

// "LIGGGHTS-PUBLIC 3.8.0" from "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled ...)",
// "29 Sep 2021 - Update 2" from "LAMMPS (29 Sep 2021 - Update 2)"; else the banner itself.
std::string short_version(const std::string& banner);

}  // namespace gouge::bench
