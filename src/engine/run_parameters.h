#pragma once
// The numbers a run derives from its configuration and its cell, derived in one place, once:
// the Simulation runs on them and resolved_config writes them back to config.toml, so the two
// cannot disagree. (The bonds' stiffness will bound the time step here too.)
#include "core/simulation_config.h"
#include "engine/contact_law.h"
#include "engine/plate_control.h"
#include "model/shear_cell.h"

namespace gouge {

struct RunParameters {
  double dt_s = 0.0;
  double rayleigh_time_s = 0.0;  // of the smallest gouge particle
  ContactLaw law;                // grain-grain and grain-plate contacts
  ContactLaw wall_law;           // grain-side wall contacts: R* = r_i, m* = m_i, a rigid wall
  double servo_layer_modulus_pa = 0.0;
  ServoParams servo;
  double neighbour_skin_m = 0.0;
  double ghost_reach_m = 0.0;     // twice the largest radius plus the skin
  double sort_cell_size_m = 0.0;  // the spatial sort's grid (the same as the reach)
  double max_overlap_fraction_limit = 0.25;
  bool balance_bricks = true;
};

// From the configuration and the whole cell (every rank passes the same cell: the same numbers).
RunParameters derive_run_parameters(const SimulationConfig& config, const ShearCell& cell);

}  // namespace gouge
