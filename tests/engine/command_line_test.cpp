// What `gouge` says and returns for a bad command line, and what `gouge run --resume` prints
// for a finished run: one error style ("gouge <command>: error: ..."), the documented exit
// codes (README.md: 0 done, 1 input/runtime error, 2 usage error, 130 interrupted).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "gouge_command.h"
#include "small_run.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;
using testing::run_gouge;

TEST(CommandLine, negative_thread_count_is_a_usage_error_naming_the_option) {
  const auto r = run_gouge("run -q --threads -2 -o " + testing::fresh_folder("threads").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("gouge run: error: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
}

TEST(CommandLine, missing_folder_unknown_option_and_unknown_command_are_usage_errors) {
  const std::string nowhere = testing::fresh_folder("nowhere").string();
  auto r = run_gouge("report " + nowhere);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("gouge report: error: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find(nowhere), std::string::npos) << r.output;

  r = run_gouge("run --no-such-option");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("gouge run: error: ", 0), 0u) << r.output;

  r = run_gouge("frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("gouge: error: ", 0), 0u) << r.output;
}

TEST(CommandLine, input_error_is_exit_1_in_the_same_style_and_help_is_exit_0) {
  auto r = run_gouge("run -q --set material.frictoin=0.4 -o " + testing::fresh_folder("bad").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(r.output.rfind("gouge run: error: ", 0), 0u) << r.output;
  r = run_gouge("run --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
}

TEST(CommandLine, resume_of_a_finished_run_prints_its_real_strain) {
  const fs::path dir = testing::fresh_folder("resume-finished");
  const std::string cell =
      " --set cell.particles=400 --set cell.length_x_diameters=8 --set cell.width_y_diameters=5"
      " --set run.shear_strain=0.02 --set output.snapshot_every_steps=0"
      " --set output.checkpoint_every_steps=0 --set loading.approach_velocity_m_per_s=10";
  ASSERT_EQ(run_gouge("run -q" + cell + " -o " + dir.string()).exit_code, 0);
  std::ifstream in(dir / "run_status.json");
  const double strain = nlohmann::json::parse(in).at("shear_strain").get<double>();
  ASSERT_GE(strain, 0.02);

  const auto r = run_gouge("run -q --resume " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(fmt::format("shear_strain={:.4f}", strain)), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gouge

namespace gouge {
namespace {

// GOUGE_KERNEL picks the lane kernels' instruction set; a name gouge does not know is an error
// that says what is expected, never a silent fallback.
TEST(CommandLine, lane_kernels_are_named_in_the_version_and_a_wrong_choice_is_an_error) {
  const auto version = testing::run_gouge("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("lane kernels: "), std::string::npos) << version.output;
  ::setenv("GOUGE_KERNEL", "scalar", 1);  // (the children inherit it)
  const auto scalar = testing::run_gouge("--version");
  ::setenv("GOUGE_KERNEL", "sse9", 1);
  const auto wrong = testing::run_gouge("--version");
  ::unsetenv("GOUGE_KERNEL");
  EXPECT_NE(scalar.output.find("lane kernels: scalar"), std::string::npos) << scalar.output;
  EXPECT_EQ(wrong.exit_code, 1) << wrong.output;
  EXPECT_NE(wrong.output.find("GOUGE_KERNEL=sse9"), std::string::npos) << wrong.output;
  EXPECT_NE(wrong.output.find("expected scalar, portable, avx2 or avx512"), std::string::npos) << wrong.output;
}

}  // namespace
}  // namespace gouge
