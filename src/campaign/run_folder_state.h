#pragma once
// What a run folder says about its run (docs/run-folder.md): never started, killed before its
// first checkpoint, resumable from its checkpoint, running now (in another process), finished,
// or failed (and why).
#include <filesystem>
#include <string>

namespace gouge::campaign {

enum class RunFolderKind {
  absent,      // no folder, or an empty one
  incomplete,  // a folder without checkpoint.h5: killed before its first checkpoint
  resumable,   // checkpoint.h5 and a state other than finished / failed
  live,        // not finished, and a process holds its lock (RUN_DIR/.lock): running now
  finished,
  failed,
};

struct RunFolderState {
  RunFolderKind kind = RunFolderKind::absent;
  std::string state;    // run_status.json "state" ("" when there is none)
  std::string message;  // run_status.json "message" (why it failed)
  double shear_strain = 0.0;
  std::string holder;   // live: who runs it ("PID 123 on host h")
};

RunFolderState inspect_run_folder(const std::filesystem::path& run_dir);

const char* kind_name(RunFolderKind kind);

// Removes a folder that inspect_run_folder called incomplete, after checking that it holds only
// what `gouge run` writes (so that nothing else is ever deleted); throws gouge::Error otherwise.
void remove_incomplete_run(const std::filesystem::path& run_dir);

// Removes a failed run's folder (for --retry-failed), with the same check.
void remove_failed_run(const std::filesystem::path& run_dir);

}  // namespace gouge::campaign
