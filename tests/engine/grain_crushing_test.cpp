// Single-grain crushing (compression.block = "aggregate_grain"): one aggregate grain between the
// two walls of a wall_compression run. The grain is the shear cell's (the same filler and seed);
// before any break the wall force rises with the closure, and its slope is checked against an
// independent bound (two walls in series with the grain cannot be stiffer than one wall spring
// per contacting particle); the crushing force scales with the bond cohesion (a linear-elastic
// bonded body breaks at a load proportional to the bond strength: F_c(2C) = 2 F_c(C) up to the
// loading's dynamics); the run gives the same bits on 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "engine/shear_cell_run.h"
#include "io/config_toml.h"
#include "model/aggregate_grains.h"
#include "model/file_block.h"
#include "small_run.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;
using testing::fresh_folder;
using testing::read_file;

// A grain of 8 small particles across (d_p = 0.125 mm, d = 1 mm), the walls touching its sphere.
std::vector<std::string> grain_keys(std::vector<std::string> extra = {}) {
  std::vector<std::string> set = {
      "run.kind=wall_compression", "run.threads=1", "seed=2", "compression.block=aggregate_grain",
      "compression.grain_diameter_m=1e-3", "compression.wall_lo_y_m=-0.5e-3", "compression.wall_hi_y_m=0.5e-3",
      "grains.particle_diameter_fraction=0.125", "bonds.cohesion_pa=1e8", "compression.wall_speed_m_per_s=0.2",
      "compression.wall_ramp_steps=1000", "compression.wall_stiffness_modulus_pa=5.5e10",
      "compression.linear_viscosity_per_s=1e6", "compression.rotational_viscosity_per_s=1e6",
      "compression.steps=16000", "output.timeseries_every_steps=50", "output.progress=false"};
  set.insert(set.end(), extra.begin(), extra.end());
  return set;
}

SimulationConfig grain_config(std::vector<std::string> extra = {}) {
  return parse_config_text("", "<test>", grain_keys(std::move(extra)));
}

std::map<std::string, std::vector<double>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string n; std::getline(header, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string v;
    for (std::size_t k = 0; k < names.size() && std::getline(row, v, ','); ++k) cols[names[k]].push_back(std::stod(v));
  }
  return cols;
}

fs::path run_grain(const std::string& name, std::vector<std::string> extra = {}) {
  const fs::path dir = fresh_folder(name);
  RunControl quiet;
  quiet.progress = false;
  const RunSummary run = start_run(grain_config(std::move(extra)), dir, quiet);
  EXPECT_EQ(run.state, "finished");
  return dir;
}

double mean_wall_force(const std::map<std::string, std::vector<double>>& ts, std::size_t k) {
  return 0.5 * (std::abs(ts.at("wall_lo_force_y_n")[k]) + std::abs(ts.at("wall_hi_force_y_n")[k]));
}

// The crushing force as scripts/grain_crushing_study.py defines it: the largest mean wall force
// before the first big drop, the first row below half the largest force before it with a bond
// broken by then (-1: none in the run).
double crushing_force_n(const std::map<std::string, std::vector<double>>& ts) {
  const auto& intact = ts.at("intact_bonds");
  double peak = 0.0;
  for (std::size_t k = 0; k < intact.size(); ++k) {
    const double f = mean_wall_force(ts, k);
    if (f < 0.5 * peak && intact[k] < intact[0]) return peak;
    peak = std::max(peak, f);
  }
  return -1.0;
}

TEST(GrainCrushing, TheGrainIsTheFillersAndTheSectionIsDSquared) {
  const SimulationConfig config = grain_config();
  const FileBlock block = build_file_block(config);
  AggregateOptions options;
  options.particle_diameter_m = 0.125e-3;
  options.diameter_spread = config.grains.particle_diameter_spread;
  options.seed = 2;
  const AggregateFill fill = fill_spherical_grains({Vec3{0.0, 0.0, 0.0}}, {0.5e-3}, options);
  ASSERT_EQ(block.cell.particles.size(), fill.size());
  EXPECT_EQ(block.cell.bonds.size(), fill.bonds.size());
  // 0.7405 (R_eff / r_p)^3 = 0.7405 x 7^3 = 254 on average over the lattice's offset
  EXPECT_NEAR(static_cast<double>(fill.size()), 254.0, 40.0);
  EXPECT_DOUBLE_EQ(block.section_area_m2, 1e-6);
  // a grain wider than the gap, or a grain given files too, is refused
  EXPECT_THROW(grain_config({"compression.grain_diameter_m=1.5e-3"}), Error);
  EXPECT_THROW(grain_config({"compression.particles_file=p.txt"}), Error);
  EXPECT_THROW(parse_config_text("", "<test>", {"run.kind=wall_compression", "compression.block=aggregate_grain",
                                                "compression.wall_hi_y_m=1"}),
               Error);
}

TEST(GrainCrushing, ElasticRiseCohesionScalingAndThreads) {
  const fs::path base = run_grain("grain-c1");
  const auto ts = read_csv(base / "timeseries.csv");
  const auto& intact = ts.at("intact_bonds");
  const auto& closure = ts.at("closure_m");
  ASSERT_GT(intact.size(), 100u);

  // (1) before the first break: once the walls carry load, the force rises with the closure and
  // the secant stiffness is positive; it is bounded by the stiffest path there is, the two wall
  // springs of the particles touching them in series: k <= (pi r K / 2) x (particles touching),
  // with r the largest radius and every particle within r of a wall counted.
  std::size_t first_break = intact.size();
  for (std::size_t k = 0; k < intact.size(); ++k)
    if (intact[k] < intact[0]) {
      first_break = k;
      break;
    }
  ASSERT_GT(first_break, 20u) << "bonds broke at once";
  std::size_t loaded = 0;
  while (loaded < first_break && mean_wall_force(ts, loaded) <= 0.0) ++loaded;
  ASSERT_LT(loaded + 10, first_break) << "the walls never carried the grain before it broke";
  const std::size_t lo = loaded + (first_break - loaded) / 3, hi = first_break - 1;
  EXPECT_GT(mean_wall_force(ts, hi), mean_wall_force(ts, lo));
  const double stiffness = (mean_wall_force(ts, hi) - mean_wall_force(ts, lo)) / (closure[hi] - closure[lo]);
  EXPECT_GT(stiffness, 0.0);
  const FileBlock block = build_file_block(grain_config());
  const auto& ps = block.cell.particles;
  double r_max = 0.0;
  for (std::size_t p = 0; p < ps.size(); ++p) r_max = std::max(r_max, ps.radius_m[p]);
  int touching = 0;
  for (std::size_t p = 0; p < ps.size(); ++p)
    if (ps.position_m[p].y - ps.radius_m[p] < -0.5e-3 + 2.0 * r_max) ++touching;
  const double bound = std::numbers::pi * r_max * 5.5e10 / 2.0 * touching;
  EXPECT_LT(stiffness, bound) << touching << " particles near a wall";

  // (2) the crushing force at twice the cohesion: twice the force, within 20 %
  const double f1 = crushing_force_n(ts);
  ASSERT_GT(f1, 0.0) << "the grain did not crush in the run";
  const fs::path doubled = run_grain("grain-c2", {"bonds.cohesion_pa=2e8", "compression.steps=30000"});
  const double f2 = crushing_force_n(read_csv(doubled / "timeseries.csv"));
  ASSERT_GT(f2, 0.0) << "the grain did not crush at 2 C";
  EXPECT_NEAR(f2 / (2.0 * f1), 1.0, 0.2) << "F_c(C) = " << f1 << " N, F_c(2C) = " << f2 << " N";

  // (3) the same bits on 2 threads
  const fs::path two = run_grain("grain-t2", {"run.threads=2"});
  EXPECT_EQ(read_file(two / "timeseries.csv"), read_file(base / "timeseries.csv"));
  for (const auto& d : {base, doubled, two}) fs::remove_all(d);
}

}  // namespace
}  // namespace gouge
