#pragma once
// Every gouge particle's edges (gouge-gouge contacts of the network) strongest first. The
// network at any threshold is then a prefix of each particle's list, so one adjacency serves
// the walks of every threshold (cluster_geometry) instead of one built per threshold.
#include <cstdint>
#include <vector>

#include "analysis/contact_graph.h"
#include "analysis/force_order.h"

namespace gouge::analysis {

struct ForceAdjacency {
  // One step from a particle to a neighbour through an edge.
  struct Step {
    std::uint32_t to;       // the neighbour's node
    std::uint32_t rank;     // the edge's place in the force order (0: strongest contact)
    std::uint32_t contact;  // the graph contact (sorted.order[rank])
    bool forward;           // the branch runs from this particle to `to` (this is node_a)
  };
  std::vector<std::uint32_t> start;  // node v's steps are steps[start[v] .. start[v + 1])
  std::vector<Step> steps;           // each node's in ascending rank
};

// The adjacency of the first `contacts` contacts of the force order (sort_contacts_by_force).
// Throws gouge::Error beyond 2^31 edges (32-bit offsets).
ForceAdjacency force_adjacency(const ContactGraph& graph, const ForceSortedContacts& sorted,
                               std::uint32_t contacts);

}  // namespace gouge::analysis
