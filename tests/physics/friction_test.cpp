// Friction and the tangential spring: a sphere sliding then rolling on a fixed plate particle
// (Coulomb cap while it slips, then v = omega r at 5/7 of the initial speed), G* and k_t against
// hand numbers and the period of a stuck contact, and no friction under a pulling normal force.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "physics/material.h"
#include "physics/restitution.h"
#include "test_cells.h"

namespace gouge {
namespace {

TEST(Friction, sliding_sphere_force_is_capped_at_mu_fn_then_rolls_at_five_sevenths) {
  SimulationConfig c;
  c.material.friction = 0.5;
  c.material.restitution = 0.2;
  c.run.timestep_s = 5e-9;
  c.run.max_overlap_fraction = 0.5;
  const double r = 250e-6, plate_r = 0.05;  // a huge fixed sphere as the plate
  const double g = 1000.0;
  const double m = physics::sphere_mass_kg(r, c.material.density_kg_m3);
  const double youngs = physics::youngs_modulus_pa(c.material.shear_modulus_pa, c.material.poisson_ratio);
  const double ystar = youngs / (2 * (1 - 0.0625));
  const double rstar = r * plate_r / (r + plate_r);
  // static overlap: 4/3 Y* sqrt(R*) d^1.5 = m g
  const double d_static = std::pow(m * g / (4.0 / 3.0 * ystar * std::sqrt(rstar)), 2.0 / 3.0);
  const double v0 = 0.05;
  std::vector<testing::Sphere> s = {
      {r, {0.25, 0.25, plate_r + r - d_static}, {v0, 0, 0}},
      {plate_r, {0.25, 0.25, 0.0}, {}, {}, Role::bottom}};
  Simulation sim = testing::make_simulation(c, s, {0.5, 0.5, 0.5});
  sim.set_body_acceleration({0, 0, -g});
  int sliding_samples = 0;
  double worst_cap_error = 0.0;
  bool slipping = true;
  for (int i = 0; i < 40000; ++i) {
    sim.step();
    const Vec3 v = sim.cell().particles.velocity_m_per_s[0];
    const Vec3 w = sim.cell().particles.angular_velocity_rad_per_s[0];
    const Vec3 f = sim.pairs().force_on_i_n[0];
    // contact point velocity of the sphere relative to the plate
    const double slip = v.x - w.y * r;  // v + w x (-r z)
    if (slipping && std::abs(slip) < 1e-4 * v0) slipping = false;
    if (slipping && i > 200 && slip > 0.1 * v0) {  // well inside the sliding phase
      ++sliding_samples;
      const Vec3 d = sim.cell().particles.position_m[0] - sim.cell().particles.position_m[1];
      const Vec3 n = d / norm(d);
      const double fn = std::abs(dot(f, n)), ft = norm(f - n * dot(f, n));
      worst_cap_error = std::max(worst_cap_error, std::abs(ft / (0.5 * fn) - 1.0));
    }
  }
  EXPECT_GT(sliding_samples, 1000);
  EXPECT_LT(worst_cap_error, 1e-6) << "|F_t| must equal mu F_n while slipping";
  const Vec3 v = sim.cell().particles.velocity_m_per_s[0];
  const Vec3 w = sim.cell().particles.angular_velocity_rad_per_s[0];
  EXPECT_FALSE(slipping);
  EXPECT_NEAR(v.x / v0, 5.0 / 7.0, 0.01);
  EXPECT_NEAR(w.y * r / v.x, 1.0, 0.01) << "rolling without slip: omega r = v";
}

// Hand numbers for two identical quartz-like spheres, Y = 55 GPa (G = 22 GPa), nu = 0.25:
// 1/G* = 2 x 2 (2 - nu)(1 + nu) / Y = 8.75 / 55 GPa, 1/Y* = 2 (1 - nu^2) / Y = 1.875 / 55 GPa;
// a rigid wall drops one of the two terms.
TEST(Friction, effective_moduli_match_hand_numbers_for_two_spheres_and_a_rigid_wall) {
  EXPECT_NEAR(physics::youngs_modulus_pa(22e9, 0.25), 55e9, 1.0);
  EXPECT_NEAR(physics::effective_shear_modulus_pa(55e9, 0.25), 6.285714e9, 1e3);
  EXPECT_NEAR(physics::effective_youngs_modulus_pa(55e9, 0.25), 29.333333e9, 1e3);
  EXPECT_NEAR(physics::wall_effective_shear_modulus_pa(55e9, 0.25), 12.571429e9, 1e3);
  EXPECT_NEAR(physics::wall_effective_youngs_modulus_pa(55e9, 0.25), 58.666667e9, 1e3);
}

// Those spheres with R* = 125 um at 1 um overlap: k_t = 8 G* sqrt(R* delta) = 5.62211e5 N/m
// (by hand: sqrt(1.25e-10) = 1.118034e-5).
constexpr double kHandTangentialStiffness = 5.62211e5;

physics::HertzMindlinParams quartz_pair(double friction, double damping_factor) {
  return {physics::effective_youngs_modulus_pa(55e9, 0.25),
          physics::effective_shear_modulus_pa(55e9, 0.25), friction, damping_factor};
}

TEST(Friction, tangential_force_grows_elastically_below_the_coulomb_limit) {
  const physics::HertzMindlinParams p = quartz_pair(0.5, 0.0);
  physics::ContactState s{{0, 0, 1}, 1e-6, 1.25e-4, 1e-7, {1e-3, 0, 0}, 1e-9};
  Vec3 spring{};
  physics::ContactForce f{};
  for (int i = 0; i < 100; ++i) f = physics::hertz_mindlin_force(p, s, spring);
  // 100 steps of 1e-9 s at 1 mm/s: a 1e-10 m tangential spring
  EXPECT_NEAR(f.tangential_n.x / (-kHandTangentialStiffness * 1e-10), 1.0, 1e-5);
  EXPECT_LT(std::abs(f.tangential_n.x), 0.5 * norm(f.normal_n));
}

// A mass on a stuck (undamped) contact at fixed overlap oscillates tangentially with period
// 2 pi sqrt(m / k_t): the period, measured from the velocity's zero crossings, against the
// hand-computed stiffness.
TEST(Friction, stuck_contact_oscillates_tangentially_at_the_mindlin_period) {
  const physics::HertzMindlinParams p = quartz_pair(0.5, 0.0);
  const double mass = 1e-7, dt = 1e-10;
  physics::ContactState s{{0, 0, 1}, 1e-6, 1.25e-4, mass, {}, dt};
  Vec3 spring{};
  double v = 1e-3, previous_v = v;
  std::vector<double> down_crossings;
  for (int i = 0; i < 200'000 && down_crossings.size() < 4; ++i) {
    s.relative_velocity = {v, 0, 0};
    const physics::ContactForce f = physics::hertz_mindlin_force(p, s, spring);
    ASSERT_LT(norm(f.tangential_n), 0.5 * norm(f.normal_n)) << "must stay stuck";
    v += f.tangential_n.x / mass * dt;
    if (previous_v > 0 && v <= 0) down_crossings.push_back((i + previous_v / (previous_v - v)) * dt);
    previous_v = v;
  }
  ASSERT_EQ(down_crossings.size(), 4u);
  const double period = (down_crossings[3] - down_crossings[0]) / 3.0;
  const double expected = 2.0 * std::numbers::pi * std::sqrt(mass / kHandTangentialStiffness);
  EXPECT_NEAR(period / expected, 1.0, 1e-3);
}

// Fast unloading: the dashpot outweighs the spring and the normal force pulls (kept, as
// LIGGGHTS without limitForce, so that the rebound is the configured e); friction then has
// nothing to act on, however loaded the tangential spring.
TEST(Friction, no_friction_while_the_normal_force_pulls_in_either_law) {
  const double mass = 1e-7;
  // separating at 1 m/s along the normal and sliding at 1 m/s, 1 nm of overlap left
  const physics::ContactState s{{0, 0, 1}, 1e-9, 1.25e-4, mass, {1.0, 0, 1.0}, 1e-9};
  const physics::HertzMindlinParams hertz =
      quartz_pair(0.5, physics::liggghts_hertz_damping_factor(0.5));
  const physics::LinearSpringDashpotParams linear{2e5, 1e5, 0.5,
                                                  physics::linear_damping_ratio_for_restitution(0.5)};
  for (bool is_hertz : {true, false}) {
    SCOPED_TRACE(is_hertz ? "hertz" : "linear");
    Vec3 spring{1e-7, 0, 0};  // loaded earlier in the contact
    const physics::ContactForce f = is_hertz ? physics::hertz_mindlin_force(hertz, s, spring)
                                             : physics::linear_spring_dashpot_force(linear, s, spring);
    const double fn = dot(f.normal_n, s.normal);
    EXPECT_LT(fn, 0.0) << "the dashpot pulls at the end of a fast unloading";
    EXPECT_EQ(norm(f.tangential_n), 0.0) << "|F_t| <= mu max(F_n, 0) = 0";
  }
}

// The same in a whole impact: a grain hitting a fixed plate particle obliquely slides through
// the contact; at every step |F_t| <= mu max(F_n, 0), and some steps do pull.
TEST(Friction, oblique_impact_never_has_friction_beyond_mu_times_the_compressive_force) {
  for (auto model : {ContactModel::hertz_mindlin, ContactModel::linear}) {
    SCOPED_TRACE(model == ContactModel::linear ? "linear" : "hertz");
    SimulationConfig c;
    c.material.friction = 0.5;
    c.material.restitution = 0.3;
    c.contact.model = model;
    c.contact.normal_stiffness_n_per_m = 2e5;
    c.run.timestep_s = 1e-9;
    c.run.max_overlap_fraction = 0.5;
    const double r = 250e-6;
    std::vector<testing::Sphere> spheres = {
        {r, {0.005, 0.005, 2 * r + 1e-7}, {1.0, 0, -1.0}},
        {r, {0.005, 0.005, 0.0}, {}, {}, Role::bottom}};
    Simulation sim = testing::make_simulation(c, spheres, {0.01, 0.01, 0.01});
    int touching_steps = 0, pulling_steps = 0;
    double worst_excess = 0.0;
    for (int i = 0; i < 20000; ++i) {
      sim.step();
      if (sim.pairs().size() == 0) continue;
      const Vec3 f = sim.pairs().force_on_i_n[0];
      if (norm(f) == 0.0) continue;
      ++touching_steps;
      Vec3 d = sim.cell().particles.position_m[sim.pairs().i[0]] - sim.cell().particles.position_m[sim.pairs().j[0]];
      const Vec3 n = d / norm(d);
      const double fn = dot(f, n), ft = norm(f - n * fn);
      if (fn < 0) ++pulling_steps;
      // rounding of the decomposition: 1e-12 of the force
      worst_excess = std::max(worst_excess, ft - 0.5 * std::max(fn, 0.0) - 1e-12 * norm(f));
    }
    EXPECT_GT(touching_steps, 100);
    EXPECT_GT(pulling_steps, 0);
    EXPECT_LE(worst_excess, 0.0);
  }
}

TEST(Friction, spring_is_rotated_into_the_new_tangent_plane_keeping_its_length) {
  Vec3 spring{1e-6, 0, 0};
  const Vec3 tilted_normal = Vec3{0.1, 0, 1} / std::sqrt(1.01);
  physics::rotate_into_tangent_plane(spring, tilted_normal);
  EXPECT_NEAR(dot(spring, tilted_normal), 0.0, 1e-20);
  EXPECT_NEAR(norm(spring), 1e-6, 1e-18);
}

}  // namespace
}  // namespace gouge
