#pragma once
// The numbers a run derives from its configuration and its cell, derived in one place, once:
// the Simulation runs on them and resolved_config writes them back to config.toml, so the two
// cannot disagree. With bonds, their axial stiffness bounds the time step too.
#include "core/simulation_config.h"
#include "engine/contact_law.h"
#include "engine/plate_control.h"
#include "model/shear_cell.h"
#include "physics/brittle_beam_bond.h"

namespace gouge {

struct RunParameters {
  double dt_s = 0.0;
  double rayleigh_time_s = 0.0;  // of the smallest gouge particle
  ContactLaw law;                // grain-grain and grain-plate contacts
  ContactLaw wall_law;           // grain-side wall contacts: R* = r_i, m* = m_i, a rigid wall
  double servo_layer_modulus_pa = 0.0;
  ServoParams servo;
  double neighbour_skin_m = 0.0;
  double ghost_reach_m = 0.0;     // twice the largest radius plus the skin (or 1.5 x the longest bond)
  double sort_cell_size_m = 0.0;  // the spatial sort's grid (the same as the reach)
  double max_overlap_fraction_limit = 0.25;
  bool balance_bricks = true;
  physics::BrittleBeamParams bond_law;  // the bonds of breakable grains (unused without bonds)
  // With bonds: run.timestep_safety x min over the bonds of sqrt(m* / k_r), the period of the
  // stiffest bond's axial oscillation over 2 pi (0 without bonds); dt is at most this.
  double bond_timestep_s = 0.0;
};

// From the configuration and the whole cell (every rank passes the same cell: the same numbers).
RunParameters derive_run_parameters(const SimulationConfig& config, const ShearCell& cell);

}  // namespace gouge
