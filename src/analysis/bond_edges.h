#pragma once
// The particle-level force network of breakable grains with its bonds in it (docs/analysis.md,
// "Force networks of breakable grains"): every intact bond between two gouge particles becomes
// one more contact of the snapshot, so that the contact graph, the sweep and the clusters take
// it as an edge unchanged.
#include <cstddef>

#include "core/snapshot.h"

namespace gouge::analysis {

struct BondedParticleNetwork {
  Snapshot snapshot;          // the contacts, then one contact per bond; no bonds left
  std::size_t bond_edges = 0; // bonds that became contacts (both ends gouge particles)
};

// A bond's contact force is its whole force on id_i (bonds/force_on_i), split into its part
// along the bond (force_normal: what --force normal measures, the axial load in tension or
// compression) and the rest (force_tangential); its branch is the minimum image of the two
// centres. Bonds to plate particles join nothing, as for fragments. Throws gouge::Error when
// the snapshot has bonds but not their forces, or a bond names a particle it does not hold.
BondedParticleNetwork with_bonds_as_contacts(const Snapshot& snapshot);

}  // namespace gouge::analysis
