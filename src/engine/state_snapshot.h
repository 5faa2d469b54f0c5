#pragma once
// The snapshot (core/snapshot.h, docs/run-folder.md) of the current state of a simulation: all particles and
// every touching contact, with the force split into its normal and tangential parts.
#include "core/snapshot.h"
#include "engine/simulation.h"

namespace gouge {

Snapshot snapshot_of(const Simulation& sim, double shear_strain);

}  // namespace gouge
