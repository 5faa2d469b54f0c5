// A grain hitting a plate particle or a side wall head-on, against Hertz theory and the
// configured restitution. Both targets are immovable: m* is the grain's own mass. A plate
// particle is a sphere of the same material (R* = r/2 for equal radii, Y* = Y / (2 (1 - nu^2)));
// a side wall is rigid and flat (R* = r, Y* = Y / (1 - nu^2)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "test_cells.h"

namespace gouge {
namespace {

enum class Target { plate_particle, side_wall };

struct Impact {
  double contact_time_s = 0.0, max_overlap_m = 0.0, rebound_speed_m_per_s = 0.0;
};

constexpr double kRadius = 250e-6;

// The grain moves along -y at v0 onto the target (a fixed plate particle of its size, or the
// wall at y = 0), from a gap of 1 um.
Impact run_impact(const SimulationConfig& config, Target target, double v0) {
  const double gap = 1e-6, plate_y = 0.004;
  const bool wall = target == Target::side_wall;
  const double reach = wall ? kRadius : 2.0 * kRadius;  // centre distance at first touch
  const double target_y = wall ? 0.0 : plate_y;
  std::vector<testing::Sphere> spheres = {{kRadius, {0.005, target_y + reach + gap, 0.0}, {0, -v0, 0}}};
  if (!wall) spheres.push_back({kRadius, {0.005, plate_y, 0.0}, {}, {}, Role::bottom});
  Simulation sim = testing::make_simulation(config, spheres, {0.01, 0.01, 0.01}, /*periodic_y=*/!wall);
  Impact out;
  bool touching = false;
  double t_start = 0.0, previous = -gap;
  for (int i = 0; i < 1'000'000; ++i) {
    sim.step();
    const double overlap = reach - (sim.cell().particles.position_m[0].y - target_y);
    // contact start and end interpolated within the step
    const double crossing = sim.time_s() - sim.dt_s() * overlap / (overlap - previous);
    if (!touching && overlap > 0) {
      touching = true;
      t_start = crossing;
    }
    if (touching) out.max_overlap_m = std::max(out.max_overlap_m, overlap);
    if (touching && overlap <= 0) {
      out.contact_time_s = crossing - t_start;
      break;
    }
    previous = overlap;
  }
  out.rebound_speed_m_per_s = sim.cell().particles.velocity_m_per_s[0].y;
  return out;
}

// Hand-written Hertz quantities of the default quartz-like material (G = 22 GPa, nu = 0.25:
// Y = 2 G (1 + nu) = 55 GPa).
constexpr double kYoungs = 55e9, kPoisson = 0.25;
double grain_mass() { return 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3) * 2650.0; }
double effective_youngs(Target t) {
  const double one_side = kYoungs / (1.0 - kPoisson * kPoisson);
  return t == Target::side_wall ? one_side : 0.5 * one_side;
}
double effective_radius(Target t) { return t == Target::side_wall ? kRadius : 0.5 * kRadius; }

TEST(PlateAndWallImpact, hertz_max_overlap_and_contact_time_use_the_grain_mass_and_a_rigid_wall) {
  for (Target target : {Target::plate_particle, Target::side_wall}) {
    for (double v0 : {0.1, 1.0}) {
      SCOPED_TRACE(std::string(target == Target::side_wall ? "wall" : "plate") + " v0 " + std::to_string(v0));
      const Impact r = run_impact(testing::frictionless_elastic_config(1e-9), target, v0);
      const double m = grain_mass(), ys = effective_youngs(target), rs = effective_radius(target);
      const double dmax = std::pow(15.0 * m * v0 * v0 / (16.0 * ys * std::sqrt(rs)), 0.4);
      const double tc = 2.868 * std::pow(m * m / (rs * ys * ys * v0), 0.2);
      EXPECT_NEAR(r.max_overlap_m / dmax, 1.0, 0.01);
      EXPECT_NEAR(r.contact_time_s / tc, 1.0, 0.01);
      EXPECT_NEAR(r.rebound_speed_m_per_s / v0, 1.0, 1e-3);
    }
  }
}

TEST(PlateAndWallImpact, hertz_rebound_matches_the_restitution_for_both_damping_calibrations) {
  for (Target target : {Target::plate_particle, Target::side_wall}) {
    for (auto damping : {DampingCalibration::exact, DampingCalibration::liggghts}) {
      for (double e : {0.3, 0.5, 0.8}) {
        SCOPED_TRACE(std::string(target == Target::side_wall ? "wall" : "plate") + " e " + std::to_string(e));
        SimulationConfig c = testing::frictionless_elastic_config(1e-9);
        c.material.restitution = e;
        c.contact.damping = damping;
        EXPECT_NEAR(run_impact(c, target, 1.0).rebound_speed_m_per_s, e, 0.01 * e);
      }
    }
  }
}

TEST(PlateAndWallImpact, linear_rebound_and_contact_time_match_the_damped_oscillator_of_the_grain_mass) {
  for (Target target : {Target::plate_particle, Target::side_wall}) {
    SCOPED_TRACE(target == Target::side_wall ? "wall" : "plate");
    SimulationConfig c = testing::frictionless_elastic_config(1e-9);
    c.contact.model = ContactModel::linear;
    c.contact.normal_stiffness_n_per_m = 2e5;
    c.material.restitution = 0.5;
    const double v0 = 0.5;
    const Impact r = run_impact(c, target, v0);
    const double ln_e = std::log(0.5);
    const double zeta = -ln_e / std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e);
    const double omega0 = std::sqrt(2e5 / grain_mass());
    const double tc = std::numbers::pi / (omega0 * std::sqrt(1 - zeta * zeta));
    EXPECT_NEAR(r.contact_time_s / tc, 1.0, 0.01);
    EXPECT_NEAR(r.rebound_speed_m_per_s / v0, 0.5, 0.005);
  }
}

}  // namespace
}  // namespace gouge
