// Bad configurations stop `gouge run` with an error naming the key (and file, line), and no
// run folder is left behind; an unstable run says what to change.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gouge_command.h"
#include "small_run.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

using testing::CommandResult;
using testing::run_gouge;

class BadConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = testing::fresh_folder("bad");
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  CommandResult run_with(const std::string& toml) {
    std::ofstream(dir / "c.toml") << toml;
    return run_gouge("run -q " + (dir / "c.toml").string() + " -o " + (dir / "out").string());
  }
  fs::path dir;
};

TEST_F(BadConfig, unknown_key_is_named_with_file_and_line) {
  const auto r = run_with("[material]\ndensity_kg_m3 = 2650\nfrictoin = 0.4\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("frictoin"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("c.toml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("friction"), std::string::npos) << "suggests the closest key: " << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(BadConfig, negative_diameter_is_refused) {
  const auto r = run_with("[psd]\nmean_diameter_m = -5e-4\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("psd.mean_diameter_m"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(BadConfig, friction_as_a_string_is_a_type_error) {
  const auto r = run_with("[material]\nfriction = \"high\"\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("material.friction"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("string"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(BadConfig, missing_config_and_missing_psd_file_are_named) {
  auto r = run_gouge("run -q " + (dir / "nope.toml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);  // a path on the command line that is not there: a usage error
  EXPECT_NE(r.output.find("nope.toml"), std::string::npos) << r.output;
  r = run_with("[psd]\nkind = \"file\"\nfile = \"diameters.txt\"\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("diameters.txt"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(BadConfig, unstable_time_step_is_refused_with_what_to_change_and_leaves_no_folder) {
  // A time step of four Rayleigh times (the first impacts would overshoot) is refused before
  // the run is built; one just below the limit is taken.
  const auto r = run_gouge("run -q -o " + (dir / "out").string() +
                           " --set cell.particles=200 --set cell.length_x_diameters=6"
                           " --set cell.width_y_diameters=4 --set run.timestep_s=1e-6");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("unstable"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run.timestep_safety"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Rayleigh"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stable limit"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // The limit is the Rayleigh time pi r sqrt(rho / G) / (0.1631 nu + 0.8766) of the smallest
  // particle: for d = 500 +- 44 um truncated at 2 sigma, r_min >= 206 um gives 2.448e-7 s, and
  // r_min < r_mean = 250 um gives less than 2.971e-7 s. So 2.4e-7 runs and 3.0e-7 is refused.
  const std::string cell = " --set cell.particles=200 --set cell.length_x_diameters=6 --set cell.width_y_diameters=4";
  EXPECT_EQ(run_gouge("run -q -o " + (dir / "below").string() + cell + " --set run.timestep_s=2.4e-7 --stop-after-steps 10").exit_code, 0);
  EXPECT_EQ(run_gouge("run -q -o " + (dir / "above").string() + cell + " --set run.timestep_s=3.0e-7 --stop-after-steps 10").exit_code, 1);
}

TEST_F(BadConfig, a_cell_too_big_for_the_memory_is_refused_with_the_estimate) {
  for (const std::string set : {"cell.particles=10000000000", "cell.particles=2147483648"}) {
    const auto r = run_gouge("run -q -o " + (dir / "out").string() + " --set " + set);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("would need about"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("this machine has"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

TEST_F(BadConfig, existing_run_folder_is_not_overwritten) {
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "keep.txt") << "x";
  const auto r = run_gouge("run -q -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "keep.txt"));
}

}  // namespace
}  // namespace gouge
