#pragma once
// Reorders the gouge particles so that the two particles of a pair sit near each other in
// memory, and so that the pairs of a run of slots only reach a few hundred slots either way:
// slabs of cells across x, taken in x order, each slab's cells along a space-filling curve
// (Morton order of y and z). A cell wide in y is cut along y into pencils first, so that a slab
// keeps about kSlabParticles particles whatever the cross-section. The force pass sums each block
// of particles while its pairs are in cache (contact_forces) and relies on that reach; threads
// splitting the slots get compact pieces of the cell instead of sharing cache lines. The plates
// keep their slots. Called just before a neighbour-list build, which renumbers the pairs (the
// springs are keyed by global id, engine/contact_history).
#include <cstddef>
#include <cstdint>

#include "core/snapshot.h"
#include "engine/contact_forces.h"
#include "model/shear_cell.h"

namespace gouge {

// About how many particles one slab (one cell thick along x) of a pencil holds.
inline constexpr std::size_t kSlabParticles = 512;

// The order of positions: cells of `cell_size_m` from the box's low corner (positions outside
// it are clamped to the boundary cells), for a box holding `particles` particles.
class SpatialOrder {
 public:
  SpatialOrder(const Box& box, double cell_size_m, std::size_t particles);
  std::uint64_t key(const Vec3& position_m) const;
  int pencil_cells() const { return m_pencil_cells; }  // cells along y per pencil

 private:
  Vec3 m_lo;
  double m_cell_size_m;
  int m_pencil_cells;
};

void sort_spatially(ShearCell& cell, SideWalls& walls, double cell_size_m);

}  // namespace gouge
