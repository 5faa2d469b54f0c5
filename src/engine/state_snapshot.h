#pragma once
// The snapshot (core/snapshot.h, docs/run-folder.md) of the current state of a simulation: all particles and
// every touching contact, with the force split into its normal and tangential parts, in the
// order of engine/whole_state (the same file for any rank count). Collective: the snapshot is
// on rank 0, empty on the others.
#include "core/snapshot.h"
#include "engine/simulation.h"

namespace gouge {

Snapshot snapshot_of(const Simulation& sim, double shear_strain);

// The same through gather_whole_state (what a checkpoint gathers), on any rank count; on one
// rank of spheres snapshot_of reads the state directly instead, with the same result
// (tests/engine/state_snapshot_test.cpp), in a fraction of the time.
Snapshot snapshot_of_gathered(const Simulation& sim, double shear_strain);

}  // namespace gouge
