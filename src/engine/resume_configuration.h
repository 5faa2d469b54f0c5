#pragma once
// What a resume may change in a run's configuration: the shear strain to stop at (to carry a
// run on), the thread count and the brick balance (which change no result), and what is
// written (output.*, checks.*). Anything else would continue the run with other physics or
// under a config.toml that no longer describes it.
#include <filesystem>
#include <string>
#include <string_view>

namespace gouge {

bool may_change_on_resume(std::string_view key);

// Throws gouge::Error naming `config_file` and every key (with both values) where
// `current_toml` (the configuration the resume would run) differs from `stored_toml` (the one
// the checkpoint was written under) in a key that may not change. loading.shear_velocity_m_per_s
// may go from 0 (derived at the end of compaction) to the value the run derived.
void check_resume_configuration(std::string_view stored_toml, const std::filesystem::path& checkpoint,
                                std::string_view current_toml, const std::filesystem::path& config_file);

}  // namespace gouge
