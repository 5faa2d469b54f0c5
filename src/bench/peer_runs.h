#pragma once
// The peers' half of the benchmark: LIGGGHTS and LAMMPS (bench/peer_set) on their own decks of
// the same shear cell (bench/peers/README.md), run as they were run for its reference
// numbers, and timed by their own "Loop time" line.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/throughput_sample.h"
#include "core/child_process.h"

namespace gouge::bench {

// The peers' decks are written for this stress and this many shear steps (strain 0.53).
inline constexpr const char* kPeerNormalStress = "15e6";
inline constexpr const char* kPeerShearSteps = "70000";

// "Loop time of X on N procs for M steps with A atoms" (LAMMPS and LIGGGHTS logs).
struct LoopTime {
  double seconds = 0.0;
  int procs = 0;
  std::int64_t steps = 0;
  std::int64_t atoms = 0;
};

// The last such line of `log`, if any.
std::optional<LoopTime> last_loop_time(const std::filesystem::path& log);
std::optional<LoopTime> parse_loop_time_line(const std::string& line);

// The first line of a log: the code's version banner ("LIGGGHTS (Version ...)").
std::string version_banner(const std::filesystem::path& log);

// One peer code on its benchmark deck.
struct PeerBench {
  std::string code;                     // "LIGGGHTS", "LAMMPS (granular)", ...
  std::filesystem::path executable;
  std::filesystem::path deck;           // bench.in
  std::filesystem::path data_file;      // the sheared state it restarts from
  std::vector<std::string> extra_args;  // e.g. -var pstyle granular
};

struct PeerRun {
  ThroughputSample sample;
  std::string version;
};

// Runs the deck once on `ranks` MPI ranks (mpirun for more than one) in `run_dir`, which it
// creates; log.bench and screen.txt stay there. Throws Error on failure: a first line that says
// what went wrong and where the log is ("exit code 1 (log DIR/log.bench)"), then the log's tail.
// `cpus`: the CPUs the run may use (empty: those of this process).
PeerRun run_peer_bench(const PeerBench& bench, const std::optional<std::filesystem::path>& mpirun,
                       int ranks, std::int64_t warmup_steps, std::int64_t steps,
                       const std::filesystem::path& run_dir, double timeout_s, const std::vector<int>& cpus = {});

// The LIGGGHTS sheared state (sheared.data: strain 0.53 at 15 MPa), made by the peers'
// shear.in in `work_dir`/prepare and kept in `work_dir` for as long as shear.in is unchanged.
class LiggghtsStatePreparation {
 public:
  // Starts shear.in in the background unless a state from the same shear.in is there.
  LiggghtsStatePreparation(const std::filesystem::path& liggghts,
                           const std::filesystem::path& peers_liggghts_dir,
                           const std::filesystem::path& work_dir, double timeout_s);
  bool started() const { return m_process.has_value(); }
  // Waits for it; returns sheared.data, or throws Error with the log's tail.
  std::filesystem::path finish();

 private:
  std::filesystem::path m_peers_dir, m_work_dir;
  std::optional<ChildProcess> m_process;
};

}  // namespace gouge::bench
