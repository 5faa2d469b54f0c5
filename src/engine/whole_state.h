#pragma once
// The whole state of a simulation in one place, in an order that does not depend on how many
// ranks ran it or how they numbered their slots: gouge, bottom plate, top plate, each in the
// cells of the spatial sort (z, y, x) and by global id within a cell; the pairs by (i, j) in
// those slots. What checkpoints store and snapshots show.
#include <vector>

#include "engine/contact_forces.h"
#include "engine/pair_list.h"
#include "model/bond_list.h"
#include "model/shear_cell.h"
#include "physics/brittle_beam_bond.h"

namespace gouge {

class Simulation;

struct WholeState {
  ShearCell cell;
  PairList pairs;     // i, j and the fields of for_each_field (pair_list.h)
  WallHistory walls;  // empty when the box has no side walls
  BondList bonds;     // the intact bonds of breakable grains
  std::vector<physics::BondForce> bond_forces;  // per bond of `bonds`: its last pass's (snapshots)
  bool bond_broke_in_last_step = false;  // (then the next step builds the Verlet list)
  std::vector<Vec3> neighbour_reference_m;  // empty when the next step rebuilds anyway
};

// Collective: every rank calls it; the state is filled on rank 0 (empty elsewhere).
WholeState gather_whole_state(const Simulation& sim);

}  // namespace gouge
