#include "core/snapshot_file_name.h"

#include <fmt/format.h>

namespace gouge {

std::string snapshot_file_stem(std::int64_t step) { return fmt::format("snapshot_{:012d}", step); }

std::string snapshot_file_name(std::int64_t step) { return snapshot_file_stem(step) + ".h5"; }

}  // namespace gouge
