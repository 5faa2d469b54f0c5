// Two-sphere normal impact against Hertz theory (docs/engine.md).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/material.h"
#include "two_sphere_impact.h"

namespace gouge {
namespace {

using testing::ImpactResult;
using testing::run_impact;

struct HertzTheory {
  double max_overlap_m, contact_time_s;
};

HertzTheory theory(const SimulationConfig& c, double radius, double v0) {
  const double youngs = physics::youngs_modulus_pa(c.material.shear_modulus_pa, c.material.poisson_ratio);
  const double ystar = youngs / (2.0 * (1.0 - c.material.poisson_ratio * c.material.poisson_ratio));
  const double rstar = radius / 2.0;
  const double mstar = physics::sphere_mass_kg(radius, c.material.density_kg_m3) / 2.0;
  const double dmax = std::pow(15.0 * mstar * v0 * v0 / (16.0 * ystar * std::sqrt(rstar)), 0.4);
  const double tc = 2.868 * std::pow(mstar * mstar / (rstar * ystar * ystar * v0), 0.2);
  return {dmax, tc};
}

TEST(HertzImpact, contact_time_and_max_overlap_match_theory_within_one_percent) {
  for (double v0 : {0.1, 1.0, 5.0}) {
    SimulationConfig c = testing::frictionless_elastic_config(1e-9);
    const double radius = 250e-6;
    const ImpactResult r = run_impact(c, radius, v0);
    const HertzTheory t = theory(c, radius, v0);
    EXPECT_NEAR(r.max_overlap_m / t.max_overlap_m, 1.0, 0.01) << "v0 = " << v0;
    EXPECT_NEAR(r.contact_time_s / t.contact_time_s, 1.0, 0.01) << "v0 = " << v0;
    // elastic: the spheres leave at the speed they came in
    EXPECT_NEAR(r.rebound_speed_m_per_s / v0, 1.0, 1e-3);
  }
}

TEST(HertzImpact, rebound_speed_matches_the_restitution_coefficient) {
  for (double e : {0.3, 0.5, 0.8}) {
    for (auto damping : {DampingCalibration::exact, DampingCalibration::liggghts}) {
      SimulationConfig c = testing::frictionless_elastic_config(1e-9);
      c.material.restitution = e;
      c.contact.damping = damping;
      const ImpactResult r = run_impact(c, 250e-6, 1.0);
      EXPECT_NEAR(r.rebound_speed_m_per_s / 1.0, e, 0.01 * e) << "e = " << e;
    }
  }
}

TEST(LinearImpact, contact_time_and_restitution_match_the_damped_oscillator) {
  SimulationConfig c = testing::frictionless_elastic_config(1e-9);
  c.contact.model = ContactModel::linear;
  c.contact.normal_stiffness_n_per_m = 2e5;
  c.material.restitution = 0.6;
  const double radius = 250e-6;
  const ImpactResult r = run_impact(c, radius, 0.5);
  const double mstar = physics::sphere_mass_kg(radius, c.material.density_kg_m3) / 2.0;
  const double zeta = -std::log(0.6) / std::sqrt(M_PI * M_PI + std::log(0.6) * std::log(0.6));
  const double omega0 = std::sqrt(c.contact.normal_stiffness_n_per_m / mstar);
  const double tc = M_PI / (omega0 * std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(r.contact_time_s / tc, 1.0, 0.01);
  EXPECT_NEAR(r.rebound_speed_m_per_s / 0.5, 0.6, 0.006);
}

// ESyS-Particle's radius-scaled springs: two unequal spheres meet a spring k = E (r1 + r2) / 4, so
// the undamped contact lasts pi sqrt(m* / k) and the rebound is elastic. (For equal spheres
// E (r1 + r2)/4 = E R*, so unequal radii are what tell the sum from the effective radius.)
TEST(LinearImpact, radius_scaled_springs_of_unequal_spheres_give_the_oscillator_of_their_own_stiffness) {
  SimulationConfig c = testing::frictionless_elastic_config(1e-9);
  c.contact.model = ContactModel::linear;
  c.contact.normal_stiffness_modulus_pa = 55e9;
  c.contact.normal_stiffness_n_per_m = 1.0;  // unused when the modulus is given
  const double r1 = 150e-6, r2 = 300e-6, v0 = 0.5, gap = 1e-6;
  const std::vector<testing::Sphere> spheres = {
      {r1, {0.01 - r1 - gap, 0.005, 0.0}, {0.5 * v0, 0, 0}},
      {r2, {0.01 + r2 + gap, 0.005, 0.0}, {-0.5 * v0, 0, 0}}};
  Simulation sim = testing::make_simulation(c, spheres, {0.02, 0.01, 0.01});
  double t_start = -1.0, t_end = -1.0, prev = -gap;
  for (int i = 0; i < 2'000'000 && t_end < 0; ++i) {
    sim.step();
    const auto& x = sim.cell().particles.position_m;
    const double overlap = r1 + r2 - (x[1].x - x[0].x);
    const double crossing = sim.time_s() - sim.dt_s() * overlap / (overlap - prev);
    if (t_start < 0 && overlap > 0) t_start = crossing;
    else if (t_start >= 0 && overlap <= 0) t_end = crossing;
    prev = overlap;
  }
  ASSERT_GT(t_end, 0.0);
  const double m1 = physics::sphere_mass_kg(r1, c.material.density_kg_m3);
  const double m2 = physics::sphere_mass_kg(r2, c.material.density_kg_m3);
  const double mstar = m1 * m2 / (m1 + m2);
  const double k = 55e9 * (r1 + r2) / 4.0;  // 6.1875e6 N/m
  EXPECT_NEAR((t_end - t_start) / (M_PI * std::sqrt(mstar / k)), 1.0, 0.005);
  const auto& v = sim.cell().particles.velocity_m_per_s;
  EXPECT_NEAR((v[1].x - v[0].x) / v0, 1.0, 1e-3);
}

}  // namespace
}  // namespace gouge
