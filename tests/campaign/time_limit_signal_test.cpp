// gouge run on SIGUSR1, the warning Slurm sends before a task's time limit (sbatch --signal):
// it checkpoints and stops as on SIGTERM (exit status 130, state "stopped"), and resumes.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "../config/temp_folder.h"
#include "campaign_test_support.h"

namespace fs = std::filesystem;
using namespace gouge::test;

TEST(TimeLimitSignal, Sigusr1CheckpointsAndStopsTheRun) {
  TempFolder tmp;
  const fs::path dir = tmp.path() / "run", log = tmp.path() / "log.txt";
  // No periodic checkpoint: the one after the signal is what resumes.
  const pid_t run = spawn_gouge(long_tiny_run(dir, 1000000), log);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && read_text(dir / "timeseries.csv").find(",shear,") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(run, SIGUSR1);
  EXPECT_EQ(wait_exit_code(run), 130) << read_text(log);
  const auto status = read_json(dir / "run_status.json");
  EXPECT_EQ(status["state"], "stopped");
  EXPECT_GT(double(status["shear_strain"]), 0.0);
  EXPECT_TRUE(fs::exists(dir / "checkpoint.h5"));
  EXPECT_EQ(run_gouge({"run", "--resume", dir.string(), "--stop-after-steps", "100"}, log), 0) << read_text(log);
}
