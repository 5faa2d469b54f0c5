#pragma once
// RUN_DIR/run_status.json (docs/run-folder.md): where a run stands, for `gouge campaign`,
// `gouge run --resume` and anyone watching. JSON through nlohmann-json, so that any message
// (newlines, quotes, control characters, non-ASCII) is escaped correctly.
#include <cstdint>
#include <filesystem>
#include <string>

namespace gouge {

struct RunStatus {
  std::string state;        // "running", "stopped", "finished" or "failed"
  std::int64_t step = 0;
  double shear_strain = 0.0;
  std::string message;      // why it failed or stopped (a full disk); "" otherwise
};

// Written to a temporary name and renamed. Bytes that are not valid UTF-8 in the message (a
// path in a foreign encoding) are written as U+FFFD rather than refused.
void write_run_status(const std::filesystem::path& file, const RunStatus& status);

// Missing keys keep RunStatus{}'s values. Throws gouge::Error naming the file when it cannot
// be read or is not a JSON object with fields of the right types.
RunStatus read_run_status(const std::filesystem::path& file);

}  // namespace gouge
