#pragma once
// Reorders the gouge particles along a space-filling curve (Morton order of cells about the
// neighbour cutoff wide), so that the particles of neighbouring pairs sit near each other in
// memory in every direction, whatever the shape of the cell: a long cell kept in z-then-y-then-x
// order has its neighbours across z thousands of slots apart, out of cache. Without any order,
// threads splitting the pair list touch every particle of the cell and spend their time moving
// cache lines between cores. The plates keep their slots. Called just before a neighbour-list
// build, which renumbers the pairs (the springs are keyed by global id, engine/contact_history).
#include <cstdint>

#include "core/snapshot.h"
#include "engine/contact_forces.h"
#include "model/shear_cell.h"

namespace gouge {

// Where a position falls on the curve: cells of `cell_size_m` from the box's low corner
// (positions outside it are clamped to the boundary cells).
std::uint64_t spatial_key(const Vec3& position_m, const Box& box, double cell_size_m);

void sort_spatially(ShearCell& cell, SideWalls& walls, double cell_size_m);

}  // namespace gouge
