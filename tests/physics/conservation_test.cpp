// Conservation laws of the integrator and the force pass, the periodic boundary, determinism.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "physics/material.h"
#include "test_cells.h"

namespace gouge {
namespace {

// A dense random gas of spheres in a periodic (x, y) box with no walls, no plates.
std::vector<testing::Sphere> random_gas(int n, double box, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<testing::Sphere> s;
  const int per_side = static_cast<int>(std::ceil(std::cbrt(n)));
  const double spacing = box / per_side;
  for (int k = 0; k < n; ++k) {
    const int ix = k % per_side, iy = (k / per_side) % per_side, iz = k / (per_side * per_side);
    const double r = 0.5 * spacing * (1.0 + 0.03 * u(rng));  // overlapping neighbours
    s.push_back({r,
                 {(ix + 0.5) * spacing, (iy + 0.5) * spacing, (iz + 0.5) * spacing - 0.5 * box},
                 {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5},
                 {1e3 * (u(rng) - 0.5), 1e3 * (u(rng) - 0.5), 1e3 * (u(rng) - 0.5)}});
  }
  return s;
}

Vec3 total_momentum(const Simulation& sim) {
  Vec3 p{};
  const auto& ps = sim.cell().particles;
  for (std::size_t k = 0; k < ps.size(); ++k) p += ps.velocity_m_per_s[k] * ps.mass_kg[k];
  return p;
}

// Kinetic + Hertz elastic energy (8/15 Y* sqrt(R*) delta^(5/2) per contact), computed here
// from positions, independently of the force pass.
double total_energy(const Simulation& sim, double ystar) {
  const auto& ps = sim.cell().particles;
  double e = 0.0;
  for (std::size_t k = 0; k < ps.size(); ++k)
    e += 0.5 * ps.mass_kg[k] * norm2(ps.velocity_m_per_s[k]) +
         0.5 / ps.inverse_inertia[k] * norm2(ps.angular_velocity_rad_per_s[k]);
  for (std::size_t a = 0; a < ps.size(); ++a)
    for (std::size_t b = a + 1; b < ps.size(); ++b) {
      const double d = norm(minimum_image(sim.cell().box, ps.position_m[a], ps.position_m[b]));
      const double overlap = ps.radius_m[a] + ps.radius_m[b] - d;
      if (overlap <= 0) continue;
      const double rstar = ps.radius_m[a] * ps.radius_m[b] / (ps.radius_m[a] + ps.radius_m[b]);
      e += 8.0 / 15.0 * ystar * std::sqrt(rstar) * std::pow(overlap, 2.5);
    }
  return e;
}

TEST(Conservation, momentum_is_conserved_without_walls) {
  SimulationConfig c;
  c.run.timestep_s = 2e-8;
  c.material.friction = 0.5;  // friction and damping on: momentum holds anyway
  Simulation sim = testing::make_simulation(c, random_gas(125, 5e-3, 7), {5e-3, 5e-3, 5e-3});
  const Vec3 p0 = total_momentum(sim);
  EXPECT_GT(sim.measure().contacts, 100);
  double scale = 0.0;
  for (std::size_t k = 0; k < sim.cell().particles.size(); ++k)
    scale += sim.cell().particles.mass_kg[k] * norm(sim.cell().particles.velocity_m_per_s[k]);
  for (int i = 0; i < 2000; ++i) sim.step();
  const Vec3 p1 = total_momentum(sim);
  EXPECT_LT(norm(p1 - p0), 1e-12 * scale);
}

TEST(Conservation, energy_is_conserved_to_second_order_without_damping_or_friction) {
  const double ystar = physics::youngs_modulus_pa(22e9, 0.25) / (2 * (1 - 0.0625));
  auto drift = [&](double dt) {
    SimulationConfig c = testing::frictionless_elastic_config(dt);
    Simulation sim = testing::make_simulation(c, random_gas(64, 4e-3, 3), {4e-3, 4e-3, 4e-3});
    const double e0 = total_energy(sim, ystar);
    double worst = 0.0;
    const int steps = static_cast<int>(std::lround(2e-5 / dt));
    for (int i = 0; i < steps; ++i) {
      sim.step();
      if (i % 50 == 0) worst = std::max(worst, std::abs(total_energy(sim, ystar) / e0 - 1.0));
    }
    return worst;
  };
  const double coarse = drift(4e-8), fine = drift(2e-8);
  EXPECT_LT(coarse, 1e-3);
  // velocity Verlet: halving dt cuts the energy error about four times
  EXPECT_GT(coarse / fine, 2.5);
}

TEST(PeriodicBoundary, contact_across_the_boundary_gives_the_same_force_as_inside) {
  SimulationConfig c;
  c.run.timestep_s = 1e-9;
  const double r = 250e-6, lx = 0.01;
  auto force_for = [&](double x_a, double x_b) {
    std::vector<testing::Sphere> s = {{r, {x_a, 0.005, 0.0}, {0.1, 0.02, 0}, {10, 20, 30}},
                                      {r, {x_b, 0.00502, 1e-5}, {-0.1, 0, 0.01}, {0, 5, 0}}};
    Simulation sim = testing::make_simulation(c, s, {lx, 0.01, 0.01});
    for (int i = 0; i < 50; ++i) sim.step();
    return sim.pairs().force_on_i_n.at(0);
  };
  const double gap = 2 * r - 2e-6;
  const Vec3 inside = force_for(0.005, 0.005 + gap);
  const Vec3 across = force_for(lx - 0.5 * gap, 0.5 * gap);  // straddles x = 0
  ASSERT_GT(norm(inside), 0.0);
  EXPECT_LT(norm(inside - across), 1e-9 * norm(inside));
}

TEST(Determinism, same_bits_at_one_and_two_threads) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    SimulationConfig c;
    c.run.timestep_s = 2e-8;
    Simulation sim = testing::make_simulation(c, random_gas(343, 7e-3, 11), {7e-3, 7e-3, 7e-3});
    for (int i = 0; i < 500; ++i) sim.step();
    return sim.cell().particles.position_m;
  };
  const auto one = run(1), two = run(2);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    ASSERT_EQ(one[k].x, two[k].x) << k;
    ASSERT_EQ(one[k].y, two[k].y) << k;
    ASSERT_EQ(one[k].z, two[k].z) << k;
  }
}

}  // namespace
}  // namespace gouge
