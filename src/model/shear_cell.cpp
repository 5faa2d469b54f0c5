#include "model/shear_cell.h"

#include "model/aggregate_grains.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <unordered_map>

#include "core/error.h"

namespace gouge {

namespace {

// Uniform in [0, 1) from a 64-bit generator, the same on every platform.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// A hash grid of already placed spheres, for the overlap test of random sequential addition.
class PlacementGrid {
 public:
  PlacementGrid(double cell, const Box& box) : m_cell(cell), m_box(box) {
    for (int k = 0; k < 3; ++k)
      m_n[k] = std::max(1, static_cast<int>(std::floor(box.length()[k] / cell)));
  }
  bool overlaps(const Vec3& x, double r, const std::vector<Vec3>& pos,
                const std::vector<double>& rad) const {
    const auto c = cell_of(x);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = m_cells.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == m_cells.end()) continue;
          for (std::size_t j : it->second) {
            const Vec3 d = minimum_image(m_box, x, pos[j]);
            const double rr = r + rad[j];
            if (norm2(d) < rr * rr) return true;
          }
        }
    return false;
  }
  void insert(const Vec3& x, std::size_t index) {
    const auto c = cell_of(x);
    m_cells[key(c[0], c[1], c[2])].push_back(index);
  }

 private:
  std::array<int, 3> cell_of(const Vec3& x) const {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) {
      c[k] = static_cast<int>(std::floor((x[k] - m_box.lo[k]) / m_cell));
      c[k] = std::clamp(c[k], 0, m_n[k] - 1);
    }
    return c;
  }
  std::int64_t key(int x, int y, int z) const {
    auto wrap = [](int v, int n, bool periodic) { return periodic ? ((v % n) + n) % n : v; };
    x = wrap(x, m_n[0], m_box.periodic[0]);
    y = wrap(y, m_n[1], m_box.periodic[1]);
    z = wrap(z, m_n[2], m_box.periodic[2]);
    return (static_cast<std::int64_t>(x) * 100003 + y) * 100003 + z;
  }
  double m_cell;
  Box m_box;
  std::array<int, 3> m_n{};
  std::unordered_map<std::int64_t, std::vector<std::size_t>> m_cells;
};

void add_plate(ShearCell& cell, const SimulationConfig& config, Role role, double z_centre,
               std::int64_t& next_id, std::mt19937_64& rng) {
  const double dp = cell.plate_diameter_m;
  const Vec3 len = cell.box.length();
  const int nx = std::max(1, static_cast<int>(std::lround(len.x / dp)));
  const int ny = std::max(1, static_cast<int>(std::lround(len.y / dp)));
  const double sx = len.x / nx, sy = len.y / ny;
  const double jxy = config.plates.jitter_xy_fraction * dp;
  const double jz = config.plates.jitter_z_fraction * dp;
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy) {
      Vec3 x{(ix + 0.5) * sx + jxy * (2 * uniform01(rng) - 1),
             (iy + 0.5) * sy + jxy * (2 * uniform01(rng) - 1),
             z_centre + jz * (2 * uniform01(rng) - 1)};
      x.x = std::fmod(x.x + len.x, len.x);
      if (cell.box.periodic[1]) x.y = std::fmod(x.y + len.y, len.y);
      cell.particles.add(next_id++, role, 0.5 * dp, config.material.density_kg_m3, x);
    }
}

}  // namespace

ShearCell build_shear_cell(const SimulationConfig& config, const std::vector<double>& diameters_m,
                           double mean_diameter_m) {
  ShearCell cell;
  cell.mean_diameter_m = mean_diameter_m;
  // (by default the plates are made of particles of the grains' own size: the gouge's, or for
  // aggregates the small particles', which a plate of grain-sized bumps would crush)
  const double aggregate_particle_m = config.grains.particle_diameter_fraction * mean_diameter_m;
  cell.plate_diameter_m = config.plates.particle_diameter_m > 0 ? config.plates.particle_diameter_m
                          : config.grains.kind == GrainKind::aggregate ? aggregate_particle_m
                                                                       : mean_diameter_m;
  const double dp = cell.plate_diameter_m;
  const double lx = config.cell.length_x_diameters * mean_diameter_m;
  const double ly = config.cell.width_y_diameters * mean_diameter_m;
  double solid_volume = 0.0, d_max = 0.0;
  for (double d : diameters_m) {
    solid_volume += std::numbers::pi / 6.0 * d * d * d;
    d_max = std::max(d_max, d);
  }
  // (at least the largest diameter: a cell of a few grains still places them between the plates)
  const double loose_height = std::max(d_max, solid_volume / (config.cell.initial_solid_fraction * lx * ly));
  // Gouge centres live between the plates' jittered bumps.
  const double plate_clearance = 0.5 * dp + config.plates.jitter_z_fraction * dp;
  const double z_lo = plate_clearance, z_hi = plate_clearance + loose_height;
  const double z_top_plate = z_hi + plate_clearance;

  cell.box.periodic = {true, config.cell.periodic_y, false};
  cell.box.lo = {0.0, 0.0, -dp};
  cell.box.hi = {lx, ly, z_top_plate + dp};

  std::mt19937_64 rng(config.seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<double> sorted = diameters_m;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());  // large first: easier to place

  PlacementGrid grid(d_max, cell.box);
  std::vector<Vec3> placed;
  std::vector<double> placed_r;
  placed.reserve(sorted.size());
  const std::int64_t plate_count =
      2 * std::max<std::int64_t>(1, std::lround(lx / dp)) * std::max<std::int64_t>(1, std::lround(ly / dp));
  std::int64_t next_id = plate_count + 1;  // ids 1..plate_count are the plates (as the peers)
  for (double d : sorted) {
    const double r = 0.5 * d;
    const double y_lo = cell.box.periodic[1] ? 0.0 : r, y_hi = cell.box.periodic[1] ? ly : ly - r;
    bool ok = false;
    for (int attempt = 0; attempt < 20000 && !ok; ++attempt) {
      const Vec3 x{lx * uniform01(rng), y_lo + (y_hi - y_lo) * uniform01(rng),
                   z_lo + r + (z_hi - z_lo - 2 * r) * uniform01(rng)};
      if (grid.overlaps(x, r, placed, placed_r)) continue;
      grid.insert(x, placed.size());
      placed.push_back(x);
      placed_r.push_back(r);
      cell.particles.add(next_id++, Role::gouge, r, config.material.density_kg_m3, x);
      ok = true;
    }
    if (!ok)
      throw Error("cannot place " + std::to_string(sorted.size()) +
                  " particles loosely at cell.initial_solid_fraction = " +
                  std::to_string(config.cell.initial_solid_fraction) +
                  ": lower it (random loose packing jams near 0.38)");
  }
  if (config.grains.kind == GrainKind::aggregate) {
    // Each placed sphere becomes a grain of small bonded particles (ids from the first gouge id
    // on, grain by grain; grain g is the g-th sphere placed, largest first).
    AggregateOptions options;
    options.particle_diameter_m = config.grains.particle_diameter_fraction * mean_diameter_m;
    options.diameter_spread = config.grains.particle_diameter_spread;
    options.seed = config.seed;
    const AggregateFill fill = fill_spherical_grains(placed, placed_r, options);
    cell.particles = ParticleStore{};
    std::int64_t id = plate_count + 1;
    for (std::size_t p = 0; p < fill.size(); ++p)
      cell.particles.add(id++, Role::gouge, fill.radius_m[p], config.material.density_kg_m3, fill.position_m[p],
                         fill.grain[p]);
    cell.bonds = make_bonds(cell.particles, fill.bonds, cell.box);
  }
  cell.gouge_count = cell.particles.size();
  std::int64_t plate_id = 1;
  cell.bottom_begin = cell.particles.size();
  add_plate(cell, config, Role::bottom, 0.0, plate_id, rng);
  cell.bottom_end = cell.top_begin = cell.particles.size();
  add_plate(cell, config, Role::top, z_top_plate, plate_id, rng);
  cell.top_end = cell.particles.size();
  return cell;
}

}  // namespace gouge
