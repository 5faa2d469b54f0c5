#pragma once
// A whole shear-cell run in a run folder (docs/run-folder.md): set-up, approach and servo
// compaction to the target normal stress, shear at constant velocity; time series, snapshots,
// checkpoints, progress; resumable with the same bits as an uninterrupted run.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/simulation_config.h"

namespace gouge {

// Where a run is, as its progress line shows it (for a caller's own progress display).
struct RunProgressReport {
  std::string stage;           // "approach", "compaction" or "shear"
  std::int64_t step = 0;
  double shear_strain = 0.0;
  double fraction_done = -1.0; // of the current stage, < 0 when unknown
  std::string text;            // the progress line's text
};

struct RunControl {
  bool progress = true;
  // For tests and benchmarks: stop (with a checkpoint) after this many steps of this call.
  std::int64_t stop_after_steps = -1;
  // For benchmarks: how many of this call's first steps the stepping rate leaves out (a
  // warm-up in the same process, so that the timed steps start from a built list and a warm
  // cache, as a peer's "Loop time" does).
  std::int64_t untimed_steps = 0;
  // Called where the progress line is updated (every 200 steps, on the thread that runs the
  // steps); returning false stops the run with a checkpoint (state "stopped"), as
  // request_stop() does but for this run only (the Python package's Ctrl-C).
  std::function<bool(const RunProgressReport&)> on_progress;
};

struct RunSummary {
  std::string state;          // "finished", or "stopped" (checkpointed, resumable)
  bool interrupted = false;   // stopped by request_stop() (Ctrl-C, SIGTERM) on any rank
  bool nothing_to_do = false; // a resume of a run that had finished at its shear strain
  std::int64_t steps = 0;     // total steps of the run so far
  double shear_strain = 0.0;
  double wall_seconds = 0.0;  // of this call, the closing checkpoint included
  // The stepping rate: the steps after RunControl::untimed_steps over the time they took, the
  // output they wrote on the way included, the closing checkpoint not.
  std::int64_t timed_steps = 0;
  double timed_seconds = 0.0;
  double particle_steps_per_second = 0.0;
  std::size_t particles = 0;
};

// Starts a new run in `run_dir` (which must not exist or be empty). The resolved configuration
// (engine/resolved_config) is written there first as config.toml, and again with the shear
// velocity once compaction has ended.
RunSummary start_run(const SimulationConfig& config, const std::filesystem::path& run_dir,
                     const RunControl& control = {});

// Continues the run in `run_dir` from its checkpoint, with the configuration stored there
// (or the one it was started from: the two run the same), which may differ from the
// checkpoint's only where engine/resume_configuration allows. A finished run is left as it is
// (nothing_to_do), unless `config` asks for a larger shear strain: then it goes on, with the
// same bits as a run set to that strain from the start.
RunSummary resume_run(const SimulationConfig& config, const std::filesystem::path& run_dir,
                      const RunControl& control = {});

// Asks a running run to checkpoint and stop at the next step (from a signal handler).
void request_stop();
// Whether request_stop() was called (a run that stopped for it was interrupted).
bool stop_was_requested();

// Ctrl-C, SIGTERM and SIGUSR1 (a batch system's warning before its time limit) call
// request_stop(): the run checkpoints and can be resumed.
void stop_on_interrupt_signals();

}  // namespace gouge
