#pragma once
// A bigger cell of the same sheared layer without shearing it again: k copies of a prepared
// state side by side along the periodic x direction (`gouge bench --sizes`). Making a sheared
// 500k-particle state by compaction would cost about an hour of CPU; a tiled one is in steady
// shear at once. It is a long thin cell (k x Lx by Ly), not a wider one: the same layer,
// repeated, which is what the cache sees (docs/benchmarks.md).
#include <filesystem>

#include "engine/whole_state.h"

namespace gouge::bench {

// `copies` copies of `whole` along x: copy c is every particle moved by c Lx, with global id
// id x copies + c (so that every pair keeps its smaller id first and every particle sums its
// partners in the same order as in the original); the groups stay groups (all gouge, then all
// bottom plate, then all top plate particles); each pair, with its spring and its last
// forces, joins the copies its two ends are in (a pair across the periodic boundary joins
// copy c to copy c +- 1, the last to the first); wall springs and neighbour-list reference
// positions are copied with their particles; the box is copies x Lx long.
WholeState tile_along_x(const WholeState& whole, int copies);

// The run folder `tiled_dir`: the prepared run in `prepared_dir` (bench_prepared.json)
// tiled `copies` times, a checkpoint that `gouge run --resume` and the bench worker resume,
// with config.toml saying cell.particles and cell.length_x_diameters x copies; the top-plate
// displacement, the time, the step, the plate motion and the stage are the original's.
// Made in a temporary folder and renamed; kept while the prepared state is the same.
void make_tiled_state(const std::filesystem::path& prepared_dir, const std::filesystem::path& tiled_dir,
                      int copies);

// True when `tiled_dir` holds `copies` copies of the state now in `prepared_dir`.
bool tiled_state_is_usable(const std::filesystem::path& prepared_dir, const std::filesystem::path& tiled_dir,
                           int copies);

}  // namespace gouge::bench
