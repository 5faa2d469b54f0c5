#include "campaign/run_folder_state.h"

#include <fmt/format.h>

#include <set>

#include "core/error.h"
#include "core/folder_lock.h"
#include "io/run_status_json.h"

namespace gouge::campaign {

namespace fs = std::filesystem;

const char* kind_name(RunFolderKind kind) {
  switch (kind) {
    case RunFolderKind::absent: return "absent";
    case RunFolderKind::incomplete: return "incomplete";
    case RunFolderKind::resumable: return "resumable";
    case RunFolderKind::live: return "live";
    case RunFolderKind::finished: return "finished";
    case RunFolderKind::failed: return "failed";
  }
  return "?";
}

RunFolderState inspect_run_folder(const fs::path& run_dir) {
  RunFolderState s;
  std::error_code ec;
  if (!fs::exists(run_dir, ec) || (fs::is_directory(run_dir, ec) && fs::is_empty(run_dir, ec))) return s;
  const fs::path status = run_dir / "run_status.json";
  if (fs::is_regular_file(status, ec)) {
    const RunStatus stored = read_run_status(status);
    s.state = stored.state;
    s.message = stored.message;
    s.shear_strain = stored.shear_strain;
  }
  if (s.state != "finished")
    if (auto holder = folder_lock_holder(run_dir, kRunFolderLockFile)) {
      s.kind = RunFolderKind::live;
      s.holder = *holder;
      return s;
    }
  if (s.state == "finished") s.kind = RunFolderKind::finished;
  else if (s.state == "failed") s.kind = RunFolderKind::failed;
  else if (fs::is_regular_file(run_dir / "checkpoint.h5", ec)) s.kind = RunFolderKind::resumable;
  else s.kind = RunFolderKind::incomplete;
  return s;
}

namespace {

void remove_run_folder(const fs::path& run_dir, const char* why) {
  // What gouge run writes, and its temporary names (core/atomic_file: NAME.tmp...).
  static const std::set<std::string> known{"config.toml", "timeseries.csv", "run_status.json",
                                           "checkpoint.h5", "bond_breaks.h5", "snapshots", "analysis", "report.html",
                                           "vtk", kRunFolderLockFile};
  for (const auto& entry : fs::directory_iterator(run_dir)) {
    const std::string name = entry.path().filename().string();
    const bool temporary = name.find(".tmp") != std::string::npos;
    if (!known.count(name) && !temporary)
      throw Error(fmt::format("{} ({}) holds {}, which gouge run does not write: not removing it; "
                              "move it away or remove the folder yourself",
                              run_dir.string(), why, name));
  }
  fs::remove_all(run_dir);
}

}  // namespace

void remove_incomplete_run(const fs::path& run_dir) {
  remove_run_folder(run_dir, "a run killed before its first checkpoint");
}

void remove_failed_run(const fs::path& run_dir) { remove_run_folder(run_dir, "a failed run"); }

}  // namespace gouge::campaign
