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

}  // namespace
}  // namespace gouge
