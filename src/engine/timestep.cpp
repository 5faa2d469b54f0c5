#include "engine/timestep.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "engine/run_parameters.h"
#include "physics/material.h"

namespace gouge {

double linear_normal_stiffness_n_per_m(const SimulationConfig& config, double mean_radius_m) {
  // Radius-scaled springs: the stiffness of two mean particles, E (2 r_mean) / 4.
  if (config.contact.normal_stiffness_modulus_pa > 0.0) return 0.5 * config.contact.normal_stiffness_modulus_pa * mean_radius_m;
  if (config.contact.normal_stiffness_n_per_m > 0.0) return config.contact.normal_stiffness_n_per_m;
  const auto& m = config.material;
  const double youngs = physics::youngs_modulus_pa(m.shear_modulus_pa, m.poisson_ratio);
  const double ystar = physics::effective_youngs_modulus_pa(youngs, m.poisson_ratio);
  const double rstar = 0.5 * mean_radius_m;
  return 4.0 / 3.0 * ystar * std::sqrt(rstar * 0.01 * mean_radius_m);
}

double default_timestep_s(const SimulationConfig& config, double min_radius_m, double min_mass_kg,
                          double mean_radius_m) {
  if (config.run.timestep_s > 0.0) return config.run.timestep_s;
  const auto& m = config.material;
  const double rayleigh_step =
      config.run.timestep_safety *
      physics::rayleigh_time_s(min_radius_m, m.density_kg_m3, m.shear_modulus_pa, m.poisson_ratio);
  if (config.contact.model != ContactModel::linear) return rayleigh_step;
  // With the default stiffness (sqrt(m_min / k_n) / T_R)^2 = (1 - nu) c^2 / (pi sqrt(0.005))
  // x r_min / r_mean, c = 0.1631 nu + 0.8766: 2.84 r_min / r_mean at nu = 0.25, so the Rayleigh
  // step stays the smaller one (and the bits of existing runs stay) unless r_min < 0.35 r_mean.
  // A stiffer spring (ESyS' k_n = E pi r / 2: 2.2e7 N/m at r = 250 um) needs the spring's step.
  const double spring_step =
      config.run.timestep_safety *
      std::sqrt(min_mass_kg / linear_normal_stiffness_n_per_m(config, mean_radius_m));
  return std::min(rayleigh_step, spring_step);
}

void check_timestep_is_stable(const SimulationConfig& config, const ShearCell& cell) {
  if (config.run.timestep_s <= 0.0) return;
  SimulationConfig at_limit = config;
  at_limit.run.timestep_s = 0.0;
  at_limit.run.timestep_safety = 1.0;
  const double limit_s = derive_run_parameters(at_limit, cell).dt_s;
  if (config.run.timestep_s <= limit_s) return;
  throw Error(fmt::format(
      "run.timestep_s = {:.4g} s is {:.3g} times the stable limit of this cell, {:.4g} s (the Rayleigh time of "
      "its smallest particle{}): the run would be unstable from its first impacts. Leave run.timestep_s at 0 "
      "(the default, run.timestep_safety = {} of the limit: {:.4g} s) or set it below {:.4g} s",
      config.run.timestep_s, config.run.timestep_s / limit_s, limit_s,
      cell.bonds.size() > 0 ? ", or the bonds' axial period" : "", config.run.timestep_safety,
      config.run.timestep_safety * limit_s, limit_s));
}

}  // namespace gouge
