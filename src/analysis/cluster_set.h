#pragma once
// The clusters of the network at one threshold F_t, with a label for every contact: what the
// report's threshold slider shows and what the cluster geometry walks.
#include <cstdint>
#include <vector>

#include "analysis/contact_graph.h"
#include "analysis/force_order.h"

namespace gouge::analysis {

struct ClusterInfo {
  std::uint32_t size = 0;              // gouge particles
  std::uint32_t contacts = 0;          // force contacts with F >= F_t (edges + boundary)
  std::uint32_t top_particles = 0;     // particles with a network contact to the top boundary
  std::uint32_t bottom_particles = 0;  // likewise bottom
  std::uint32_t first_node = 0;        // its lowest node index (ties in the label order)
  bool spanning = false;
};

struct ClusterSet {
  double F_t = 0.0;
  std::uint32_t network_contacts = 0;   // force contacts with F >= F_t
  std::uint32_t spanning_clusters = 0;  // labels 0 .. spanning_clusters-1
  // Label order: spanning clusters by size descending, then the others by size descending;
  // equal sizes by first_node.
  std::vector<ClusterInfo> clusters;
  std::vector<std::int32_t> label_of_contact;  // per graph contact, -1 when F < F_t
  std::vector<std::int32_t> label_of_node;     // -1 for a node without network contacts
  std::uint32_t largest_cluster_size() const;
};

// order: the graph's contacts strongest first (order_by_force_descending).
ClusterSet clusters_at_threshold(const ContactGraph& graph, const std::vector<std::uint32_t>& order,
                                 double F_t);

// The same at several thresholds (in any order, repeats allowed), out[t] at F_t[t]: one
// union-find grows through the thresholds strongest first instead of one labelling each.
// sorted: the graph's contacts strongest first with their ends (sort_contacts_by_force; the
// keys are not read).
std::vector<ClusterSet> clusters_at_thresholds(const ContactGraph& graph,
                                               const ForceSortedContacts& sorted,
                                               const std::vector<double>& F_t);

// How many of order's contacts have F >= F_t.
std::uint32_t network_contact_count(const ContactGraph& graph,
                                    const std::vector<std::uint32_t>& order, double F_t);

}  // namespace gouge::analysis
