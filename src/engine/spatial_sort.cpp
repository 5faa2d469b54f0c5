#include "engine/spatial_sort.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gouge {

namespace {

template <class T>
void permute(std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  for (std::size_t k = order.size(); k < v.size(); ++k) out[k] = v[k];  // plates stay
  v = std::move(out);
}

}  // namespace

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
  std::vector<std::size_t> order(ng);  // new slot -> old slot
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });

  permute(ps.id, order);
  permute(ps.role, order);
  permute(ps.radius_m, order);
  permute(ps.mass_kg, order);
  permute(ps.inverse_mass, order);
  permute(ps.inverse_inertia, order);
  permute(ps.position_m, order);
  permute(ps.velocity_m_per_s, order);
  permute(ps.angular_velocity_rad_per_s, order);
  permute(ps.force_n, order);
  permute(ps.torque_n_m, order);
  if (walls.spring_lo_m.size() == ps.size()) {
    permute(walls.spring_lo_m, order);
    permute(walls.spring_hi_m, order);
    permute(walls.force_lo_n, order);
    permute(walls.force_hi_n, order);
  }

}

}  // namespace gouge
