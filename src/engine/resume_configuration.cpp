#include "engine/resume_configuration.h"

#include <fmt/format.h>

#include <array>

#include "core/error.h"
#include "io/config_difference.h"

namespace gouge {

bool may_change_on_resume(std::string_view key) {
  static constexpr std::array<std::string_view, 3> keys = {"run.shear_strain", "run.threads", "run.balance_bricks"};
  // (analysis.*: what the run measures of itself, not its physics)
  static constexpr std::array<std::string_view, 3> tables = {"output.", "analysis.", "checks."};
  for (auto k : keys)
    if (key == k) return true;
  for (auto t : tables)
    if (key.starts_with(t)) return true;
  return false;
}

void check_resume_configuration(std::string_view stored_toml, const std::filesystem::path& checkpoint,
                                std::string_view current_toml, const std::filesystem::path& config_file) {
  std::string refused;
  int count = 0;
  for (const auto& d : config_differences(stored_toml, checkpoint.string(), current_toml, config_file.string())) {
    if (may_change_on_resume(d.key)) continue;
    // (derived when compaction ends: a checkpoint before it has 0, config.toml may have the value)
    if (d.key == "loading.shear_velocity_m_per_s" && d.before == "0") continue;
    if (++count <= 5) refused += fmt::format("\n  {} = {} in the checkpoint, {} now", d.key, d.before, d.after);
  }
  if (count == 0) return;
  if (count > 5) refused += fmt::format("\n  and {} more", count - 5);
  throw Error(fmt::format(
      "{}: the configuration differs from the one the run's checkpoint was written under (config.toml was "
      "edited, or --set given with --resume):{}\nA resume continues the run as it was set up; only "
      "run.shear_strain, run.threads, run.balance_bricks and the output.*, analysis.* and checks.* keys may change. Put "
      "config.toml back, or start a new run with the new values (gouge run CONFIG -o NEW_FOLDER)",
      config_file.string(), refused));
}

}  // namespace gouge
