#pragma once
// The snapshot (core/snapshot.h, docs/run-folder.md) of the current state of a simulation: all particles and
// every touching contact, with the force split into its normal and tangential parts, in the
// order of engine/whole_state (the same file for any rank count). Collective: the snapshot is
// on rank 0, empty on the others.
#include "core/snapshot.h"
#include "engine/simulation.h"

namespace gouge {

Snapshot snapshot_of(const Simulation& sim, double shear_strain);

}  // namespace gouge
