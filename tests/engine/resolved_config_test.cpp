// RUN_DIR/config.toml holds the values the run derived (time step, shear velocity, ...), each
// checked against what the run's own outputs show; a run resumed or repeated from that file
// gives the same bits; a campaign or bench recognises the folder as the run it asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/snapshot.h"
#include "engine/resolved_config.h"
#include "engine/run_parameters.h"
#include "model/psd.h"
#include "physics/material.h"
#include "engine/shear_cell_run.h"
#include "io/config_toml.h"
#include "io/snapshot_hdf5.h"
#include "io/timeseries_table.h"
#include "small_run.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

// Mean x displacement of the top-plate particles (matched by id, unwrapped across the periodic
// x boundary) from one snapshot to another: the plate moves rigidly.
double top_plate_shift_m(const Snapshot& from, const Snapshot& to) {
  std::map<std::int64_t, double> x_from;
  for (std::size_t k = 0; k < from.particles.size(); ++k)
    if (from.particles.role[k] == Role::top) x_from[from.particles.id[k]] = from.particles.position_m[k].x;
  const double lx = from.box.length().x;
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < to.particles.size(); ++k) {
    if (to.particles.role[k] != Role::top) continue;
    double dx = to.particles.position_m[k].x - x_from.at(to.particles.id[k]);
    dx -= lx * std::round(dx / lx);
    sum += dx;
    ++n;
  }
  return sum / n;
}

std::vector<fs::path> snapshot_files(const fs::path& run_dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(run_dir / "snapshots")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

class ResolvedConfig : public ::testing::Test {
 protected:
  void SetUp() override { quiet.progress = false; }
  void TearDown() override {
    for (const auto& d : folders) fs::remove_all(d);
  }
  fs::path folder(const std::string& name) { return folders.emplace_back(testing::fresh_folder(name)); }
  SimulationConfig config = testing::small_cell_config(0.02);
  RunControl quiet;
  std::vector<fs::path> folders;
};

TEST_F(ResolvedConfig, holds_the_time_step_and_shear_velocity_the_run_used) {
  const fs::path dir = folder("resolved");
  ASSERT_EQ(config.run.timestep_s, 0.0);
  ASSERT_EQ(config.loading.shear_velocity_m_per_s, 0.0);
  ASSERT_EQ(start_run(config, dir, quiet).state, "finished");
  const SimulationConfig stored = parse_config_toml(dir / "config.toml");

  // time_s = step x dt in every row of the time series.
  const TimeseriesTable ts = read_timeseries_csv(dir / "timeseries.csv");
  const double last_step = ts.column("step").back(), last_time = ts.column("time_s").back();
  ASSERT_GT(stored.run.timestep_s, 0.0);
  EXPECT_NEAR(stored.run.timestep_s, last_time / last_step, 1e-9 * stored.run.timestep_s);

  // The top plate's x displacement between two shear snapshots, over their time difference.
  const auto files = snapshot_files(dir);
  ASSERT_GE(files.size(), 3u);
  const Snapshot a = read_snapshot_hdf5(files[1]), b = read_snapshot_hdf5(files.back());
  ASSERT_GT(b.time_s, a.time_s);
  const double velocity = top_plate_shift_m(a, b) / (b.time_s - a.time_s);
  ASSERT_GT(velocity, 0.0);
  EXPECT_NEAR(stored.loading.shear_velocity_m_per_s, velocity, 1e-6 * velocity);

  // The other derived values: the plate particles' size as the snapshot has it, the servo
  // modulus 2 GPa at 15 MPa.
  const auto top = std::find(a.particles.role.begin(), a.particles.role.end(), Role::top);
  ASSERT_NE(top, a.particles.role.end());
  EXPECT_DOUBLE_EQ(stored.plates.particle_diameter_m,
                   2.0 * a.particles.radius_m[std::size_t(top - a.particles.role.begin())]);
  EXPECT_DOUBLE_EQ(stored.loading.servo_layer_modulus_pa, 2e9);  // at 15 MPa
  EXPECT_TRUE(same_run_configuration(config, stored));
}

TEST_F(ResolvedConfig, resume_and_rerun_from_it_give_the_same_bits) {
  const fs::path straight = folder("straight"), split = folder("split"), again = folder("again");
  ASSERT_EQ(start_run(config, straight, quiet).state, "finished");

  // Stopped while compacting: the file has the time step but no shear velocity yet.
  RunControl first = quiet;
  first.stop_after_steps = 300;
  ASSERT_EQ(start_run(config, split, first).state, "stopped");
  const SimulationConfig compacting = parse_config_toml(split / "config.toml");
  EXPECT_GT(compacting.run.timestep_s, 0.0);
  EXPECT_EQ(compacting.loading.shear_velocity_m_per_s, 0.0);
  EXPECT_EQ(resume_run(compacting, split, quiet).state, "finished");
  EXPECT_EQ(testing::read_file(straight / "timeseries.csv"), testing::read_file(split / "timeseries.csv"));
  EXPECT_EQ(testing::read_file(straight / "config.toml"), testing::read_file(split / "config.toml"));

  // A new run from the finished run's config.toml (shear velocity set explicitly).
  const SimulationConfig resolved = parse_config_toml(straight / "config.toml");
  ASSERT_GT(resolved.loading.shear_velocity_m_per_s, 0.0);
  ASSERT_EQ(start_run(resolved, again, quiet).state, "finished");
  EXPECT_EQ(testing::read_file(straight / "timeseries.csv"), testing::read_file(again / "timeseries.csv"));
  EXPECT_EQ(testing::read_file(straight / "config.toml"), testing::read_file(again / "config.toml"));
}

TEST(SameRunConfiguration, ignores_derived_values_only_where_the_configuration_leaves_them_auto) {
  const SimulationConfig given = testing::small_cell_config(0.02);
  SimulationConfig resolved = given;
  resolved.run.timestep_s = 4.2e-8;
  resolved.loading.shear_velocity_m_per_s = 0.31;
  resolved.loading.servo_layer_modulus_pa = 2e9;
  resolved.plates.particle_diameter_m = 5e-4;
  EXPECT_TRUE(same_run_configuration(given, resolved));
  EXPECT_EQ(undo_derived_values(resolved, given).run.timestep_s, 0.0);

  SimulationConfig other_stress = resolved;
  other_stress.loading.normal_stress_pa = 30e6;
  EXPECT_FALSE(same_run_configuration(given, other_stress));

  SimulationConfig given_velocity = given;
  given_velocity.loading.shear_velocity_m_per_s = 0.2;  // set, so it must match
  EXPECT_FALSE(same_run_configuration(given_velocity, resolved));
  resolved.loading.shear_velocity_m_per_s = 0.2;
  EXPECT_TRUE(same_run_configuration(given_velocity, resolved));
}

// The run's derived numbers come from one place: a Simulation runs on derive_run_parameters'
// values, and a Simulation built from the resolved configuration (every derived key written
// out) derives the very same numbers again, bit for bit, for either contact law.
TEST(RunParameters, derived_once_and_the_resolved_configuration_gives_them_again) {
  for (const char* law : {"hertz_mindlin", "linear"}) {
    SCOPED_TRACE(law);
    const SimulationConfig given = parse_config_text("", "<test>", {"cell.particles=400", "cell.length_x_diameters=8",
                                             "cell.width_y_diameters=5", std::string("contact.model=") + law});
    const auto diameters = sample_diameters(given.psd, given.cell.particles, given.seed);
    const ShearCell cell = build_shear_cell(given, diameters, psd_mean_diameter(given.psd));
    const RunParameters p = derive_run_parameters(given, cell);
    const Simulation sim(given, cell);
    EXPECT_EQ(sim.dt_s(), p.dt_s);
    EXPECT_EQ(sim.servo().target_force_n, p.servo.target_force_n);
    EXPECT_EQ(sim.servo().time_constant_s, p.servo.time_constant_s);
    EXPECT_EQ(sim.walls().law.index(), p.wall_law.index());
    // independent checks of two of them: the servo's target force is sigma_n * Lx * Ly, and the
    // Hertz time step is the safety factor times the Rayleigh time of the smallest grain
    EXPECT_DOUBLE_EQ(p.servo.target_force_n,
                     given.loading.normal_stress_pa * cell.box.length().x * cell.box.length().y);
    if (std::string(law) == "hertz_mindlin") {
      double r_min = 1.0;
      for (std::size_t k = 0; k < cell.gouge_count; ++k) r_min = std::min(r_min, cell.particles.radius_m[k]);
      EXPECT_DOUBLE_EQ(p.dt_s, given.run.timestep_safety *
                                   physics::rayleigh_time_s(r_min, given.material.density_kg_m3,
                                                            given.material.shear_modulus_pa,
                                                            given.material.poisson_ratio));
    }
    const SimulationConfig resolved = resolved_config(given, sim);
    EXPECT_EQ(resolved.run.timestep_s, p.dt_s);
    EXPECT_EQ(resolved.loading.servo_layer_modulus_pa, p.servo_layer_modulus_pa);
    const RunParameters again = derive_run_parameters(resolved, cell);
    EXPECT_EQ(again.dt_s, p.dt_s);
    EXPECT_EQ(again.servo_layer_modulus_pa, p.servo_layer_modulus_pa);
    EXPECT_EQ(again.servo.layer_modulus_times_area_n, p.servo.layer_modulus_times_area_n);
    EXPECT_EQ(again.servo.time_constant_s, p.servo.time_constant_s);
    EXPECT_EQ(again.ghost_reach_m, p.ghost_reach_m);
    if (const auto* linear = std::get_if<LinearSpringDashpotLaw>(&p.law)) {
      const auto* linear_again = std::get_if<LinearSpringDashpotLaw>(&again.law);
      ASSERT_NE(linear_again, nullptr);
      EXPECT_EQ(linear_again->params.normal_stiffness_n_per_m, linear->params.normal_stiffness_n_per_m);
    }
  }
}

}  // namespace
}  // namespace gouge
