#pragma once
// One timed steady-shear segment of one code, and the median over repeats. Throughput is in
// particle-steps per second: all particles (plate particles included, as the peers count)
// x time steps / wall seconds of the timed segment.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gouge::bench {

struct ThroughputSample {
  std::int64_t particles = 0;
  std::int64_t steps = 0;
  double wall_seconds = 0.0;             // of the timed segment
  double particle_steps_per_second = 0.0;
  double mean_contacts = 0.0;            // touching pairs during the segment; 0: not measured
  double contacts_per_second = 0.0;      // contacts x steps / wall seconds; 0: not measured
  // CPU seconds / (wall seconds x threads): well under 1 means the host took the cores away
  double cpu_share = 0.0;
  std::int64_t peak_rss_bytes = 0;       // largest process (one rank for MPI runs)
  int ranks = 1;                         // MPI ranks the run had (1 without mpirun)
  std::string log;                       // where the run's own output is, if kept
};

nlohmann::json to_json(const ThroughputSample& sample);
ThroughputSample sample_from_json(const nlohmann::json& json);

// The median (mean of the middle two for an even count); 0 for none.
double median(std::vector<double> values);

// What a series' worker count counts: OpenMP threads of one process (gouge) or MPI ranks of
// one thread each (gouge under mpirun, the peers).
enum class WorkerKind { threads, ranks };

// A code at one thread or rank count, with all its repeats.
struct ThroughputSeries {
  std::string code;      // "gouge", "LIGGGHTS", "LAMMPS"
  std::string version;   // as the code reports it
  int workers = 1;       // threads or MPI ranks (`kind`)
  std::vector<ThroughputSample> samples;
  // why there are fewer samples than repeats, if so: its first line is what the table shows
  // ("not installed: lmp not in PATH", "failed: ..."), the rest the detail (a log's tail)
  std::string failure;
  WorkerKind kind = WorkerKind::threads;

  // "measured", or the first line of the failure
  std::string status() const;
  double median_particle_steps_per_second() const;
  double median_contacts_per_second() const;
  double median_cpu_share() const;
  std::int64_t max_peak_rss_bytes() const;
};

nlohmann::json to_json(const ThroughputSeries& series);

}  // namespace gouge::bench
