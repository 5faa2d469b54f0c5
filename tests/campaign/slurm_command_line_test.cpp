// `gouge campaign` command-line errors of the Slurm mode: each names the option or folder and
// what was expected, with the exit status of README.md (2 usage, 1 input), before anything is
// submitted.
#include <gtest/gtest.h>

#include "../config/temp_folder.h"
#include "campaign_test_support.h"

namespace fs = std::filesystem;
using namespace gouge::test;

namespace {

const std::string quick = (examples_dir / "campaign_quick.toml").string();

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(SlurmCommandLine, ErrorsNameTheOptionAndSubmitNothing) {
  TempFolder tmp;
  const fs::path log = tmp.path() / "log.txt", out = tmp.path() / "out";
  const auto run = [&](std::vector<std::string> args) {
    fs::remove(log);
    return run_gouge(args, log);
  };
  EXPECT_EQ(run({"campaign", quick, "-o", out.string(), "--partition", "short"}), 2);
  EXPECT_TRUE(has(read_text(log), "--partition: only with --scheduler slurm")) << read_text(log);
  EXPECT_EQ(run({"campaign"}), 2);
  EXPECT_TRUE(has(read_text(log), "only --status OUT goes without it")) << read_text(log);
  EXPECT_EQ(run({"campaign", quick, "-o", out.string(), "--scheduler", "pbs"}), 2);
  EXPECT_EQ(run({"campaign", quick, "-o", out.string(), "--scheduler", "slurm", "--time", "2h"}), 1);
  EXPECT_TRUE(has(read_text(log), "--time 2h: expected a Slurm time limit")) << read_text(log);
  EXPECT_EQ(run({"campaign", quick, "-o", out.string(), "--scheduler", "slurm", "--time", "00:02:00"}), 1);
  EXPECT_TRUE(has(read_text(log), "--signal-before-limit 300 s is not shorter than --time 00:02:00")) << read_text(log);
  EXPECT_EQ(run({"campaign", quick, "-o", (tmp.path() / "a b").string(), "--scheduler", "slurm"}), 1);
  EXPECT_TRUE(has(read_text(log), "must have no spaces")) << read_text(log);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(tmp.path() / "a b"));

  // --status of a folder that was never submitted to Slurm says what to use instead.
  fs::create_directories(out);
  EXPECT_EQ(run({"campaign", "--status", out.string()}), 1);
  EXPECT_TRUE(has(read_text(log), "no slurm/submissions.json here")) << read_text(log);
  EXPECT_TRUE(has(read_text(log), "--list")) << read_text(log);
}
