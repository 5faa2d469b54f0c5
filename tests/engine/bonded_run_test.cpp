// A run of breakable grains writes every break to RUN_DIR/bond_breaks.h5 and the bond counts to
// timeseries.csv (the two must agree), and a run stopped and resumed while bonds break gives the
// same time series and the same break file as one that never stopped.
#include <gtest/gtest.h>

#include <sstream>

#include "engine/shear_cell_run.h"
#include "io/bond_breaks_hdf5.h"
#include "io/config_toml.h"
#include "io/timeseries_table.h"
#include "small_run.h"

namespace gouge {
namespace {

// Twelve weak aggregates close to the plates: the first bonds break within a few thousand steps.
SimulationConfig weak_aggregates() {
  return parse_config_text("", "<test>",
                           {"grains.kind=aggregate", "cell.particles=12", "cell.length_x_diameters=5",
                            "cell.width_y_diameters=4", "cell.initial_solid_fraction=0.5", "bonds.cohesion_pa=1e4",
                            "output.checkpoint_every_steps=4000", "output.timeseries_every_steps=500",
                            "output.progress=false"});
}

void expect_same_breaks(const std::vector<BondBreakRecord>& a, const std::vector<BondBreakRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].step, b[k].step);
    EXPECT_EQ(a[k].id_i, b[k].id_i);
    EXPECT_EQ(a[k].id_j, b[k].id_j);
    EXPECT_EQ(a[k].shear_force_n, b[k].shear_force_n);
    EXPECT_EQ(a[k].shear_strain, b[k].shear_strain);
  }
}

TEST(BondedRun, breaks_are_recorded_counted_and_resumed_with_the_same_bits) {
  const SimulationConfig config = weak_aggregates();
  const auto straight = testing::fresh_folder("bonded_straight"), split = testing::fresh_folder("bonded_split");
  RunControl control;
  control.progress = false;
  control.stop_after_steps = 16000;
  ASSERT_EQ(start_run(config, straight, control).state, "stopped");
  const auto breaks = read_bond_breaks(straight / "bond_breaks.h5");
  ASSERT_GT(breaks.size(), 0u);
  // in the order of the steps, each with its term, after the step it happened in
  for (std::size_t k = 1; k < breaks.size(); ++k) EXPECT_LE(breaks[k - 1].step, breaks[k].step);
  // the time series counts the same breaks: at each row, those up to its step
  const TimeseriesTable series = read_timeseries_csv(straight / "timeseries.csv");
  const auto& step = series.column("step");
  const auto& intact = series.column("intact_bonds");
  const auto& tension = series.column("broken_bonds_tension");
  const auto& shear = series.column("broken_bonds_shear");
  const double bonds_at_start = intact.front() + tension.front() + shear.front();
  for (std::size_t r = 0; r < step.size(); ++r) {
    std::int64_t t = 0, s = 0;
    for (const auto& b : breaks)
      if (static_cast<double>(b.step) <= step[r]) (b.mode == 1 ? t : s) += 1;
    EXPECT_EQ(tension[r], static_cast<double>(t)) << "row " << r;
    EXPECT_EQ(shear[r], static_cast<double>(s)) << "row " << r;
    EXPECT_EQ(intact[r] + tension[r] + shear[r], bonds_at_start) << "row " << r;
  }
  // some break before the split below, some after
  ASSERT_LT(breaks.front().step, 8000);
  ASSERT_GT(breaks.back().step, 8000);

  control.stop_after_steps = 8000;
  ASSERT_EQ(start_run(config, split, control).state, "stopped");
  ASSERT_EQ(resume_run(config, split, control).state, "stopped");
  EXPECT_EQ(testing::read_file(straight / "timeseries.csv"), testing::read_file(split / "timeseries.csv"));
  expect_same_breaks(breaks, read_bond_breaks(split / "bond_breaks.h5"));
  std::filesystem::remove_all(straight);
  std::filesystem::remove_all(split);
}

}  // namespace
}  // namespace gouge
