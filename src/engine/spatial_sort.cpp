#include "engine/spatial_sort.h"

#include "engine/particle_transfer.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gouge {

namespace {

// The low 11 bits of v, one zero bit between each.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x7ff;
  v = (v | v << 8) & 0x00ff00ffULL;
  v = (v | v << 4) & 0x0f0f0f0fULL;
  v = (v | v << 2) & 0x33333333ULL;
  v = (v | v << 1) & 0x55555555ULL;
  return v;
}

constexpr int kMaxCells = 0x1fffff;  // per axis (21 bits)

}  // namespace

SpatialOrder::SpatialOrder(const Box& box, double cell_size_m, std::size_t particles)
    : m_lo(box.lo), m_cell_size_m(cell_size_m > 0.0 ? cell_size_m : 1.0) {
  const Vec3 len = box.length();
  double cells[3];
  for (int k = 0; k < 3; ++k) cells[k] = std::clamp(std::ceil(len[k] / m_cell_size_m), 1.0, double(kMaxCells));
  // a slab of a pencil: pencil_cells x (cells along z), at the cell's mean density
  const double per_column = static_cast<double>(std::max<std::size_t>(particles, 1)) / (cells[0] * cells[1]);
  m_pencil_cells = static_cast<int>(std::clamp(std::floor(kSlabParticles / per_column), 1.0, cells[1]));
  // (y and z within a pencil go into 11 bits each)
  m_pencil_cells = std::min(m_pencil_cells, 0x7ff);
}

std::uint64_t SpatialOrder::key(const Vec3& position_m) const {
  std::uint64_t c[3];
  for (int k = 0; k < 3; ++k) {
    const double cells = std::floor((position_m[k] - m_lo[k]) / m_cell_size_m);
    c[k] = static_cast<std::uint64_t>(std::clamp(cells, 0.0, double(kMaxCells)));
  }
  const std::uint64_t pencil = c[1] / static_cast<std::uint64_t>(m_pencil_cells);
  const std::uint64_t y_in_pencil = c[1] % static_cast<std::uint64_t>(m_pencil_cells);
  // pencil (21 bits), x (21 bits), then y and z on the curve (22 bits)
  return pencil << 43 | c[0] << 22 | spread_bits(y_in_pencil) | spread_bits(c[2]) << 1;
}

void sort_spatially(ShearCell& cell, SideWalls& walls, double cell_size_m) {
  auto& ps = cell.particles;
  const std::size_t ng = cell.gouge_count;
  if (ng < 2) return;
  const SpatialOrder order_of(cell.box, cell_size_m, ng);
  std::vector<std::uint64_t> key(ng);
  for (std::size_t p = 0; p < ng; ++p) key[p] = order_of.key(ps.position_m[p]);
  std::vector<std::size_t> order(ps.size());  // new slot -> old slot; the plates stay
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.begin() + ng,
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  reorder_particles(ps, walls, order);
}

}  // namespace gouge
