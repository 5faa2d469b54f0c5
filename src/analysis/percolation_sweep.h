#pragma once
// The percolation sweep (docs/analysis.md): contacts are added strongest first to a
// union-find over the gouge particles; all contacts of equal F are added before the state is
// read (the network at F_t holds the contacts with F >= F_t). One pass gives F_c, the spanning
// clusters at F_c and the whole step curve below it.
#include <cmath>
#include <cstdint>
#include <vector>

#include "analysis/contact_graph.h"
#include "analysis/force_order.h"

namespace gouge::analysis {

// The state of the network at F_t = this point's force, and at every F_t down to (not
// including) the next point's.
struct SweepPoint {
  double F_t = 0.0;
  std::uint32_t spanning_clusters = 0;
  std::uint32_t largest_spanning_size = 0;  // gouge particles
  std::uint32_t spanning_particles = 0;     // in all spanning clusters together
  std::uint32_t largest_cluster_size = 0;   // any cluster with at least one network contact
};

// A change of the set of spanning clusters: a cluster starts to span ("new"), or two spanning
// clusters join ("merge"). size: gouge particles of the cluster after the event.
struct SpanningEvent {
  double F_t = 0.0;
  bool merge = false;
  std::uint32_t size = 0;
  std::uint32_t spanning_clusters = 0;  // after the event
};

struct PercolationSweep {
  double F_c = NAN;  // NaN: the network never spans, not even with every contact
  std::vector<std::uint32_t> spanning_sizes_at_F_c;  // largest first
  std::uint32_t network_contacts_at_F_c = 0;
  std::vector<SweepPoint> curve;      // F_t descending; a point wherever a value changes
  std::vector<SpanningEvent> events;  // strongest first
  bool events_truncated = false;

  bool percolates() const { return !std::isnan(F_c); }
  std::uint32_t K_plus_1() const {
    return spanning_sizes_at_F_c.empty() ? 0 : spanning_sizes_at_F_c.front();
  }
  // The step curve read at any threshold (zero state above the strongest contact).
  SweepPoint at(double F_t) const;
};

struct SweepOptions {
  std::size_t max_events = 10000;
};

// sorted: the graph's force contacts strongest first (sort_contacts_by_force).
PercolationSweep percolation_sweep(const ContactGraph& graph, const ForceSortedContacts& sorted,
                                   const SweepOptions& options = {});

// Sorts the graph's contacts into sorted (sort_contacts_by_force) and sweeps them. With
// threads >= 2 the scatter is shared out and one thread sweeps each bucket of contacts as soon
// as another has sorted it; the result is the same for any thread count.
PercolationSweep sort_and_sweep(const ContactGraph& graph, ForceSortedContacts& sorted, int threads,
                                const SweepOptions& options = {});

}  // namespace gouge::analysis
