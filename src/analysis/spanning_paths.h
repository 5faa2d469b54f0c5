#pragma once
// Two measures of a spanning cluster's inside (docs/analysis.md, "Inside the spanning cluster"):
// the chain length, the fewest particles on a path from the bottom boundary to the top one,
// and the backbone, the particles on at least one self-avoiding bottom-to-top path (the rest of
// the cluster are dangling branches).
#include <cstdint>
#include <utility>
#include <vector>

#include "analysis/cluster_set.h"
#include "analysis/contact_graph.h"
#include "analysis/force_order.h"

namespace gouge::analysis {

// One cluster as a plain graph: vertices 0 .. n-1, undirected edges (repeats allowed, no edge
// from a vertex to itself), and which vertices touch each boundary.
struct ClusterNetwork {
  std::uint32_t n = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::vector<std::uint8_t> touches_bottom, touches_top;  // n entries each, 0 or 1
};

struct SpanningPaths {
  std::uint32_t size = 0;          // the cluster's particles (K+1 for the cluster of F_c)
  std::uint32_t chain_length = 0;  // fewest particles on a bottom-to-top path; 0: none exists
  std::uint32_t backbone = 0;      // particles on at least one simple bottom-to-top path
  std::uint32_t dangling() const { return size - backbone; }
};

// Chain length by breadth-first search from every bottom-touching vertex (each counts 1) to
// the first top-touching one. Backbone: with a source S joined to every bottom-touching vertex,
// a sink T joined to every top-touching one and an edge S-T, a vertex lies on a simple S-T
// path exactly when it is in the biconnected block of the edge S-T (two edges share a simple
// cycle iff they share a block); one iterative depth-first search from S, S-T first, gives
// that block. Linear in vertices + edges, no recursion. Throws gouge::Error for an edge end
// out of range or an edge from a vertex to itself.
SpanningPaths spanning_paths(const ClusterNetwork& network);

// The network of each spanning cluster of set (labels 0 .. set.spanning_clusters-1): its
// particles in node order, its edges among the first set.network_contacts contacts of sorted
// (the network at set.F_t), and the boundary contacts among them as touches.
std::vector<ClusterNetwork> spanning_cluster_networks(const ContactGraph& graph,
                                                      const ForceSortedContacts& sorted,
                                                      const ClusterSet& set);

// spanning_paths of every spanning cluster of set, in label order.
std::vector<SpanningPaths> spanning_cluster_paths(const ContactGraph& graph,
                                                  const ForceSortedContacts& sorted,
                                                  const ClusterSet& set);

}  // namespace gouge::analysis
