#pragma once
// The slow path the fast sweep is checked against: a comparison sort (std::stable_sort) of the
// contacts and a plain union-find (separate parent / size / mask arrays, root = its own parent)
// reading the graph's arrays through the order, one contact at a time. Shared by the agreement
// test (tests/analysis) and the agreement check of bench/bench_percolation.
#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <vector>

#include "analysis/percolation_sweep.h"

namespace gouge::testing {

inline analysis::PercolationSweep reference_sweep(const analysis::ContactGraph& g,
                                                  std::size_t max_events = 10000) {
  using namespace analysis;
  std::vector<std::uint32_t> order(g.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t x, std::uint32_t y) { return g.force_n[x] > g.force_n[y]; });
  std::vector<std::uint32_t> parent(g.n_nodes), size(g.n_nodes, 1);
  std::vector<int> mask(g.n_nodes, 0);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  PercolationSweep out;
  std::uint32_t spanning = 0, largest_spanning = 0, spanning_particles = 0, largest_cluster = 0;
  auto event = [&](double F, bool merge, std::uint32_t s) {
    if (out.events.size() < max_events) out.events.push_back({F, merge, s, spanning});
    else out.events_truncated = true;
  };
  std::size_t k = 0;
  while (k < order.size()) {
    const double F = g.force_n[order[k]];
    const std::size_t begin = k;
    for (; k < order.size() && g.force_n[order[k]] == F; ++k) {
      const std::uint32_t a = g.node_a[order[k]], b = g.node_b[order[k]];
      largest_cluster = std::max(largest_cluster, 1u);
      const std::uint32_t ra = find(a);
      const bool a_spans = mask[ra] == 3;
      if (is_boundary_end(b)) {
        mask[ra] |= b == top_boundary ? 1 : 2;
        if (!a_spans && mask[ra] == 3) {
          ++spanning;
          spanning_particles += size[ra];
          largest_spanning = std::max(largest_spanning, size[ra]);
          event(F, false, size[ra]);
        }
        continue;
      }
      const std::uint32_t rb = find(b);
      if (ra == rb) continue;
      const bool b_spans = mask[rb] == 3;
      const std::uint32_t before_a = size[ra], before_b = size[rb];
      parent[rb] = ra;  // no union by size: the slow path stays simple
      size[ra] += size[rb];
      mask[ra] |= mask[rb];
      largest_cluster = std::max(largest_cluster, size[ra]);
      if (a_spans && b_spans) {
        --spanning;
        event(F, true, size[ra]);
      } else if (a_spans || b_spans) {
        spanning_particles += a_spans ? before_b : before_a;
      } else if (mask[ra] == 3) {
        ++spanning;
        spanning_particles += size[ra];
        event(F, false, size[ra]);
      }
      if (mask[ra] == 3) largest_spanning = std::max(largest_spanning, size[ra]);
    }
    if (spanning > 0 && std::isnan(out.F_c)) {
      out.F_c = F;
      out.network_contacts_at_F_c = std::uint32_t(k);
      std::vector<std::uint32_t> roots;
      for (std::size_t q = begin; q < k; ++q)
        if (mask[find(g.node_a[order[q]])] == 3) roots.push_back(find(g.node_a[order[q]]));
      std::sort(roots.begin(), roots.end());
      roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
      for (std::uint32_t r : roots) out.spanning_sizes_at_F_c.push_back(size[r]);
      std::sort(out.spanning_sizes_at_F_c.rbegin(), out.spanning_sizes_at_F_c.rend());
    }
    const SweepPoint now{F, spanning, largest_spanning, spanning_particles, largest_cluster};
    if (out.curve.empty() || out.curve.back().spanning_clusters != now.spanning_clusters ||
        out.curve.back().largest_spanning_size != now.largest_spanning_size ||
        out.curve.back().spanning_particles != now.spanning_particles ||
        out.curve.back().largest_cluster_size != now.largest_cluster_size)
      out.curve.push_back(now);
  }
  return out;
}

// Bitwise equality of two sweeps (F compared by bits: -0.0 differs from 0.0).
inline bool same_bits(double x, double y) {
  return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
}
inline bool same_sweep(const analysis::PercolationSweep& x, const analysis::PercolationSweep& y) {
  auto same_point = [](const analysis::SweepPoint& p, const analysis::SweepPoint& q) {
    return same_bits(p.F_t, q.F_t) && p.spanning_clusters == q.spanning_clusters &&
           p.largest_spanning_size == q.largest_spanning_size &&
           p.spanning_particles == q.spanning_particles &&
           p.largest_cluster_size == q.largest_cluster_size;
  };
  auto same_event = [](const analysis::SpanningEvent& e, const analysis::SpanningEvent& f) {
    return same_bits(e.F_t, f.F_t) && e.merge == f.merge && e.size == f.size &&
           e.spanning_clusters == f.spanning_clusters;
  };
  return same_bits(x.F_c, y.F_c) && x.spanning_sizes_at_F_c == y.spanning_sizes_at_F_c &&
         x.network_contacts_at_F_c == y.network_contacts_at_F_c &&
         x.events_truncated == y.events_truncated &&
         std::equal(x.curve.begin(), x.curve.end(), y.curve.begin(), y.curve.end(), same_point) &&
         std::equal(x.events.begin(), x.events.end(), y.events.begin(), y.events.end(), same_event);
}

}  // namespace gouge::testing
