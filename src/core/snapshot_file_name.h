#pragma once
// How a snapshot's files are named: RUN_DIR/snapshots/snapshot_<step>.h5 and
// RUN_DIR/analysis/network/snapshot_<step>.json, the step zero-padded to 12 digits so that the
// names sort by step (docs/run-folder.md).
#include <cstdint>
#include <string>

namespace gouge {

// "snapshot_000000123456"
std::string snapshot_file_stem(std::int64_t step);

// "snapshot_000000123456.h5"
std::string snapshot_file_name(std::int64_t step);

}  // namespace gouge
