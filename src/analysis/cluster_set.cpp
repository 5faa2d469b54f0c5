#include "analysis/cluster_set.h"

#include <algorithm>
#include <numeric>

#include "analysis/union_find.h"
#include "core/large_buffer.h"

namespace gouge::analysis {

std::uint32_t ClusterSet::largest_cluster_size() const {
  std::uint32_t best = 0;
  for (const auto& c : clusters) best = std::max(best, c.size);
  return best;
}

std::uint32_t network_contact_count(const ContactGraph& g, const std::vector<std::uint32_t>& order,
                                    double F_t) {
  auto it = std::partition_point(order.begin(), order.end(),
                                 [&](std::uint32_t c) { return g.force_n[c] >= F_t; });
  return std::uint32_t(it - order.begin());
}

namespace {

// The network while contacts are added strongest first; read at each threshold on the way
// down, so that one union-find serves every threshold.
class GrowingNetwork {
 public:
  GrowingNetwork(const ContactGraph& g, const ForceSortedContacts& sorted)
      : m_graph(g), m_sorted(sorted), m_sets(g.n_nodes), m_node_touch(g.n_nodes, 0),
        m_active(g.n_nodes, 0) {}

  // Adds the contacts of rank added .. m-1 (their ends in force order: read in sequence).
  void add_until(std::uint32_t m) {
    for (; m_added < m; ++m_added) {
      const std::uint32_t a = m_sorted.node_a[m_added], b = m_sorted.node_b[m_added];
      m_active[a] = 1;
      if (is_boundary_end(b)) {
        const std::uint8_t bit = b == top_boundary ? touches_top : touches_bottom;
        m_node_touch[a] |= bit;  // boundary bits of the node itself
        m_sets.add_mask(m_sets.find(a), bit);
      } else {
        m_active[b] = 1;
        const std::uint32_t ra = m_sets.find(a), rb = m_sets.find(b);
        if (ra != rb) m_sets.join_roots(ra, rb);
      }
    }
  }

  // The clusters of the contacts added so far.
  ClusterSet read(double F_t);

 private:
  const ContactGraph& m_graph;
  const ForceSortedContacts& m_sorted;
  UnionFind m_sets;
  std::vector<std::uint8_t> m_node_touch, m_active;
  std::uint32_t m_added = 0;
};

ClusterSet GrowingNetwork::read(double F_t) {
  const ContactGraph& g = m_graph;
  ClusterSet out;
  out.F_t = F_t;
  out.network_contacts = m_added;
  // One provisional cluster per root, in node order.
  std::vector<std::int32_t> provisional;
  assign_large(provisional, g.n_nodes, -1);
  std::vector<ClusterInfo> found;
  for (std::uint32_t v = 0; v < g.n_nodes; ++v) {
    if (!m_active[v]) continue;
    const std::uint32_t r = m_sets.find(v);
    if (provisional[r] < 0) {
      provisional[r] = std::int32_t(found.size());
      ClusterInfo info;
      info.size = m_sets.size(r);
      info.first_node = v;
      info.spanning = m_sets.mask(r) == touches_both;
      found.push_back(info);
    }
    ClusterInfo& info = found[std::size_t(provisional[r])];
    if (m_node_touch[v] & touches_top) ++info.top_particles;
    if (m_node_touch[v] & touches_bottom) ++info.bottom_particles;
  }
  std::vector<std::uint32_t> rank(found.size());
  std::iota(rank.begin(), rank.end(), 0u);
  std::sort(rank.begin(), rank.end(), [&](std::uint32_t x, std::uint32_t y) {
    const ClusterInfo &a = found[x], &b = found[y];
    if (a.spanning != b.spanning) return a.spanning;
    if (a.size != b.size) return a.size > b.size;
    return a.first_node < b.first_node;
  });
  std::vector<std::int32_t> label_of_provisional(found.size());
  for (std::size_t k = 0; k < rank.size(); ++k) {
    label_of_provisional[rank[k]] = std::int32_t(k);
    out.clusters.push_back(found[rank[k]]);
    if (found[rank[k]].spanning) ++out.spanning_clusters;
  }
  assign_large(out.label_of_node, g.n_nodes, -1);
  for (std::uint32_t v = 0; v < g.n_nodes; ++v)
    if (m_active[v]) out.label_of_node[v] = label_of_provisional[provisional[m_sets.find(v)]];
  assign_large(out.label_of_contact, g.size(), -1);
  for (std::uint32_t k = 0; k < m_added; ++k) {
    const std::int32_t label = out.label_of_node[m_sorted.node_a[k]];
    out.label_of_contact[m_sorted.order[k]] = label;
    ++out.clusters[std::size_t(label)].contacts;
  }
  return out;
}

}  // namespace

std::vector<ClusterSet> clusters_at_thresholds(const ContactGraph& g,
                                               const ForceSortedContacts& sorted,
                                               const std::vector<double>& F_t) {
  const std::vector<std::uint32_t>& order = sorted.order;
  // The thresholds strongest first (fewest network contacts first); equal counts read once.
  std::vector<std::uint32_t> m(F_t.size());
  for (std::size_t t = 0; t < F_t.size(); ++t) m[t] = network_contact_count(g, order, F_t[t]);
  std::vector<std::size_t> by_count(F_t.size());
  std::iota(by_count.begin(), by_count.end(), std::size_t(0));
  std::stable_sort(by_count.begin(), by_count.end(),
                   [&](std::size_t x, std::size_t y) { return m[x] < m[y]; });
  std::vector<ClusterSet> out(F_t.size());
  GrowingNetwork network(g, sorted);
  const ClusterSet* previous = nullptr;
  for (std::size_t t : by_count) {
    if (previous && previous->network_contacts == m[t]) {
      out[t] = *previous;
      out[t].F_t = F_t[t];
    } else {
      network.add_until(m[t]);
      out[t] = network.read(F_t[t]);
    }
    previous = &out[t];
  }
  return out;
}

ClusterSet clusters_at_threshold(const ContactGraph& g, const std::vector<std::uint32_t>& order,
                                 double F_t) {
  ForceSortedContacts sorted;  // the ends in force order, as the sort lays them out
  sorted.order = order;
  sorted.node_a.resize(order.size());
  sorted.node_b.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted.node_a[k] = g.node_a[order[k]];
    sorted.node_b[k] = g.node_b[order[k]];
  }
  return std::move(clusters_at_thresholds(g, sorted, {F_t}).front());
}

}  // namespace gouge::analysis
