// gouge bench's measurement worker on MPI ranks: the command `gouge bench --ranks` starts
// (mpirun -np 2 gouge bench --worker measure --threads 1), on a tiny run folder.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bench/throughput_sample.h"
#include "core/child_process.h"
#include "engine/mpi_session.h"

namespace gouge::bench {
namespace {

namespace fs = std::filesystem;

TEST(RankWorker, MeasuresOneRunOnTwoRanksAndWritesOneResult) {
  const auto mpirun = find_executable("mpirun");
  if (!mpirun || !built_with_mpi()) GTEST_SKIP() << "no mpirun, or gouge built without MPI";
  const fs::path dir = fs::temp_directory_path() / "gouge_bench_rank_worker_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // 480 grains in the default 24 x 10 diameter cross-section: 2 x 24 x 10 = 480 plate particles.
  ChildCommand start;
  start.argv = {GOUGE_BINARY, "run", "-q", "-o", (dir / "run").string(), "--set", "cell.particles=480",
                "--threads", "1", "--stop-after-steps", "30"};
  start.output_file = dir / "start.log";
  ASSERT_TRUE(run_child(start).succeeded()) << tail_of_file(start.output_file);

  ChildCommand worker;
  worker.argv = {mpirun->string(), "--allow-run-as-root", "--oversubscribe", "-np", "2", GOUGE_BINARY,
                 "bench", "--worker", "measure", "--worker-dir", (dir / "run").string(), "--threads", "1",
                 "--warmup-steps", "20", "--steps", "50", "--worker-result", (dir / "result.json").string()};
  worker.output_file = dir / "worker.log";
  worker.timeout_s = 120;
  const ChildResult r = run_child(worker);
  ASSERT_TRUE(r.succeeded()) << r.describe() << "\n" << tail_of_file(worker.output_file);
  std::ifstream in(dir / "result.json");
  const ThroughputSample s = sample_from_json(nlohmann::json::parse(in));
  EXPECT_EQ(s.ranks, 2);
  EXPECT_EQ(s.particles, 960);
  EXPECT_EQ(s.steps, 50);
  EXPECT_GT(s.wall_seconds, 0.0);
  EXPECT_DOUBLE_EQ(s.particle_steps_per_second, 960.0 * 50 / s.wall_seconds);
  // CPU of both ranks over 2 x the wall time: in (0, 1] up to clock granularity
  EXPECT_GT(s.cpu_share, 0.0);
  EXPECT_LT(s.cpu_share, 1.2);
  EXPECT_GT(s.peak_rss_bytes, 0);
  // the run went on for warm-up + timed steps: 30 + 20 + 50
  std::ifstream status(dir / "run" / "run_status.json");
  EXPECT_EQ(nlohmann::json::parse(status).at("step").get<std::int64_t>(), 100);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gouge::bench
