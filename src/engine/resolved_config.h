#pragma once
// The resolved configuration of a run (RUN_DIR/config.toml): the given one with every "auto"
// value (0: derive it) replaced by the value the run derived, so that the file says what the
// run used and repeats it bit for bit. And the way back: whether a run folder holds the run
// that a configuration asks for.
#include "core/simulation_config.h"
#include "engine/simulation.h"

namespace gouge {

// `given` with the values `sim` derived when it was built: run.timestep_s,
// loading.servo_layer_modulus_pa, plates.particle_diameter_m and, for the linear law,
// contact.normal_stiffness_n_per_m. loading.shear_velocity_m_per_s is known only once
// compaction has ended (it follows from the compacted thickness): the run fills it in then.
SimulationConfig resolved_config(const SimulationConfig& given, const Simulation& sim);

// `resolved` with every derived value put back to 0 where `given` leaves it to be derived.
SimulationConfig undo_derived_values(const SimulationConfig& resolved, const SimulationConfig& given);

// Whether `resolved` (a run folder's config.toml) is `given` with some or all of its auto
// values filled in by a run.
bool same_run_configuration(const SimulationConfig& given, const SimulationConfig& resolved);

}  // namespace gouge
