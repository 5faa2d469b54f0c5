// The default time step follows the contact law: the Rayleigh step for Hertz (unchanged), and
// for the linear law at most 0.2 sqrt(m_min / k_n), which a stiff spring needs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/timestep.h"
#include "io/config_toml.h"
#include "model/psd.h"
#include "model/shear_cell.h"
#include "physics/material.h"
#include "two_sphere_impact.h"

namespace gouge {
namespace {

double rayleigh_step(const SimulationConfig& c, double radius) {
  return c.run.timestep_safety * physics::rayleigh_time_s(radius, c.material.density_kg_m3,
                                                          c.material.shear_modulus_pa,
                                                          c.material.poisson_ratio);
}

// T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766) for R = 206 um, rho = 2650, G = 22 GPa,
// nu = 0.25, by hand: pi 206e-6 = 6.47168e-4, sqrt(2650 / 22e9) = 3.47066e-4, denominator
// 0.917375: T_R = 2.44840e-7 s, and the default step 0.2 T_R = 4.8968e-8 s.
TEST(DefaultTimestep, rayleigh_time_of_a_206_um_quartz_grain_matches_the_hand_number) {
  EXPECT_NEAR(physics::rayleigh_time_s(206e-6, 2650, 22e9, 0.25), 2.44840e-7, 1e-11);
}

TEST(DefaultTimestep, hertz_is_the_rayleigh_step_whatever_the_linear_stiffness) {
  SimulationConfig c;
  c.contact.normal_stiffness_n_per_m = 1e12;  // a linear-law key: Hertz ignores it
  const double r = 206e-6;
  EXPECT_NEAR(default_timestep_s(c, r, physics::sphere_mass_kg(r, 2650), 250e-6), 4.8968e-8, 1e-12);
  c.run.timestep_s = 3e-9;
  EXPECT_EQ(default_timestep_s(c, r, physics::sphere_mass_kg(r, 2650), 250e-6), 3e-9);
}

// The default stiffness (Hertz at 1 % overlap of two mean grains) gives
// (sqrt(m_min / k_n) / T_R)^2 = 2.84 r_min / r_mean at nu = 0.25: the Rayleigh step wins above
// r_min = 0.352 r_mean, the spring's below.
TEST(DefaultTimestep, default_linear_stiffness_takes_the_spring_step_only_below_0_35_r_mean) {
  SimulationConfig c;
  c.contact.model = ContactModel::linear;
  const double r_mean = 250e-6;
  const double k = linear_normal_stiffness_n_per_m(c, r_mean);
  EXPECT_NEAR(k, 6.914e5, 1e2);
  for (double fraction : {0.2, 0.3, 0.5, 0.824}) {
    const double r = fraction * r_mean, m = physics::sphere_mass_kg(r, c.material.density_kg_m3);
    const double spring = c.run.timestep_safety * std::sqrt(m / k);
    EXPECT_NEAR(std::pow(spring / rayleigh_step(c, r), 2) / fraction, 2.8415, 1e-3);
    EXPECT_EQ(default_timestep_s(c, r, m, r_mean), std::min(spring, rayleigh_step(c, r)));
  }
  EXPECT_LT(default_timestep_s(c, 0.34 * r_mean, physics::sphere_mass_kg(0.34 * r_mean, 2650), r_mean),
            rayleigh_step(c, 0.34 * r_mean));
  EXPECT_EQ(default_timestep_s(c, 0.36 * r_mean, physics::sphere_mass_kg(0.36 * r_mean, 2650), r_mean),
            rayleigh_step(c, 0.36 * r_mean));
}

// The default cell (gaussian 500 +- 44 um, truncated at 2 sigma: r_min / r_mean about 0.82)
// with the default linear stiffness keeps the bits of its time step: the one of the Hertz run.
TEST(DefaultTimestep, default_cell_with_the_linear_law_keeps_the_rayleigh_step) {
  const std::vector<std::string> small = {"cell.particles=400", "cell.length_x_diameters=8",
                                          "cell.width_y_diameters=5"};
  auto linear_set = small;
  linear_set.push_back("contact.model=linear");
  const SimulationConfig hertz = parse_config_text("", "<test>", small);
  const SimulationConfig linear = parse_config_text("", "<test>", linear_set);
  auto dt_of = [](const SimulationConfig& c) {
    const auto d = sample_diameters(c.psd, c.cell.particles, c.seed);
    return Simulation(c, build_shear_cell(c, d, psd_mean_diameter(c.psd))).dt_s();
  };
  const double dt = dt_of(hertz);
  EXPECT_EQ(dt_of(linear), dt);
  EXPECT_GT(dt, 0.2 * physics::rayleigh_time_s(0.5 * psd_min_diameter(hertz.psd), 2650, 22e9, 0.25));
  EXPECT_LT(dt, 0.2 * physics::rayleigh_time_s(0.5 * psd_mean_diameter(hertz.psd), 2650, 22e9, 0.25));
}

// ESyS-Particle's scaled stiffness k_n = E pi r / 2 (2.2e7 N/m for 500 um quartz): the Rayleigh
// step would resolve a contact in under 5 steps; the default step resolves it in 11. What is left
// is the integrator's first-order error (the dashpot's half-step velocities, the force jump at
// separation): measured -2.2 % in e and -3.4 % in the contact time at e = 0.5, -0.2 % and -1.35 %
// at e = 0.8; the Rayleigh step gives -15 % and -6 to -8 % in the contact time.
TEST(LinearImpact, stiff_spring_at_the_default_time_step_matches_the_damped_oscillator) {
  struct Case {
    double restitution, restitution_tolerance, contact_time_tolerance;
  };
  for (const Case& k : {Case{0.5, 0.025, 0.04}, Case{0.8, 0.02, 0.02}}) {
    SCOPED_TRACE(k.restitution);
    SimulationConfig c = testing::frictionless_elastic_config(0.0);  // 0: the default step
    c.contact.model = ContactModel::linear;
    c.contact.normal_stiffness_n_per_m = 2e7;
    c.material.restitution = k.restitution;
    const double radius = 250e-6, v0 = 0.5;
    const double m = physics::sphere_mass_kg(radius, c.material.density_kg_m3);
    const double ln_e = std::log(k.restitution);
    const double zeta = -ln_e / std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e);
    const double omega0 = std::sqrt(c.contact.normal_stiffness_n_per_m / (0.5 * m));
    const double tc = std::numbers::pi / (omega0 * std::sqrt(1 - zeta * zeta));
    EXPECT_LT(tc / rayleigh_step(c, radius), 5.0) << "steps per contact at the old default step";

    const testing::ImpactResult r = testing::run_impact(c, radius, v0);
    EXPECT_DOUBLE_EQ(r.dt_s, 0.2 * std::sqrt(m / c.contact.normal_stiffness_n_per_m));
    EXPECT_GT(tc / r.dt_s, 11.0);
    ASSERT_GT(r.contact_time_s, 0.0) << "the spheres never separated";
    EXPECT_NEAR(r.rebound_speed_m_per_s / v0 / k.restitution, 1.0, k.restitution_tolerance);
    EXPECT_NEAR(r.contact_time_s / tc, 1.0, k.contact_time_tolerance);

    SimulationConfig old = c;
    old.run.timestep_s = rayleigh_step(c, radius);
    const testing::ImpactResult o = testing::run_impact(old, radius, v0);
    EXPECT_GT(std::abs(o.contact_time_s / tc - 1.0), 0.05) << "the old default step";
  }
}

}  // namespace
}  // namespace gouge
