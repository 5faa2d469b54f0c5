#pragma once
// The initial state of a wall_compression run: a block of particles and bonds read from two
// text files (io/block_files), between the planes y = compression.wall_lo_y_m and wall_hi_y_m.
// The engine's box wraps x (it is always periodic there), so the block is moved along x and z
// into a box three times its extent (a margin of one extent each side, at least twice the
// neighbour cutoff): nothing reaches a boundary of x or z in a compression, and no pair meets
// across the seam. y is not moved: the walls keep the files' coordinates. With
// compression.block = "aggregate_grain" the block is one grain sphere (grain_diameter_m, centred
// between the walls) filled by model/aggregate_grains as the shear cell fills its grains (the
// same filler, keys and seed): single-grain crushing without files.
#include "core/simulation_config.h"
#include "model/shear_cell.h"

namespace gouge {

struct FileBlock {
  ShearCell cell;          // every particle free (gouge), no plates; the bonds made as read
  Vec3 shift_m;            // added to every position read (x and z only)
  double section_area_m2;  // compression.section_area_m2, or x extent x z extent (a grain: d^2)
  // Where the walls start: compression.wall_lo_y_m and wall_hi_y_m; for a grain its lowest and
  // highest particle surface (the walls touch it at once: no idle travel to the lattice's edge).
  double wall_lo_y_m, wall_hi_y_m;
};

// Throws gouge::Error naming file:line for bad input, a bond to an unknown particle or a
// particle whose centre is not between the walls.
FileBlock build_file_block(const SimulationConfig& config);

}  // namespace gouge
