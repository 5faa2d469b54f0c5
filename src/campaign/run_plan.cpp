#include "campaign/run_plan.h"

#include <fmt/format.h>

#include "campaign/run_folder_state.h"
#include "core/error.h"
#include "engine/resolved_config.h"
#include "io/config_toml.h"

namespace gouge::campaign {

namespace fs = std::filesystem;

namespace {

// The configuration the campaign asks for, against the one the run folder was started with
// (which holds the values the run derived).
bool same_configuration(const CampaignRun& run, const fs::path& dir) {
  return same_run_configuration(parse_config_toml(run.config, run.overrides),
                                parse_config_toml(dir / "config.toml"));
}

Planned plan_from_folder(const CampaignRun& run, const fs::path& dir, bool retry_failed) {
  Planned p;
  p.run = &run;
  p.dir = dir;
  const RunFolderState s = inspect_run_folder(dir);
  if (s.kind != RunFolderKind::absent && fs::exists(dir / "config.toml") && !same_configuration(run, dir)) {
    p.action = "config changed";
    p.message = fmt::format("{} was started with another configuration than {} (with its --set "
                            "overrides) gives now: remove the folder to start it again",
                            dir.string(), run.config.string());
    return p;
  }
  switch (s.kind) {
    case RunFolderKind::absent: p.what = Planned::Do::start; p.action = "started"; break;
    case RunFolderKind::incomplete:
      remove_incomplete_run(dir);
      p.what = Planned::Do::start;
      p.action = "restarted (killed before its first checkpoint)";
      break;
    case RunFolderKind::resumable:
      p.what = Planned::Do::resume;
      p.action = fmt::format("resumed (from strain {:.3f})", s.shear_strain);
      break;
    case RunFolderKind::live:
      p.action = "skipped (running in another process)";
      p.message = fmt::format("{} is in use by {}", dir.string(), s.holder);
      break;
    case RunFolderKind::finished: p.action = "skipped (finished)"; break;
    case RunFolderKind::failed:
      if (retry_failed) {
        remove_failed_run(dir);
        p.what = Planned::Do::start;
        p.action = "restarted (failed before)";
      } else {
        p.action = "failed before (not retried; --retry-failed starts it again)";
        p.message = s.message;
      }
      break;
  }
  return p;
}

}  // namespace

Planned plan_run(const CampaignRun& run, const fs::path& dir, bool retry_failed) {
  try {
    return plan_from_folder(run, dir, retry_failed);
  } catch (const Error& e) {  // e.g. a folder with foreign files: this run only
    Planned p;
    p.run = &run;
    p.dir = dir;
    p.action = "not run";
    p.message = e.what();
    return p;
  }
}

std::vector<std::string> run_arguments(const Planned& p, int threads, std::int64_t stop_after_steps) {
  std::vector<std::string> args;
  if (p.what == Planned::Do::resume) {
    args = {"run", "--resume", p.dir.string()};
  } else {
    args = {"run", p.run->config.string(), "-o", p.dir.string()};
    for (const auto& o : p.run->overrides) {
      args.push_back("--set");
      args.push_back(o);
    }
  }
  args.push_back("--threads");
  args.push_back(std::to_string(threads));
  if (stop_after_steps >= 0) {
    args.push_back("--stop-after-steps");
    args.push_back(std::to_string(stop_after_steps));
  }
  return args;
}

}  // namespace gouge::campaign
