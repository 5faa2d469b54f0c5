#pragma once
// RUN_DIR/bond_breaks.h5: every bond of a breakable grain that broke, one row a break in the
// order of the steps (and of the ids within a step), one dataset a column (docs/run-folder.md),
// readable with h5py. Rewritten whole (to a temporary name, then renamed) at every checkpoint,
// so that it holds the breaks up to the checkpoint's step at least.
#include <filesystem>
#include <vector>

#include "core/bond_break.h"

namespace gouge {

void write_bond_breaks(const std::filesystem::path& path, const std::vector<BondBreakRecord>& breaks);
std::vector<BondBreakRecord> read_bond_breaks(const std::filesystem::path& path);

}  // namespace gouge
