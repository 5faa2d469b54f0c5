#include "engine/spatial_sort.h"

#include "engine/particle_transfer.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gouge {

namespace {

// The low 21 bits of v, two zero bits between each.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::uint64_t spatial_key(const Vec3& position_m, const Box& box, double cell_size_m) {
  const double h = cell_size_m > 0.0 ? cell_size_m : 1.0;
  std::uint64_t c[3];
  for (int k = 0; k < 3; ++k) {
    const double cells = std::floor((position_m[k] - box.lo[k]) / h);
    c[k] = static_cast<std::uint64_t>(std::clamp(cells, 0.0, double(0x1fffff)));
  }
  return spread_bits(c[0]) | spread_bits(c[1]) << 1 | spread_bits(c[2]) << 2;
}

void sort_spatially(ShearCell& cell, SideWalls& walls, double cell_size_m) {
  auto& ps = cell.particles;
  const std::size_t ng = cell.gouge_count;
  if (ng < 2) return;
  std::vector<std::uint64_t> key(ng);
  for (std::size_t p = 0; p < ng; ++p) key[p] = spatial_key(ps.position_m[p], cell.box, cell_size_m);
  std::vector<std::size_t> order(ps.size());  // new slot -> old slot; the plates stay
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.begin() + ng,
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  reorder_particles(ps, walls, order);
}

}  // namespace gouge
