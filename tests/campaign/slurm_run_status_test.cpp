// Where a run of a Slurm campaign stands, for every combination of what its folder, Slurm and
// the task's own record say (hand-built evidence, the expected status written out by hand).
#include <gtest/gtest.h>

#include "campaign/slurm_run_status.h"

using namespace gouge::campaign;

namespace {

RunFolderState folder(RunFolderKind kind, const std::string& state = "", double strain = 0.0,
                      const std::string& message = "") {
  RunFolderState f;
  f.kind = kind;
  f.state = state;
  f.shear_strain = strain;
  f.message = message;
  return f;
}

RunEvidence submitted(RunFolderState f, const std::string& state = "", const std::string& reason = "None",
                      const std::string& exit_code = "0:0") {
  RunEvidence e;
  e.folder = f;
  e.task = "12_1";
  if (!state.empty()) e.scheduler = SchedulerTask{state, reason, exit_code};
  e.log = "/c/logs/long.log";
  e.slurm_output = "/c/slurm/task_12_1.out";
  return e;
}

TaskRecord record(const std::string& state, std::optional<int> exit_code) {
  return TaskRecord{"12_1", "node7", state, exit_code, "2026-01-01T00:00:00Z"};
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(SlurmRunStatus, QueuedAndRunningTasksAreActive) {
  auto s = slurm_run_status(submitted(folder(RunFolderKind::absent), "PENDING", "Resources"));
  EXPECT_EQ(s.status, "pending");
  EXPECT_TRUE(s.active);
  EXPECT_EQ(s.scheduler, "12_1 PENDING (Resources)");
  RunEvidence e = submitted(folder(RunFolderKind::resumable, "running", 0.12), "RUNNING");
  e.position = "strain 0.130";
  s = slurm_run_status(e);
  EXPECT_EQ(s.status, "running");
  EXPECT_TRUE(s.active);
  EXPECT_EQ(s.detail, "strain 0.130");
  EXPECT_EQ(s.scheduler, "12_1 RUNNING");
}

TEST(SlurmRunStatus, AFinishedFolderIsDoneWhateverSlurmStillSays) {
  for (const char* state : {"COMPLETED", "COMPLETING", ""}) {
    const auto s = slurm_run_status(submitted(folder(RunFolderKind::finished, "finished", 1.0), state));
    EXPECT_EQ(s.status, "done") << state;
    EXPECT_FALSE(s.active);
  }
}

TEST(SlurmRunStatus, ARunThatFailedInGougeHasItsMessageAndLog) {
  const auto s = slurm_run_status(submitted(folder(RunFolderKind::failed, "failed", 0.0, "compaction did not converge"),
                                            "FAILED", "NonZeroExitCode", "1:0"));
  EXPECT_EQ(s.status, "failed");
  EXPECT_EQ(s.scheduler, "12_1 FAILED (NonZeroExitCode) exit 1:0");
  EXPECT_TRUE(has(s.detail, "gouge run: compaction did not converge")) << s.detail;
  EXPECT_TRUE(has(s.detail, "/c/logs/long.log")) << s.detail;
}

TEST(SlurmRunStatus, ACancelledOrKilledTaskIsFailedWithSlurmsReason) {
  auto s = slurm_run_status(submitted(folder(RunFolderKind::resumable, "stopped", 0.12), "CANCELLED", "None", "0:15"));
  EXPECT_EQ(s.status, "failed");
  EXPECT_TRUE(has(s.detail, "Slurm: CANCELLED, exit 0:15")) << s.detail;
  EXPECT_TRUE(has(s.detail, "checkpointed at strain 0.120: the next submission resumes it")) << s.detail;
  EXPECT_TRUE(has(s.detail, "log /c/logs/long.log, Slurm output /c/slurm/task_12_1.out")) << s.detail;
  s = slurm_run_status(submitted(folder(RunFolderKind::incomplete, "running"), "NODE_FAIL", "None", "0:0"));
  EXPECT_EQ(s.status, "failed");
  EXPECT_TRUE(has(s.detail, "Slurm: NODE_FAIL")) << s.detail;
  EXPECT_TRUE(has(s.detail, "no checkpoint: the next submission starts it again")) << s.detail;
  s = slurm_run_status(submitted(folder(RunFolderKind::resumable, "running", 0.3), "TIMEOUT", "TimeLimit", "0:15"));
  EXPECT_EQ(s.status, "failed");
  EXPECT_TRUE(has(s.detail, "Slurm: TIMEOUT (TimeLimit), exit 0:15")) << s.detail;
}

TEST(SlurmRunStatus, StoppedBeforeTheTimeLimitIsNotAFailure) {
  RunEvidence e = submitted(folder(RunFolderKind::resumable, "stopped", 0.4), "COMPLETED");
  e.record = record("stopped before the time limit", 0);
  auto s = slurm_run_status(e);
  EXPECT_EQ(s.status, "stopped");
  EXPECT_FALSE(s.active);
  EXPECT_TRUE(has(s.detail, "stopped before the time limit, checkpointed at strain 0.400")) << s.detail;
  // Also once Slurm has forgotten the task: the record says so.
  e.scheduler.reset();
  e.forgotten = true;
  EXPECT_EQ(slurm_run_status(e).status, "stopped");
}

TEST(SlurmRunStatus, ForgottenTasksAreJudgedByTheirRecord) {
  RunEvidence e = submitted(folder(RunFolderKind::resumable, "running", 0.2));
  e.forgotten = true;
  e.record = record("running", std::nullopt);
  auto s = slurm_run_status(e);
  EXPECT_EQ(s.status, "failed");
  EXPECT_EQ(s.scheduler, "12_1 (no longer known to Slurm)");
  EXPECT_TRUE(has(s.detail, "started on node7 at 2026-01-01T00:00:00Z and never recorded its end")) << s.detail;
  e.record = record("ended", 3);
  s = slurm_run_status(e);
  EXPECT_EQ(s.status, "failed");
  EXPECT_TRUE(has(s.detail, "exit status 3")) << s.detail;
  e.record.reset();
  s = slurm_run_status(e);
  EXPECT_EQ(s.status, "failed");
  EXPECT_TRUE(has(s.detail, "left no record")) << s.detail;
}

TEST(SlurmRunStatus, NeverSubmittedAndUnreachable) {
  RunEvidence e;
  e.folder = folder(RunFolderKind::absent);
  EXPECT_EQ(slurm_run_status(e).status, "not submitted");
  e = submitted(folder(RunFolderKind::resumable, "running", 0.2));
  e.unreachable = "scontrol: not found";
  const auto s = slurm_run_status(e);
  EXPECT_EQ(s.status, "unknown");
  EXPECT_TRUE(has(s.detail, "scontrol: not found")) << s.detail;
}
