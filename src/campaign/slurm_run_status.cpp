#include "campaign/slurm_run_status.h"

#include <fmt/format.h>

namespace gouge::campaign {

namespace {

std::string scheduler_text(const RunEvidence& e) {
  if (e.task.empty()) return "";
  if (e.scheduler) {
    const SchedulerTask& t = *e.scheduler;
    std::string s = e.task + " " + t.state;
    if (!t.reason.empty() && t.reason != "None") s += " (" + t.reason + ")";
    if (!is_active_state(t.state) && !t.exit_code.empty()) s += " exit " + t.exit_code;
    return s;
  }
  if (!e.unreachable.empty()) return e.task + " (Slurm not reachable)";
  return e.task + " (no longer known to Slurm)";
}

std::string logs_text(const RunEvidence& e) {
  return fmt::format("log {}, Slurm output {}", e.log.string(), e.slurm_output.string());
}

std::string resumable_text(const RunFolderState& f) {
  if (f.kind == RunFolderKind::live) return "running now, outside this Slurm campaign (" + f.holder + ")";
  if (f.kind == RunFolderKind::resumable)
    return fmt::format("checkpointed at strain {:.3f}: the next submission resumes it", f.shear_strain);
  return "no checkpoint: the next submission starts it again";
}

// The task ended, Slurm's state or the record says how; the run is neither finished nor failed.
SlurmRunStatus ended(const RunEvidence& e, SlurmRunStatus s) {
  const bool slurm_clean = e.scheduler && e.scheduler->state == "COMPLETED";
  const bool record_clean = !e.scheduler && e.record && e.record->exit_code == 0 && e.record->state != "running";
  if (slurm_clean || record_clean) {
    // Stopped on purpose: before the time limit, or by --stop-after-steps.
    s.status = "stopped";
    s.detail = (e.record && e.record->state == "stopped before the time limit" ? "stopped before the time limit, " : "") +
               resumable_text(e.folder);
    return s;
  }
  s.status = "failed";
  std::string why;
  if (e.scheduler) {
    why = fmt::format("Slurm: {}", e.scheduler->state);
    if (!e.scheduler->reason.empty() && e.scheduler->reason != "None") why += " (" + e.scheduler->reason + ")";
    if (!e.scheduler->exit_code.empty()) why += ", exit " + e.scheduler->exit_code;
  } else if (e.record && e.record->state == "running") {
    why = fmt::format("the task started on {} at {} and never recorded its end (killed, or its node failed)",
                      e.record->host, e.record->time);
  } else if (e.record) {
    why = fmt::format("the task {} on {} at {}, exit status {}", e.record->state, e.record->host, e.record->time,
                      e.record->exit_code ? std::to_string(*e.record->exit_code) : "unknown");
  } else {
    why = "Slurm no longer knows the task and it left no record: it may never have started";
  }
  if (!e.log_error.empty()) why += "; gouge run: " + e.log_error;
  s.detail = fmt::format("{}; {}; {}", why, resumable_text(e.folder), logs_text(e));
  return s;
}

}  // namespace

SlurmRunStatus slurm_run_status(const RunEvidence& e) {
  SlurmRunStatus s;
  s.scheduler = scheduler_text(e);
  if (e.scheduler && is_active_state(e.scheduler->state) && e.folder.kind != RunFolderKind::finished) {
    s.active = true;
    s.status = is_pending_state(e.scheduler->state) ? "pending" : "running";
    s.detail = s.status == "pending" ? "waiting for Slurm" : e.position;
    return s;
  }
  switch (e.folder.kind) {
    case RunFolderKind::finished:
      s.status = "done";
      return s;
    case RunFolderKind::failed:
      s.status = "failed";
      s.detail = fmt::format("gouge run: {}; {} (--retry-failed starts it again)", e.folder.message, logs_text(e));
      return s;
    default: break;
  }
  if (e.task.empty()) {
    s.status = "not submitted";
    s.detail = e.folder.kind == RunFolderKind::absent ? "" : resumable_text(e.folder);
    return s;
  }
  if (!e.scheduler && !e.unreachable.empty() && !(e.record && e.record->state != "running")) {
    s.status = "unknown";
    s.detail = "Slurm could not be asked: " + e.unreachable;
    return s;
  }
  return ended(e, s);
}

}  // namespace gouge::campaign
