#include "engine/resolved_config.h"

#include <array>
#include <variant>

#include "io/config_toml.h"

namespace gouge {

namespace {

// Every key that a run derives when the configuration leaves it at 0.
std::array<double*, 5> derived_values(SimulationConfig& c) {
  return {&c.run.timestep_s, &c.loading.shear_velocity_m_per_s, &c.loading.servo_layer_modulus_pa,
          &c.plates.particle_diameter_m, &c.contact.normal_stiffness_n_per_m};
}

}  // namespace

SimulationConfig resolved_config(const SimulationConfig& given, const Simulation& sim) {
  SimulationConfig c = given;
  c.run.timestep_s = sim.dt_s();
  c.loading.servo_layer_modulus_pa = sim.parameters().servo_layer_modulus_pa;
  c.plates.particle_diameter_m = sim.cell().plate_diameter_m;
  if (const auto* linear = std::get_if<LinearSpringDashpotLaw>(&sim.law()))
    c.contact.normal_stiffness_n_per_m = linear->params.normal_stiffness_n_per_m;
  return c;
}

SimulationConfig undo_derived_values(const SimulationConfig& resolved, const SimulationConfig& given) {
  SimulationConfig c = resolved;
  SimulationConfig as_given = given;
  const auto derived = derived_values(c);
  const auto wanted = derived_values(as_given);
  for (std::size_t k = 0; k < derived.size(); ++k)
    if (*wanted[k] == 0.0) *derived[k] = 0.0;
  return c;
}

bool same_run_configuration(const SimulationConfig& given, const SimulationConfig& resolved) {
  // The TOML text compares every key, with every digit.
  return config_to_toml(undo_derived_values(resolved, given)) == config_to_toml(given);
}

}  // namespace gouge
