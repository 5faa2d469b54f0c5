#include "engine/spatial_sort.h"

#include "engine/particle_transfer.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gouge {

void sort_spatially(ShearCell& cell, SideWalls& walls, double cell_size_m) {
  auto& ps = cell.particles;
  const std::size_t ng = cell.gouge_count;
  if (ng < 2) return;
  const Vec3 lo = cell.box.lo;
  const Vec3 len = cell.box.length();
  const auto cells_along = [&](double l) { return std::max<std::int64_t>(1, std::int64_t(l / cell_size_m)); };
  const std::int64_t nx = cells_along(len.x), ny = cells_along(len.y);
  std::vector<std::int64_t> key(ng);
  for (std::size_t p = 0; p < ng; ++p) {
    const Vec3& x = ps.position_m[p];
    const auto c = [&](double v, double origin, std::int64_t n) {
      return std::clamp<std::int64_t>(std::int64_t(std::floor((v - origin) / cell_size_m)), 0, n - 1);
    };
    const std::int64_t cz = std::int64_t(std::floor((x.z - lo.z) / cell_size_m));
    key[p] = (cz * ny + c(x.y, lo.y, ny)) * nx + c(x.x, lo.x, nx);
  }
  std::vector<std::size_t> order(ps.size());  // new slot -> old slot; the plates stay
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.begin() + ng,
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  reorder_particles(ps, walls, order);
}

}  // namespace gouge
