// What `gouge` says for a mistake in its command line (README.md, "Errors and exit status"):
// one line on stderr, "gouge <command>: error: ...", ending with where --help is, exit status 2
// for every usage error of every subcommand, the closest command or option to a misspelt one;
// and a configuration value outside its plausible range (exit status 1, one line).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

struct Result {
  int exit_code;
  std::string err;  // stderr only
};

Result gouge(const std::string& args) {
  const std::string cmd = std::string(GOUGE_BINARY) + " " + args + " 2>&1 >/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string err;
  char buf[512];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) err.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err};
}

// A folder of its own per test, removed afterwards.
class CommandLine : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::path(::testing::TempDir()) / (std::string("gouge_cli_") + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

// One line, in the style of the command, with where --help is; exit status 2.
void expect_usage_error(const std::string& args, const std::string& command, const std::string& says) {
  SCOPED_TRACE("gouge " + args);
  const Result r = gouge(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith(command + ": error: "));
  EXPECT_THAT(r.err, AllOf(HasSubstr(says), HasSubstr("; see '" + command + " --help'\n")));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

TEST_F(CommandLine, MisspeltCommandSuggestsTheClosest) {
  expect_usage_error("anaylze run1", "gouge", "'anaylze' is not a gouge command (did you mean analyze?)");
  expect_usage_error("reprot run1", "gouge", "(did you mean report?)");
  expect_usage_error("frobnicate", "gouge", "'frobnicate' is not a gouge command (the commands: run, analyze,");
  expect_usage_error("", "gouge", "a command is required: run, analyze, report");
}

TEST_F(CommandLine, MisspeltOptionSuggestsTheClosest) {
  expect_usage_error("analyze --thresold 0.9Fc " + dir.string(), "gouge analyze",
                     "unknown option --thresold (did you mean --threshold?)");
  expect_usage_error("analyze --thresold=0.9Fc " + dir.string(), "gouge analyze", "(did you mean --threshold?)");
  expect_usage_error("run --threds 2", "gouge run", "unknown option --threds (did you mean --threads?)");
  expect_usage_error("run --xyzzy", "gouge run", "unknown option --xyzzy; see");
  expect_usage_error("report " + dir.string() + " --strain-windw 0.66:0.8", "gouge report",
                     "(did you mean --strain-window?)");
}

TEST_F(CommandLine, StrainWindowMistakesAreOneLine) {
  expect_usage_error("figures " + dir.string() + " --strain-window 0.66-0.8", "gouge figures",
                     "--strain-window '0.66-0.8': expected FROM:TO, e.g. 0.66:0.8");
  expect_usage_error("report " + dir.string() + " --strain-window 0.8:0.66", "gouge report",
                     "--strain-window '0.8:0.66': FROM must not exceed TO");
  expect_usage_error("report " + dir.string() + " --strain-window 0.66:0.8x", "gouge report", "expected FROM:TO");
}

TEST_F(CommandLine, TheSameKindOfMistakeHasTheSameExitStatus) {
  const std::string nowhere = (dir / "nonexist").string();
  // A path that is not there.
  expect_usage_error("analyze " + nowhere, "gouge analyze", nowhere + ": no such run folder or snapshot file");
  expect_usage_error("report " + nowhere, "gouge report", nowhere);
  expect_usage_error("run " + nowhere + ".toml", "gouge run", nowhere + ".toml");
  expect_usage_error("run --resume " + nowhere, "gouge run", nowhere);
  expect_usage_error("campaign " + nowhere + ".toml", "gouge campaign", nowhere + ".toml");
  // A malformed option value.
  expect_usage_error("analyze -t 0.9fc " + nowhere, "gouge analyze", "--threshold: threshold '0.9fc'");
  expect_usage_error("run --threads -2", "gouge run", "--threads");
  expect_usage_error("analyze --lags 3:x " + dir.string(), "gouge analyze", "--lags '3:x'");
  expect_usage_error("export-vtk " + dir.string() + " --steps x", "gouge export-vtk", "--steps: 'x'");
  // Options that do not go together.
  expect_usage_error("analyze -o out " + dir.string(), "gouge analyze", "-o: only with --format");
  expect_usage_error("analyze --format liggghts --contacts 'nowhere_*.dump' --particles p --plate-types 2",
                     "gouge analyze", "no file matches");
  fs::create_directories(dir / "run");
  expect_usage_error("run --resume " + (dir / "run").string() + " --set seed=3", "gouge run",
                     "--set seed with --resume: a resume continues the run as it was set up");
}

TEST_F(CommandLine, ImplausibleValueIsAnInputErrorWithWhatWasMeant) {
  const std::string out = (dir / "out").string();
  const Result r = gouge("run -q -o " + out + " --set loading.normal_stress_pa=15");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, StartsWith("gouge run: error: --set loading.normal_stress_pa=15: loading.normal_stress_pa = 15: "
                                "below the plausible range 1e3 .. 1e10 Pa; did you mean 15e6 (15 MPa)?"));
  EXPECT_THAT(r.err, HasSubstr("--allow-implausible loading.normal_stress_pa"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));

  std::ofstream(dir / "c.toml") << "[psd]\nmean_diameter_m = 500\n";
  const Result file = gouge("run -q -o " + out + " " + (dir / "c.toml").string());
  EXPECT_EQ(file.exit_code, 1) << file.err;
  EXPECT_THAT(file.err, HasSubstr("c.toml:2:1: psd.mean_diameter_m = 500: above the plausible range 1e-6 .. 1 m; "
                                  "did you mean 500e-6 (500 um)?"));
}

TEST_F(CommandLine, AllowImplausibleTakesTheValue) {
  const std::string cmd = std::string(GOUGE_BINARY) +
                          " run --print-default-config --set loading.normal_stress_pa=15"
                          " --allow-implausible loading.normal_stress_pa 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[512];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 0) << out;
  EXPECT_THAT(out, AllOf(HasSubstr("normal_stress_pa = 15.0 "),
                         HasSubstr("allow_implausible = \"loading.normal_stress_pa\"")));
}


// Every --help is wrapped at 100 columns (CLI11 prints each text as one long line), and says
// all of its text: the words of run's description survive the wrapping in order.
TEST(Help, EveryCommandsHelpIsWrappedAtOneHundredColumns) {
  for (const std::string command : {"", "run", "analyze", "report", "export-vtk", "bench", "demo", "campaign",
                                    "convert", "figures"}) {
    const std::string cmd = std::string(GOUGE_BINARY) + " " + command + " --help 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    std::string out;
    char buf[512];
    while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    EXPECT_EQ(pclose(pipe), 0) << command;
    std::istringstream lines(out);
    std::size_t count = 0;
    std::string line;
    for (; std::getline(lines, line); ++count) EXPECT_LE(line.size(), 100u) << "gouge " << command << " --help: " << line;
    EXPECT_GT(count, 3u) << out;
    if (command == "run") {
      std::string words;
      for (std::istringstream w(out); w >> line;) words += line + " ";
      EXPECT_NE(words.find("then shear at a constant plate velocity (the one that gives loading.inertial_number,"),
                std::string::npos)
          << out;
    }
  }
}

}  // namespace
