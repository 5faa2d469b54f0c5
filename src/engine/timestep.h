#pragma once
// The default time step of a run: from the smallest particle and the stiffness of the law.
#include "core/simulation_config.h"
#include "model/shear_cell.h"

namespace gouge {

// The linear law's normal stiffness: contact.normal_stiffness_n_per_m, or when that is 0 the
// Hertz stiffness of two mean particles at 1 % of the radius of overlap.
double linear_normal_stiffness_n_per_m(const SimulationConfig& config, double mean_radius_m);

// run.timestep_s when set. Otherwise run.timestep_safety x the Rayleigh time of the smallest
// particle, and for the linear law at most run.timestep_safety x sqrt(m_min / k_n) (the spring's
// own time scale, O'Sullivan & Bray 2004), which a stiff spring makes the smaller one.
double default_timestep_s(const SimulationConfig& config, double min_radius_m, double min_mass_kg,
                          double mean_radius_m);

// Refuses a run.timestep_s above the stable limit of `cell` (throws gouge::Error naming the
// key, the value and the limit): the default time step at run.timestep_safety = 1, i.e. the
// Rayleigh time of the smallest particle (for the linear law at most sqrt(m_min / k_n), with
// bonds at most the bonds' axial period sqrt(m* / k_r)). Past it the explicit integration
// overshoots at the first impact and the state blows up.
void check_timestep_is_stable(const SimulationConfig& config, const ShearCell& cell);

}  // namespace gouge
