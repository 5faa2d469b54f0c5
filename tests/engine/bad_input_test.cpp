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

TEST_F(BadConfig, unstable_run_says_what_to_change_and_leaves_no_folder) {
  // A time step of four Rayleigh times: the first impacts overshoot.
  const auto r = run_gouge("run -q -o " + (dir / "out").string() +
                           " --set cell.particles=200 --set cell.length_x_diameters=6"
                           " --set cell.width_y_diameters=4 --set run.timestep_s=1e-6");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("unstable"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run.timestep_safety"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Rayleigh"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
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
