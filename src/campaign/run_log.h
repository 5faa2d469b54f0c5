#pragma once
// What a run's log (OUT/logs/NAME.log) says about why it failed, for a run that left no
// run_status.json behind (it failed before its first checkpoint, or could not start).
#include <filesystem>
#include <string>

namespace gouge::campaign {

// The last "gouge run: error: ..." line of the log, without that prefix ("" when none).
std::string last_error_line(const std::filesystem::path& log);

}  // namespace gouge::campaign
