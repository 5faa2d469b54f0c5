#pragma once
// A synthetic snapshot of breakable grains (bench/bench_fragments and the fragment tests): a
// cubic lattice of L^3 gouge particles (spacing 1, radius 0.5, periodic in x and y), cut into
// grains of g^3 particles each, shifted by g/2 in x so that grains straddle the periodic seam,
// bonded to their +x, +y, +z neighbours within the grain; each bond kept with probability
// `intact` (seeded), so that grains break into fragments.
#include <algorithm>
#include <cstdint>
#include <random>

#include "core/snapshot.h"

namespace gouge::testing {

inline Snapshot bonded_lattice(std::uint32_t L, std::uint32_t g, double intact, std::uint64_t seed = 7) {
  Snapshot s;
  s.step = 1000;
  s.source = "test";
  s.box.lo = {0, 0, 0};
  s.box.hi = {double(L), double(L), double(L)};
  s.box.periodic = {true, true, false};
  auto& p = s.particles;
  const std::size_t n = std::size_t(L) * L * L;
  p.id.reserve(n);
  const auto index = [L](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
    return (std::size_t(z) * L + y) * L + x;
  };
  const std::uint32_t grains_per_side = L / g;
  const auto grain_of = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
    const std::uint32_t gx = ((x + L - g / 2) % L) / g;  // shifted: grains across the seam
    return std::int64_t((std::min(z / g, grains_per_side - 1) * grains_per_side +
                         std::min(y / g, grains_per_side - 1)) * grains_per_side +
                        std::min(gx, grains_per_side - 1));
  };
  for (std::uint32_t z = 0; z < L; ++z)
    for (std::uint32_t y = 0; y < L; ++y)
      for (std::uint32_t x = 0; x < L; ++x) {
        p.id.push_back(std::int64_t(index(x, y, z)));
        p.radius_m.push_back(0.5);
        p.position_m.push_back({x + 0.5, y + 0.5, z + 0.5});
        p.role.push_back(Role::gouge);
      }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto& b = s.bonds;
  for (std::uint32_t z = 0; z < L; ++z)
    for (std::uint32_t y = 0; y < L; ++y)
      for (std::uint32_t x = 0; x < L; ++x) {
        const std::int64_t grain = grain_of(x, y, z);
        const std::uint32_t next[3][3] = {{(x + 1) % L, y, z}, {x, (y + 1) % L, z}, {x, y, z + 1}};
        for (const auto& q : next) {
          if (q[2] >= L || grain_of(q[0], q[1], q[2]) != grain) continue;
          if (!(u(rng) < intact)) continue;
          const auto i = std::int64_t(index(x, y, z)), j = std::int64_t(index(q[0], q[1], q[2]));
          b.id_i.push_back(std::min(i, j));
          b.id_j.push_back(std::max(i, j));
          b.grain.push_back(grain);
        }
      }
  return s;
}

// bonded_lattice(8, 4, intact, seed) as a whole snapshot file holds it (velocities, every bond
// array; each bond's force `bond_force`) with one column of 1 N contacts from the bottom wall
// through particles 0, 64, ..., 448 to the top wall: it crosses from the lower grain of the
// column into the upper one between z = 3 and 4. Strain 1e-4 a step.
inline Snapshot bonded_column(std::int64_t step, double intact, std::uint64_t seed, Vec3 bond_force) {
  Snapshot s = bonded_lattice(8, 4, intact, seed);
  s.step = step;
  s.shear_strain = 1e-4 * double(step);
  auto& c = s.contacts;
  const auto add = [&](std::int64_t i, std::int64_t j) {
    c.id_i.push_back(i);
    c.id_j.push_back(j);
    c.contact_point_m.push_back({});
    c.force_normal_n.push_back({0, 0, 1});
    c.force_tangential_n.push_back({});
    c.branch_m.push_back({0, 0, 1});
    c.overlap_m.push_back(1e-3);
  };
  add(0, wall_id::bottom);
  for (std::int64_t z = 0; z + 1 < 8; ++z) add(z * 64, (z + 1) * 64);
  add(7 * 64, wall_id::top);
  s.particles.velocity_m_per_s.assign(s.particles.size(), {});
  s.particles.angular_velocity_rad_per_s.assign(s.particles.size(), {});
  const std::size_t nb = s.bonds.size();
  s.bonds.force_on_i_n.assign(nb, bond_force);
  for (auto* v : {&s.bonds.normal_force_n, &s.bonds.shear_force_n, &s.bonds.bending_moment_nm,
                  &s.bonds.twisting_moment_nm, &s.bonds.normal_term, &s.bonds.shear_term})
    v->assign(nb, 0.0);
  return s;
}

}  // namespace gouge::testing
