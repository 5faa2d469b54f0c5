#pragma once
// Reorders the gouge particles along a grid of cells (z, then y, then x), so that the particles
// of neighbouring pairs sit near each other in memory. Without it, threads splitting the pair
// list touch every particle of the cell and spend their time moving cache lines between cores.
// The plates keep their slots. Called just before a neighbour-list build, which renumbers the
// pairs (the springs are keyed by global id, engine/contact_history).
#include "engine/contact_forces.h"
#include "model/shear_cell.h"

namespace gouge {

void sort_spatially(ShearCell& cell, SideWalls& walls, double cell_size_m);

}  // namespace gouge
