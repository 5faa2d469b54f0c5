#pragma once
// Where two configuration texts differ, key by key ("table.key"), whatever their comments,
// layout or key order: what a resume checks between the configuration a checkpoint was written
// under and the run folder's config.toml.
#include <string>
#include <string_view>
#include <vector>

namespace gouge {

struct ConfigDifference {
  std::string key;     // "loading.normal_stress_pa"
  std::string before;  // its value in the first text, as TOML ("(absent)" when it has none)
  std::string after;   // in the second
};

// Both texts must be valid TOML (throws gouge::Error naming `before_name` or `after_name`).
std::vector<ConfigDifference> config_differences(std::string_view before, std::string_view before_name,
                                                 std::string_view after, std::string_view after_name);

}  // namespace gouge
