// The wall_compression run kind (engine/wall_compression_run, model/file_block): its input
// files refused with file:line, the elastic walls and the viscous damping against their
// formulas, and the first 100 000 steps of ESyS-Particle 2.3.5's own uniaxial compression of a
// bonded block (its tutorial's rot_compress; its input files and results are
// tests/data/esys_rot_compress) against ESyS's numbers: the elastic modulus (fit over 10-50 % of
// ESyS's UCS, as ESyS's summary defines it), the stress along the way and the early breaks.
// (The whole run to 4e5 steps, its UCS and broken fractions: docs/bonds-validation.md.)
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "engine/shear_cell_run.h"
#include "engine/simulation.h"
#include "engine/wall_compression_run.h"
#include "io/config_toml.h"
#include "model/file_block.h"
#include "small_run.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;
using testing::fresh_folder;

const fs::path kData = fs::path(GOUGE_SOURCE_DIR) / "tests/data/esys_rot_compress";

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

// A config of kind wall_compression over the given files, walls at y = 0 and 20.
SimulationConfig block_config(const fs::path& particles, const fs::path& bonds,
                              std::vector<std::string> extra = {}) {
  std::vector<std::string> set = {"run.kind=wall_compression",
                                  "compression.particles_file=" + particles.string(),
                                  "compression.bonds_file=" + bonds.string(),
                                  "compression.wall_lo_y_m=0", "compression.wall_hi_y_m=20",
                                  "output.progress=false"};
  set.insert(set.end(), extra.begin(), extra.end());
  return parse_config_text("", "<test>", set);
}

std::string error_of(const SimulationConfig& config) {
  try {
    build_file_block(config);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(WallCompressionInput, BadLinesAreNamedByFileAndLine) {
  const fs::path dir = fresh_folder("block-input");
  fs::create_directories(dir);
  const fs::path good_bonds = dir / "bonds.txt";
  write(good_bonds, "# id1 id2 tag\n1 2 1\n");
  const auto particles = [&](const std::string& text) {
    write(dir / "p.txt", text);
    return block_config(dir / "p.txt", good_bonds);
  };
  EXPECT_NE(error_of(particles("# header\n1 0 5 0 1 0\n2 0 7 0 1\n")).find("p.txt:3: expected 6 fields"), std::string::npos);
  EXPECT_NE(error_of(particles("1 0 5 0 1 0\n2 0 7 0 -1 0\n")).find("p.txt:2: the radius must be > 0"), std::string::npos);
  EXPECT_NE(error_of(particles("1 0 5 0 1 0\n2 0 x 0 1 0\n")).find("p.txt:2: y must be a finite number"), std::string::npos);
  EXPECT_NE(error_of(particles("1 0 5 0 1 0\n1 0 7 0 1 0\n")).find("p.txt:2: particle id 1 appears twice"), std::string::npos);
  EXPECT_NE(error_of(particles("1 0 5 0 1 0\n2 0 25 0 1 0\n")).find("particle 2 (y = 25) is not between the walls"),
            std::string::npos);
  write(dir / "p.txt", "1 0 5 0 1 0\n2 0 7 0 1 0\n");
  write(dir / "b.txt", "1 2 1\n\n2 9 1\n");
  EXPECT_NE(error_of(block_config(dir / "p.txt", dir / "b.txt")).find("b.txt:3: particle id 9 is not in"), std::string::npos);
  write(dir / "b.txt", "1 2 1\n2 1 1\n");
  EXPECT_NE(error_of(block_config(dir / "p.txt", dir / "b.txt")).find("b.txt:2: the bond 2-1 appears twice"), std::string::npos);
  write(dir / "b.txt", "1 2\n");
  EXPECT_NE(error_of(block_config(dir / "p.txt", dir / "b.txt")).find("b.txt:1: expected 3 fields"), std::string::npos);
  EXPECT_NE(error_of(block_config(dir / "none.txt", dir / "b.txt")).find("none.txt: cannot open"), std::string::npos);
  // the configuration: the kind needs the particles, and walls in order
  try {
    parse_config_text("", "<test>", {"run.kind=wall_compression", "compression.wall_hi_y_m=1"});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs compression.particles_file"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// One particle of radius r pressed into a wall by d: F = pi r K d (ESyS's elastic wall), on the
// wall and not on the other; a free particle under damping c alone: v(t) = v0 exp(-c t).
TEST(WallCompressionWalls, ElasticWallAndDampingFollowTheirFormulas) {
  const fs::path dir = fresh_folder("block-wall");
  fs::create_directories(dir);
  write(dir / "p.txt", "7 0 5 0 0.5 0\n");
  write(dir / "b.txt", "");
  const double K = 3e5, c = 50.0, dt = 1e-4;
  SimulationConfig config = block_config(dir / "p.txt", dir / "b.txt",
                                         {"compression.wall_stiffness_modulus_pa=" + std::to_string(K),
                                          "compression.linear_viscosity_per_s=" + std::to_string(c),
                                          "compression.rotational_viscosity_per_s=" + std::to_string(c),
                                          "run.timestep_s=" + std::to_string(dt),
                                          "checks.allow_implausible=run.timestep_s"});
  FileBlock block = build_file_block(config);
  Simulation sim(config, std::move(block.cell));
  const double d = 0.01;
  sim.set_side_walls_y(4.5 + d, 20.0);
  sim.refresh_forces();
  const auto [lo, hi] = sim.side_wall_forces_n();
  EXPECT_NEAR(lo.y, -std::numbers::pi * 0.5 * K * d, 1e-9 * K * d);
  EXPECT_EQ(lo.x, 0.0);
  EXPECT_EQ(hi.y, 0.0);

  sim.set_side_walls_y(0.0, 20.0);
  sim.particles_for_editing().velocity_m_per_s[0] = {1.0, 0.0, 0.0};
  sim.particles_for_editing().angular_velocity_rad_per_s[0] = {0.0, 2.0, 0.0};
  const int steps = 200;  // c t = 1
  for (int k = 0; k < steps; ++k) sim.step();
  const double expected = std::exp(-c * dt * steps);
  EXPECT_NEAR(sim.cell().particles.velocity_m_per_s[0].x, expected, 1e-2 * expected);
  EXPECT_NEAR(sim.cell().particles.angular_velocity_rad_per_s[0].y, 2.0 * expected, 2e-2 * expected);
  fs::remove_all(dir);
}

TEST(WallCompressionWalls, RampedTravelIsEsysWallLoader) {
  CompressionConfig c;
  c.wall_speed_m_per_s = 0.125;
  c.wall_ramp_steps = 50000;
  // ESyS's own walls (esys_timeseries.csv): 1.2375e-8 after 100 steps, 0.0468749375 after 4e5
  EXPECT_NEAR(wall_travel_m(c, 1e-6, 100), 1.2375e-8, 1e-18);
  EXPECT_NEAR(wall_travel_m(c, 1e-6, 400000), 0.0468749375, 1e-10);  // (ESyS prints 10 digits)
}

// The columns of a CSV file by name.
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

double at_step(const std::map<std::string, std::vector<double>>& cols, const std::string& name, double step) {
  const auto& s = cols.at("step");
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s[k] == step) return cols.at(name)[k];
  ADD_FAILURE() << "no row at step " << step;
  return NAN;
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(WallCompressionEsys, ElasticModulusStressAndEarlyBreaksMatchEsysRotCompress) {
  std::ifstream summary_file(kData / "summary.json");
  const nlohmann::json esys = nlohmann::json::parse(summary_file);
  const auto ref = read_csv(kData / "esys_timeseries.csv");
  const double ucs = esys.at("ucs").get<double>();
  const double bonds0 = esys.at("bonds_initial").get<double>();

  const fs::path dir = fresh_folder("esys-rot-compress");
  SimulationConfig config = load_config(fs::path(GOUGE_SOURCE_DIR) / "examples/comparisons/esys_rot_compress.toml",
                                        {"compression.steps=100000", "output.timeseries_every_steps=500",
                                         "output.progress=false"});
  RunControl quiet;
  quiet.progress = false;
  const RunSummary run = start_run(config, dir, quiet);
  ASSERT_EQ(run.state, "finished");
  const auto got = read_csv(dir / "timeseries.csv");

  // the modulus, over the rows with stress 10-50 % of ESyS's UCS (all before ESyS's peak)
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < got.at("step").size(); ++k) {
    const double x = got.at("axial_strain")[k], y = got.at("axial_stress_pa")[k];
    if (y < 0.1 * ucs || y > 0.5 * ucs) continue;
    n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  ASSERT_GE(n, 10);
  const double modulus = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double esys_modulus = esys.at("youngs_modulus_fit_10_50_percent").get<double>();
  EXPECT_LT(relative(modulus, esys_modulus), 0.05) << "E = " << modulus << ", ESyS " << esys_modulus;
  // the stress along the way
  for (double step : {25000.0, 50000.0, 75000.0, 100000.0})
    EXPECT_LT(relative(at_step(got, "axial_stress_pa", step), at_step(ref, "axial_stress", step)), 0.05)
        << "step " << step << ": " << at_step(got, "axial_stress_pa", step) << ", ESyS "
        << at_step(ref, "axial_stress", step);
  // the bonds made across a gap break at once (ESyS's rest length r_i + r_j): 7 by step 500,
  // then a few more before the load is real; within 2 of ESyS's counts
  EXPECT_EQ(at_step(got, "intact_bonds", 0), bonds0);
  for (double step : {500.0, 25000.0, 100000.0})
    EXPECT_LE(std::abs(at_step(got, "intact_bonds", step) - at_step(ref, "intact_bonds", step)), 2.0)
        << "step " << step << ": " << at_step(got, "intact_bonds", step) << " intact, ESyS "
        << at_step(ref, "intact_bonds", step);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gouge
