// In shear the mean normal stress on both plates is off the target by what the proportional
// servo lags behind the dilation, the layer shears at the inertial number asked for (computed
// from the measured strain rate, thickness and grain sizes) and its friction is in the band of
// sheared sphere packings.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "engine/shear_cell_run.h"
#include "io/snapshot_hdf5.h"
#include "io/timeseries_csv.h"
#include "small_run.h"

namespace gouge {
namespace {

struct Column {
  std::vector<double> values;
};

// Reads timeseries.csv into named columns (shear rows only, strain above `from_strain`).
std::map<std::string, std::vector<double>> shear_rows(const std::filesystem::path& csv, double from_strain) {
  std::istringstream in(testing::read_file(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  EXPECT_EQ(names, timeseries_columns());
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream r(line); std::getline(r, line, ',');) cells.push_back(line);
    if (cells.size() != names.size() || cells[2] != "shear" || std::stod(cells[3]) < from_strain) continue;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (k != 2) out[names[k]].push_back(std::stod(cells[k]));
  }
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / v.size();
}

// The mean grain diameter of a snapshot's gouge particles.
double mean_gouge_diameter(const Snapshot& s) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t p = 0; p < s.particles.radius_m.size(); ++p)
    if (s.particles.role[p] == Role::gouge) {
      sum += 2.0 * s.particles.radius_m[p];
      ++count;
    }
  return sum / count;
}

TEST(SteadyShear, mean_normal_stress_is_off_the_target_by_the_lag_of_the_proportional_servo) {
  SimulationConfig config = testing::small_cell_config(0.25);
  const auto dir = testing::fresh_folder("shear");
  RunControl quiet;
  quiet.progress = false;
  ASSERT_EQ(start_run(config, dir, quiet).state, "finished");
  auto rows = shear_rows(dir / "timeseries.csv", 0.1);
  ASSERT_GT(rows["step"].size(), 20u);
  const double target = config.loading.normal_stress_pa;
  // The servo moves the plate at v = (F - F_target) H / (M A tau), so while the layer dilates
  // at the mean rate v the stress stays above the target by v M tau / H (the default M is
  // 2 GPa at 15 MPa, tau 1000 steps). The dilation rate and the step come from the rows; this
  // small cell is still dilating at strain 0.1-0.25 (by about 4 % of the target).
  ASSERT_EQ(config.loading.servo_layer_modulus_pa, 0.0);
  ASSERT_EQ(target, 15e6);
  const auto& time = rows["time_s"];
  const auto& thickness = rows["thickness_m"];
  const double dt = (time.back() - time.front()) / (rows["step"].back() - rows["step"].front());
  const double dilation_rate =
      (thickness.back() - thickness.front()) / (time.back() - time.front());
  const double lag = dilation_rate * 2e9 * config.loading.servo_time_constant_steps * dt /
                     mean(thickness) / target;
  // (v is g (F - F_target) at every step, so the two means agree up to the sampling of the
  // rows; a gain off by 2 halves the offset.)
  EXPECT_NEAR(mean(rows["normal_stress_top_pa"]) / target - 1.0, lag, 0.003);
  EXPECT_NEAR(mean(rows["normal_stress_bottom_pa"]) / target - 1.0, lag, 0.003);
  EXPECT_LT(std::abs(lag), 0.1);  // (how much this small cell still dilates depends on the realisation)

  // I = gamma_dot d sqrt(rho / sigma_n) from what the run measured: the strain is the plate's
  // x travel over the thickness H0 at the start of shear (the first shear row, at a strain
  // under 1e-3: within 1e-4 of H0), so the plate speed is H0 d(strain)/dt and gamma_dot is that
  // over the current thickness; d is the mean diameter of the grains in a snapshot.
  const auto all = shear_rows(dir / "timeseries.csv", 0.0);
  ASSERT_LT(all.at("shear_strain").front(), 1e-3) << "a row at the start of shear gives H0";
  const double h0 = all.at("thickness_m").front();
  std::vector<std::filesystem::path> snaps;
  for (const auto& e : std::filesystem::directory_iterator(dir / "snapshots")) snaps.push_back(e.path());
  ASSERT_FALSE(snaps.empty());
  const double d = mean_gouge_diameter(read_snapshot_hdf5(snaps.front()));
  const double root = std::sqrt(config.material.density_kg_m3 / target);
  const auto& strain = rows["shear_strain"];
  std::vector<double> measured;
  for (std::size_t k = 1; k + 1 < strain.size(); ++k) {
    const double speed = h0 * (strain[k + 1] - strain[k - 1]) / (time[k + 1] - time[k - 1]);
    measured.push_back(speed / thickness[k] * d * root);
    EXPECT_NEAR(rows["inertial_number"][k] / measured.back(), 1.0, 0.01) << "row " << k;
  }
  // the layer dilates a little during shear: the inertial number drifts by its strain
  EXPECT_NEAR(mean(measured) / config.loading.inertial_number, 1.0, 0.03);

  // Steady friction of a sheared layer of frictional spheres (mu = 0.5) at low I: about 0.35
  // (0.365 in the default cell); a factor-2 error in either stress leaves this band.
  const double mu_top = mean(rows["friction_top"]), mu_bottom = mean(rows["friction_bottom"]);
  EXPECT_GT(mu_top, 0.25);
  EXPECT_LT(mu_top, 0.45);
  EXPECT_NEAR(mu_top, mu_bottom, 0.05);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gouge

namespace gouge {
namespace {

TEST(PeriodicY, a_cell_periodic_in_y_shears_with_no_side_wall_contacts) {
  SimulationConfig config = testing::small_cell_config(0.02);
  config.cell.periodic_y = true;
  const auto dir = testing::fresh_folder("periodic-y");
  RunControl quiet;
  quiet.progress = false;
  ASSERT_EQ(start_run(config, dir, quiet).state, "finished");
  std::vector<std::filesystem::path> snaps;
  for (const auto& e : std::filesystem::directory_iterator(dir / "snapshots")) snaps.push_back(e.path());
  ASSERT_FALSE(snaps.empty());
  std::sort(snaps.begin(), snaps.end());
  const Snapshot s = read_snapshot_hdf5(snaps.back());
  EXPECT_TRUE(s.box.periodic[1]);
  for (std::int64_t j : s.contacts.id_j) EXPECT_GE(j, 0) << "no side-wall contacts when y is periodic";
  const double ly = s.box.length().y;
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    // minimum image across y as well: no branch longer than half the box
    EXPECT_LE(std::abs(s.contacts.branch_m[k].y), 0.5 * ly);
  }
  for (const auto& x : s.particles.position_m) {
    EXPECT_GE(x.y, 0.0);
    EXPECT_LT(x.y, ly);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gouge
