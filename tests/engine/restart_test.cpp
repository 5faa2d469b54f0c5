// A run stopped at a checkpoint and resumed gives the same bits as one that never stopped;
// the same bits at 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include "engine/checkpoint.h"
#include "engine/shear_cell_run.h"
#include "io/snapshot_hdf5.h"
#include "small_run.h"

namespace gouge {
namespace {

void expect_same_particles(const std::filesystem::path& a, const std::filesystem::path& b) {
  const ShearCell ca = read_checkpoint_cell(a), cb = read_checkpoint_cell(b);
  ASSERT_EQ(ca.particles.size(), cb.particles.size());
  for (std::size_t k = 0; k < ca.particles.size(); ++k) {
    ASSERT_EQ(ca.particles.position_m[k], cb.particles.position_m[k]) << "particle " << k;
    ASSERT_EQ(ca.particles.velocity_m_per_s[k], cb.particles.velocity_m_per_s[k]) << "particle " << k;
    ASSERT_EQ(ca.particles.angular_velocity_rad_per_s[k], cb.particles.angular_velocity_rad_per_s[k]);
  }
}

TEST(Restart, resumed_run_is_bit_identical_to_the_uninterrupted_run) {
  const SimulationConfig config = testing::small_cell_config(0.03);
  const auto straight = testing::fresh_folder("straight"), split = testing::fresh_folder("split");
  RunControl quiet;
  quiet.progress = false;
  const RunSummary whole = start_run(config, straight, quiet);
  ASSERT_EQ(whole.state, "finished");
  // Stop in the middle of the shear stage (and once during compaction), then resume.
  RunControl first = quiet;
  first.stop_after_steps = whole.steps / 3;
  ASSERT_EQ(start_run(config, split, first).state, "stopped");
  RunControl second = quiet;
  second.stop_after_steps = whole.steps / 2;
  ASSERT_EQ(resume_run(config, split, second).state, "stopped");
  const RunSummary rest = resume_run(config, split, quiet);
  EXPECT_EQ(rest.state, "finished");
  EXPECT_EQ(rest.steps, whole.steps);
  expect_same_particles(straight / "checkpoint.h5", split / "checkpoint.h5");
  EXPECT_EQ(testing::read_file(straight / "timeseries.csv"), testing::read_file(split / "timeseries.csv"));
  std::filesystem::remove_all(straight);
  std::filesystem::remove_all(split);
}

// The stepping rate of a call leaves out its first untimed_steps (a benchmark's warm-up) and
// the closing checkpoint; the steps themselves are the same.
TEST(RunTiming, stepping_rate_counts_the_steps_after_the_untimed_ones) {
  const SimulationConfig config = testing::small_cell_config(0.03);
  const auto plain = testing::fresh_folder("rate_plain"), timed = testing::fresh_folder("rate_timed");
  RunControl control;
  control.progress = false;
  control.stop_after_steps = 60;
  const RunSummary a = start_run(config, plain, control);
  EXPECT_EQ(a.timed_steps, 60);
  control.untimed_steps = 20;
  const RunSummary b = start_run(config, timed, control);
  ASSERT_EQ(b.state, "stopped");
  EXPECT_EQ(b.steps, 60);
  EXPECT_EQ(b.timed_steps, 40);
  EXPECT_GT(b.timed_seconds, 0.0);
  EXPECT_LT(b.timed_seconds, b.wall_seconds);  // (the warm-up and the checkpoint are outside)
  EXPECT_DOUBLE_EQ(b.particle_steps_per_second, 40.0 * static_cast<double>(b.particles) / b.timed_seconds);
  expect_same_particles(plain / "checkpoint.h5", timed / "checkpoint.h5");
  // a call that stops within its untimed steps has no rate
  control.stop_after_steps = 10;
  const RunSummary c = resume_run(config, timed, control);
  EXPECT_EQ(c.steps, 70);
  EXPECT_EQ(c.timed_steps, 0);
  EXPECT_EQ(c.particle_steps_per_second, 0.0);
  std::filesystem::remove_all(plain);
  std::filesystem::remove_all(timed);
}

TEST(Determinism, whole_run_gives_the_same_bits_at_one_and_two_threads) {
  const SimulationConfig config = testing::small_cell_config(0.01);
  const auto one = testing::fresh_folder("t1"), two = testing::fresh_folder("t2");
  RunControl quiet;
  quiet.progress = false;
  omp_set_num_threads(1);
  start_run(config, one, quiet);
  omp_set_num_threads(2);
  start_run(config, two, quiet);
  omp_set_num_threads(omp_get_num_procs());
  expect_same_particles(one / "checkpoint.h5", two / "checkpoint.h5");
  EXPECT_EQ(testing::read_file(one / "timeseries.csv"), testing::read_file(two / "timeseries.csv"));
  std::filesystem::remove_all(one);
  std::filesystem::remove_all(two);
}

}  // namespace
}  // namespace gouge
