// The sbatch script of a Slurm campaign, run by bash here as Slurm would run one array task
// (its SLURM_ARRAY_* variables set), with a stand-in for gouge that writes down its arguments
// and signals: the task runs its own run's command, passes Slurm's time-limit warning (SIGUSR1)
// and scancel's SIGTERM on, and records how it ended. Plus the #SBATCH lines and the quoting,
// checked against what bash itself reads back.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "../config/temp_folder.h"
#include "campaign/slurm_record.h"
#include "campaign/slurm_script.h"
#include "campaign_test_support.h"
#include "core/child_process.h"

namespace fs = std::filesystem;
using namespace gouge::campaign;
using gouge::test::read_text;
using gouge::test::TempFolder;

namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A stand-in for gouge: its arguments one a line, OMP_NUM_THREADS, and (mode "wait") the
// signal that stopped it, exiting 130 as gouge run does after its checkpoint.
const char* stub_program = R"(#!/bin/bash
printf '%s\n' "$@" > "$STUB_DIR/args.txt"
echo "$OMP_NUM_THREADS" > "$STUB_DIR/threads.txt"
case "$STUB_MODE" in
  fail) exit 3 ;;
  wait)
    trap 'echo USR1 > "$STUB_DIR/signal.txt"; exit 130' USR1
    trap 'echo TERM > "$STUB_DIR/signal.txt"; exit 130' TERM
    touch "$STUB_DIR/ready"
    while :; do sleep 0.02; done ;;
esac
exit 0
)";

struct Task {
  gouge::ChildResult result;
  std::string args, threads, signal;
  std::optional<TaskRecord> record;
};

class ArrayScriptRun : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path stub = tmp.write("gouge_stub.sh", stub_program);
    fs::permissions(stub, fs::perms::owner_all);
    script.job_name = "gouge-test";
    script.program = stub;
    script.folder = tmp.path() / "campaign";
    script.threads = 3;
    script.tasks = {{0, "first", {"run", "a.toml", "-o", "x"}},
                    {2, "odd", {"run", "b c.toml", "--set", "it's=$HOME `x`", "--threads", "3"}}};
    script_file = tmp.write("array.sh", array_script_text(script));
  }

  // Runs array task `index` as Slurm would; `signal` is sent once the stand-in waits for it.
  Task run_task(int index, const std::string& mode, int signal = 0) {
    gouge::ChildCommand c;
    c.argv = {"bash", script_file.string()};
    c.environment = {"SLURM_ARRAY_TASK_ID=" + std::to_string(index), "SLURM_ARRAY_JOB_ID=77",
                     "STUB_DIR=" + tmp.path().string(), "STUB_MODE=" + mode};
    c.output_file = tmp.path() / "task.out";
    c.timeout_s = 30;
    fs::remove(tmp.path() / "ready");
    auto child = gouge::ChildProcess::start(c);
    if (signal != 0) {
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (!fs::exists(tmp.path() / "ready") && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      ::kill(child.pid(), signal);
    }
    Task t;
    t.result = child.wait();
    t.args = read_text(tmp.path() / "args.txt");
    t.threads = read_text(tmp.path() / "threads.txt");
    t.signal = read_text(tmp.path() / "signal.txt");
    const std::string run = index == 0 ? "first" : "odd";
    t.record = read_task_record(script.folder, run);
    return t;
  }

  TempFolder tmp;
  ArrayScript script;
  fs::path script_file;
};

}  // namespace

TEST_F(ArrayScriptRun, EachTaskRunsItsOwnRunAndRecordsItsEnd) {
  Task t = run_task(2, "ok");
  EXPECT_EQ(t.result.exit_code, 0) << read_text(tmp.path() / "task.out");
  EXPECT_EQ(t.args, "run\nb c.toml\n--set\nit's=$HOME `x`\n--threads\n3\n");
  EXPECT_EQ(t.threads, "3\n");
  ASSERT_TRUE(t.record);
  EXPECT_EQ(t.record->task, "77_2");
  EXPECT_EQ(t.record->state, "ended");
  EXPECT_EQ(t.record->exit_code, 0);
  EXPECT_TRUE(has(read_text(script.folder / "logs" / "odd.log"), "Slurm task 77_2 on "));

  t = run_task(0, "fail");
  EXPECT_EQ(t.result.exit_code, 3);
  EXPECT_EQ(t.args, "run\na.toml\n-o\nx\n");
  ASSERT_TRUE(t.record);
  EXPECT_EQ(t.record->task, "77_0");
  EXPECT_EQ(t.record->exit_code, 3);

  t = run_task(1, "ok");  // no run has index 1
  EXPECT_EQ(t.result.exit_code, 2);
  EXPECT_TRUE(has(read_text(tmp.path() / "task.out"), "no run for array task 1"));
}

TEST_F(ArrayScriptRun, TheTimeLimitWarningStopsTheRunAndTheTaskEndsCleanly) {
  const Task t = run_task(0, "wait", SIGUSR1);
  EXPECT_EQ(t.signal, "USR1\n");
  EXPECT_EQ(t.result.exit_code, 0) << read_text(tmp.path() / "task.out");
  ASSERT_TRUE(t.record);
  EXPECT_EQ(t.record->state, "stopped before the time limit");
  EXPECT_EQ(t.record->exit_code, 0);
}

TEST_F(ArrayScriptRun, ScancelsSigtermReachesTheRunAndIsRecorded) {
  const Task t = run_task(0, "wait", SIGTERM);
  EXPECT_EQ(t.signal, "TERM\n");
  EXPECT_EQ(t.result.exit_code, 130);
  ASSERT_TRUE(t.record);
  EXPECT_EQ(t.record->state, "terminated");
  EXPECT_EQ(t.record->exit_code, 130);
}

TEST(SlurmScript, DirectivesAndLauncher) {
  ArrayScript a;
  a.job_name = "gouge-c";
  a.program = "/opt/gouge/bin/gouge";
  a.folder = "/scratch/c";
  a.threads = 4;
  a.max_running = 1;
  a.tasks = {{0, "a", {"run"}}, {2, "b", {"run"}}};
  a.slurm.partition = "short";
  a.slurm.time_limit = "01:00:00";
  a.slurm.account = "geo";
  a.slurm.sbatch_args = {"--mem=4G"};
  a.slurm.signal_before_limit_s = 120;
  std::string s = array_script_text(a);
  for (const char* line : {"#SBATCH --array=0,2%1\n", "#SBATCH --ntasks=1\n", "#SBATCH --cpus-per-task=4\n",
                           "#SBATCH --signal=B:USR1@120\n", "#SBATCH --partition=short\n",
                           "#SBATCH --time=01:00:00\n", "#SBATCH --account=geo\n", "#SBATCH --mem=4G\n",
                           "#SBATCH --output=/scratch/c/slurm/task_%A_%a.out\n", "export OMP_NUM_THREADS=4\n",
                           "\n\"$gouge\" \"${args[@]}\" >> \"$log\" 2>&1 &\n"})
    EXPECT_TRUE(has(s, line)) << line << "\n" << s;
  a.slurm.ranks = 8;
  s = array_script_text(a);
  EXPECT_TRUE(has(s, "#SBATCH --ntasks=8\n")) << s;
  EXPECT_TRUE(has(s, "\nsrun --mpi=pmix -n 8 --cpus-per-task=4 \"$gouge\" \"${args[@]}\"")) << s;

  const std::string chain = follow_up_script_text(a, "4242", {"campaign", "/c/f.toml", "--chain", "0"});
  EXPECT_TRUE(has(chain, "#SBATCH --dependency=afterany:4242\n")) << chain;
  EXPECT_TRUE(has(chain, "\nexec /opt/gouge/bin/gouge campaign /c/f.toml --chain 0\n")) << chain;
  EXPECT_TRUE(has(chain, "#SBATCH --partition=short\n")) << chain;
}

TEST(SlurmScript, ArrayIndicesAndQuoting) {
  EXPECT_EQ(array_indices_text({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
  EXPECT_EQ(array_indices_text({3}), "3");
  EXPECT_EQ(shell_quoted("run.shear_strain=0.05"), "run.shear_strain=0.05");
  // bash reads every quoted word back as it was.
  for (const std::string word : {"a b", "it's", "$HOME", "`x`", "back\\slash", "new\nline", "", "*", "~"}) {
    gouge::ChildCommand c;
    c.argv = {"bash", "-c", "printf %s " + shell_quoted(word)};
    c.output_file = fs::path(::testing::TempDir()) / "gouge_quoting.txt";
    ASSERT_TRUE(gouge::run_child(c).succeeded());
    EXPECT_EQ(read_text(c.output_file), word) << shell_quoted(word);
  }
}
