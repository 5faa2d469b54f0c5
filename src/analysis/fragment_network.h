#pragma once
// The force network of breakable grains at the level of fragments (docs/analysis.md, "Force
// networks of breakable grains"): a snapshot whose gouge particles are the fragments, so that
// the contact graph, the sweep, the clusters and their geometry run on it unchanged. For
// grains of one particle each it is the snapshot itself (up to the order of its contacts).
#include <cstddef>

#include "analysis/fragments.h"
#include "core/snapshot.h"

namespace gouge::analysis {

struct FragmentNetwork {
  // Gouge particles: one per fragment, in the order of FragmentSet::fragments (node k is
  // fragment k), named by its first particle's id, at its centre of mass, with the radius of
  // its equivalent sphere; then the plate particles as they were. Contacts: one per pair of
  // bodies that touch (two fragments, a fragment and a plate particle, a fragment and a wall),
  // its force the resultant of their contacts' forces (normal and tangential parts summed
  // apart). No bonds: they are inside the fragments.
  Snapshot snapshot;
  std::size_t internal_contacts = 0;  // between two particles of one fragment: no edge
  std::size_t summed_contacts = 0;    // contacts that went into the contacts above
};

// set: find_fragments(snapshot). A fragment touches a boundary when one of its particles does.
// Throws gouge::Error for a contact naming a particle the snapshot does not hold.
FragmentNetwork fragment_network(const Snapshot& snapshot, const FragmentSet& set);

}  // namespace gouge::analysis
