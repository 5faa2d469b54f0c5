// output.snapshot_every_strain: a snapshot at the first step at or after each multiple of the
// strain interval, in place of the step schedule, the same set after a stop and resume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "engine/shear_cell_run.h"
#include "io/snapshot_hdf5.h"
#include "small_run.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

struct Shot {
  std::string name;
  std::int64_t step;
  double strain;
};

std::vector<Shot> snapshots_of(const fs::path& run_dir) {
  std::vector<Shot> out;
  for (const auto& e : fs::directory_iterator(run_dir / "snapshots")) {
    const Snapshot s = read_snapshot_hdf5(e.path());
    out.push_back({e.path().filename().string(), s.step, s.shear_strain});
  }
  std::sort(out.begin(), out.end(), [](const Shot& a, const Shot& b) { return a.step < b.step; });
  return out;
}

// The small cell sheared ten times faster (I = 0.01: strain 0.35 in about 3400 steps). A step
// schedule would add snapshots at other strains if it were not replaced; without one the end of
// the run must still write its snapshot.
SimulationConfig strain_schedule_config(double from_strain, std::int64_t every_steps) {
  SimulationConfig c = testing::small_cell_config(0.35);
  c.loading.inertial_number = 1e-2;
  c.output.snapshot_every_steps = every_steps;
  c.output.snapshot_every_strain = 0.1;
  c.output.snapshot_from_strain = from_strain;
  c.output.snapshot_after_compaction = false;
  return c;
}

// Each periodic snapshot is the first step at or after its multiple of 0.1: at most one step's
// strain increment above it. The last one is the end of the run.
void expect_at_multiples(const std::vector<Shot>& shots, const std::vector<int>& multiples) {
  ASSERT_EQ(shots.size(), multiples.size() + 1);
  const Shot &first = shots.front(), &last = shots.back();
  EXPECT_GE(last.strain, 0.35);
  const double per_step = (last.strain - first.strain) / double(last.step - first.step);
  EXPECT_GT(per_step, 0.0);
  EXPECT_LT(last.strain - per_step * (1.0 - 1e-6), 0.35) << "the end is the first step at run.shear_strain";
  for (std::size_t k = 0; k < multiples.size(); ++k) {
    const double multiple = 0.1 * multiples[k];
    SCOPED_TRACE(shots[k].name);
    EXPECT_GE(shots[k].strain, multiple - 1e-12);
    EXPECT_LT(shots[k].strain - per_step * (1.0 - 1e-6), multiple) << "not the first step after";
  }
}

TEST(SnapshotEveryStrain, one_snapshot_at_the_first_step_after_each_multiple_and_resume_keeps_the_set) {
  const SimulationConfig config = strain_schedule_config(0.0, 1000);
  const auto straight = testing::fresh_folder("strain-straight"), split = testing::fresh_folder("strain-split");
  RunControl quiet;
  quiet.progress = false;
  const RunSummary whole = start_run(config, straight, quiet);
  ASSERT_EQ(whole.state, "finished");
  const auto shots = snapshots_of(straight);
  expect_at_multiples(shots, {1, 2, 3});

  // Stop in compaction, right after the 0.1 snapshot's step, and one step before the 0.2 one.
  auto run_until = [&](std::int64_t step, std::int64_t done) {
    RunControl c = quiet;
    c.stop_after_steps = step - done;
    return done == 0 ? start_run(config, split, c) : resume_run(config, split, c);
  };
  ASSERT_LT(shots[0].step / 3, shots[0].step);
  RunSummary part = run_until(shots[0].step / 3, 0);
  ASSERT_EQ(part.state, "stopped");
  part = run_until(shots[0].step, part.steps);
  ASSERT_EQ(part.steps, shots[0].step);
  part = run_until(shots[1].step - 1, part.steps);
  ASSERT_EQ(part.steps, shots[1].step - 1);
  EXPECT_EQ(resume_run(config, split, quiet).state, "finished");

  const auto resumed = snapshots_of(split);
  ASSERT_EQ(resumed.size(), shots.size());
  for (std::size_t k = 0; k < shots.size(); ++k) {
    EXPECT_EQ(resumed[k].name, shots[k].name);
    EXPECT_EQ(resumed[k].strain, shots[k].strain);
  }
  fs::remove_all(straight);
  fs::remove_all(split);
}

TEST(SnapshotEveryStrain, none_before_snapshot_from_strain_and_one_at_the_end_without_a_step_schedule) {
  const SimulationConfig config = strain_schedule_config(0.15, 0);
  const auto dir = testing::fresh_folder("strain-from");
  RunControl quiet;
  quiet.progress = false;
  ASSERT_EQ(start_run(config, dir, quiet).state, "finished");
  expect_at_multiples(snapshots_of(dir), {2, 3});
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gouge
