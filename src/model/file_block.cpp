#include "model/file_block.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "core/error.h"
#include "io/block_files.h"
#include "model/aggregate_grains.h"

namespace gouge {

namespace {

// One grain sphere of compression.grain_diameter_m, centred between the walls at x = z = 0,
// filled as the shear cell fills its aggregate grains (the same filler and keys): the particles
// as rows (ids from 1, tag 0) and the bonds as pairs of rows.
void fill_one_grain(const SimulationConfig& config, std::vector<BlockParticleRow>& rows,
                    std::vector<std::pair<std::int32_t, std::int32_t>>& pairs) {
  const CompressionConfig& c = config.compression;
  AggregateOptions options;
  options.particle_diameter_m = config.grains.particle_diameter_fraction * c.grain_diameter_m;
  options.diameter_spread = config.grains.particle_diameter_spread;
  options.seed = config.seed;
  const Vec3 centre{0.0, 0.5 * (c.wall_lo_y_m + c.wall_hi_y_m), 0.0};
  const AggregateFill fill = fill_spherical_grains({centre}, {0.5 * c.grain_diameter_m}, options);
  if (fill.size() == 0)
    throw Error(fmt::format("compression.grain_diameter_m = {}: the grain holds no particle of diameter {} "
                            "(grains.particle_diameter_fraction = {}): raise the diameter or lower the fraction",
                            c.grain_diameter_m, options.particle_diameter_m,
                            config.grains.particle_diameter_fraction));
  // The walls are frictionless: two contacts off one line would be a couple that rolls the grain
  // away from the load. The grain's longest span, the pair (a, b) of largest |x_a - x_b| + r_a +
  // r_b, is turned onto y: a and b are then the lowest and highest surfaces (any particle beyond
  // a's plane would span more with b), so the walls meet them first and their forces share a line.
  std::size_t a = 0, b = 0;
  double span = -1.0;
  for (std::size_t i = 0; i < fill.size(); ++i)
    for (std::size_t j = i + 1; j < fill.size(); ++j) {
      const double l = norm(fill.position_m[i] - fill.position_m[j]) + fill.radius_m[i] + fill.radius_m[j];
      if (l > span) span = l, a = i, b = j;
    }
  std::vector<Vec3> x = fill.position_m;
  if (fill.size() > 1) {
    // Rodrigues: the rotation about centre that takes u = (x_b - x_a) / |x_b - x_a| to +y
    const Vec3 d = fill.position_m[b] - fill.position_m[a];
    const Vec3 u = d * (1.0 / norm(d)), ey{0.0, 1.0, 0.0};
    const Vec3 k = cross(u, ey);
    const double sin_t = norm(k), cos_t = dot(u, ey);
    if (sin_t > 1e-15) {
      const Vec3 axis = k * (1.0 / sin_t);
      for (auto& p : x) {
        const Vec3 v = p - centre;
        p = centre + v * cos_t + cross(axis, v) * sin_t + axis * (dot(axis, v) * (1.0 - cos_t));
      }
    } else if (cos_t < 0.0) {
      for (auto& p : x) p = {p.x, 2.0 * centre.y - p.y, 2.0 * centre.z - p.z};  // (u = -y: a half turn about x)
    }
  }
  for (std::size_t p = 0; p < fill.size(); ++p)
    rows.push_back({static_cast<std::int64_t>(p + 1), x[p], fill.radius_m[p], 0});
  pairs = fill.bonds;
}

}  // namespace

FileBlock build_file_block(const SimulationConfig& config) {
  const CompressionConfig& c = config.compression;
  std::vector<BlockParticleRow> rows;
  std::vector<BlockBondRow> bond_rows;
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  if (c.block == CompressionBlock::aggregate_grain) {
    fill_one_grain(config, rows, pairs);
  } else {
    // (the key that named the file, before what is wrong in it)
    const auto named = [](const char* key, auto read) {
      try {
        return read();
      } catch (const Error& e) {
        throw Error(fmt::format("{}: {}", key, e.what()));
      }
    };
    rows = named("compression.particles_file", [&] { return read_block_particles(c.particles_file); });
    if (!c.bonds_file.empty())
      bond_rows = named("compression.bonds_file", [&] { return read_block_bonds(c.bonds_file); });
  }

  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  double r_max = 0.0, r_sum = 0.0;
  for (const auto& r : rows) {
    if (!(r.position_m.y > c.wall_lo_y_m && r.position_m.y < c.wall_hi_y_m))
      throw Error(fmt::format("{}: particle {} (y = {}) is not between the walls at y = {} and {} "
                              "(compression.wall_lo_y_m, wall_hi_y_m)",
                              c.particles_file, r.id, r.position_m.y, c.wall_lo_y_m, c.wall_hi_y_m));
    lo = {std::min(lo.x, r.position_m.x - r.radius_m), 0.0, std::min(lo.z, r.position_m.z - r.radius_m)};
    hi = {std::max(hi.x, r.position_m.x + r.radius_m), 0.0, std::max(hi.z, r.position_m.z + r.radius_m)};
    r_max = std::max(r_max, r.radius_m);
    r_sum += r.radius_m;
  }
  const double extent_x = hi.x - lo.x, extent_z = hi.z - lo.z;
  // (the neighbour cutoff is at most 2 r_max + the skin, well under 4 r_max for any sane skin)
  const double margin = std::max({extent_x, extent_z, 8.0 * r_max});

  FileBlock block;
  block.shift_m = {margin - lo.x, 0.0, margin - lo.z};
  // (a grain's default section d^2 makes the axial stress Jaeger's characteristic stress F / d^2)
  block.section_area_m2 = c.section_area_m2 > 0.0                          ? c.section_area_m2
                          : c.block == CompressionBlock::aggregate_grain ? c.grain_diameter_m * c.grain_diameter_m
                                                                         : extent_x * extent_z;
  ShearCell& cell = block.cell;
  block.wall_lo_y_m = c.wall_lo_y_m;
  block.wall_hi_y_m = c.wall_hi_y_m;
  if (c.block == CompressionBlock::aggregate_grain) {
    block.wall_lo_y_m = inf, block.wall_hi_y_m = -inf;
    for (const auto& r : rows) {
      block.wall_lo_y_m = std::min(block.wall_lo_y_m, r.position_m.y - r.radius_m);
      block.wall_hi_y_m = std::max(block.wall_hi_y_m, r.position_m.y + r.radius_m);
    }
  }
  cell.box.lo = {0.0, block.wall_lo_y_m, 0.0};
  cell.box.hi = {extent_x + 2.0 * margin, block.wall_hi_y_m, extent_z + 2.0 * margin};
  cell.box.periodic = {true, false, false};
  ParticleStore& ps = cell.particles;
  const double density = config.material.density_kg_m3;
  for (const auto& r : rows) {
    ps.add(r.id, Role::gouge, r.radius_m, density, r.position_m + block.shift_m, 0);
    if (config.bonds.esys_conventions) {
      // ESyS-Particle's mass: density r^3 (its unit sphere has mass 1), inertia 0.4 m r^2
      const double m = density * r.radius_m * r.radius_m * r.radius_m;
      ps.mass_kg.back() = m;
      ps.inverse_mass.back() = 1.0 / m;
      ps.inverse_inertia.back() = 1.0 / (0.4 * m * r.radius_m * r.radius_m);
    }
  }
  cell.gouge_count = ps.size();
  cell.bottom_begin = cell.bottom_end = cell.top_begin = cell.top_end = ps.size();
  cell.mean_diameter_m = 2.0 * r_sum / static_cast<double>(rows.size());
  cell.plate_diameter_m = 0.0;

  std::unordered_map<std::int64_t, std::int32_t> slot_of;
  for (std::size_t k = 0; k < rows.size(); ++k) slot_of[rows[k].id] = static_cast<std::int32_t>(k);
  pairs.reserve(pairs.size() + bond_rows.size());
  for (const auto& b : bond_rows) {
    const auto a = slot_of.find(b.id_a), z = slot_of.find(b.id_b);
    if (a == slot_of.end() || z == slot_of.end())
      throw Error(fmt::format("{}:{}: particle id {} is not in {}", c.bonds_file, b.line,
                              a == slot_of.end() ? b.id_a : b.id_b, c.particles_file));
    pairs.emplace_back(a->second, z->second);
  }
  cell.bonds = make_bonds(ps, pairs, cell.box);
  return block;
}

}  // namespace gouge
