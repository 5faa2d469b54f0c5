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
