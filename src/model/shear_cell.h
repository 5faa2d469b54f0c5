#pragma once
// The initial state of a shear cell: a loose random packing of gouge particles between two
// rough plates (a jittered square monolayer of spheres each), in a box periodic in x.
#include <cstdint>

#include "core/snapshot.h"
#include "model/bond_list.h"
#include "model/particle_store.h"
#include "core/simulation_config.h"

namespace gouge {

struct ShearCell {
  ParticleStore particles;  // gouge particles first, then bottom plate, then top plate
  Box box;                  // x (and y if periodic) periodic; z spans the plates
  std::size_t gouge_count = 0;
  std::size_t bottom_begin = 0, bottom_end = 0, top_begin = 0, top_end = 0;
  double mean_diameter_m = 0.0;   // of the gouge (the PSD's mean: sets box and inertial number)
  double plate_diameter_m = 0.0;
  BondList bonds;  // breakable grains: the bonds made at build (none for spherical grains)
};

// Builds the cell for `config` from the sampled gouge diameters (any order).
ShearCell build_shear_cell(const SimulationConfig& config, const std::vector<double>& diameters_m,
                           double mean_diameter_m);

}  // namespace gouge
