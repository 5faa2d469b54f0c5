#include "analysis/percolation_sweep.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <thread>

#include <omp.h>

#include "analysis/union_find.h"

namespace gouge::analysis {

SweepPoint PercolationSweep::at(double F_t) const {
  // The last point whose force is >= F_t (curve is descending in F_t).
  auto it = std::partition_point(curve.begin(), curve.end(),
                                 [&](const SweepPoint& p) { return p.F_t >= F_t; });
  if (it == curve.begin()) return SweepPoint{F_t, 0, 0, 0, 0};
  SweepPoint p = *(it - 1);
  p.F_t = F_t;
  return p;
}

namespace {

// The sweep's state between contacts, so that it can go on as more sorted contacts arrive.
class Sweep {
 public:
  Sweep(const ContactGraph& g, const ForceSortedContacts& sorted, const SweepOptions& options)
      : m_graph(g), m_sorted(sorted), m_options(options), m_sets(g.n_nodes),
        // Every contact has a gouge particle, so after the first one the largest cluster has >= 1.
        m_largest_cluster(sorted.size() > 0 ? 1 : 0) {}

  // Adds contacts up to end (exclusive), which must not split a group of equal forces.
  void add_until(std::size_t end);
  PercolationSweep take() { return std::move(m_out); }

 private:
  void record_event(double F, bool merge, std::uint32_t size, std::uint32_t spanning) {
    if (m_out.events.size() < m_options.max_events)
      m_out.events.push_back({F, merge, size, spanning});
    else
      m_out.events_truncated = true;
  }

  const ContactGraph& m_graph;
  const ForceSortedContacts& m_sorted;
  SweepOptions m_options;
  UnionFind m_sets;
  PercolationSweep m_out;
  std::size_t m_next = 0;
  std::uint32_t m_spanning = 0, m_largest_spanning = 0, m_spanning_particles = 0;
  std::uint32_t m_largest_cluster;
};

void Sweep::add_until(std::size_t n) {
  const ContactGraph& g = m_graph;
  const ForceSortedContacts& sorted = m_sorted;
  PercolationSweep& out = m_out;
  UnionFind& sets = m_sets;
  const std::uint64_t* key = sorted.key.data();
  const std::uint32_t* node_a = sorted.node_a.data();
  const std::uint32_t* node_b = sorted.node_b.data();
  std::uint32_t spanning = m_spanning, largest_spanning = m_largest_spanning;
  std::uint32_t spanning_particles = m_spanning_particles, largest_cluster = m_largest_cluster;
  // The particles of contact k + ahead are fetched while contact k is added: the union-find is
  // read in random order, and this hides most of the memory latency.
  constexpr std::size_t ahead = 32;

  std::size_t k = m_next;
  while (k < n) {
    const std::uint64_t group_key = key[k];
    // The key holds F's bits without the sign: read a zero force itself (it may be -0.0).
    const double decoded = std::bit_cast<double>(~group_key);
    const double F = decoded == 0.0 ? g.force_n[sorted.order[k]] : decoded;
    const std::size_t group_begin = k;
    for (; k < n && key[k] == group_key; ++k) {
      if (k + ahead < n) {
        sets.prefetch(node_a[k + ahead]);
        if (!is_boundary_end(node_b[k + ahead])) sets.prefetch(node_b[k + ahead]);
      }
      if (k + ahead / 2 < n) {
        sets.prefetch_parent(node_a[k + ahead / 2]);
        if (!is_boundary_end(node_b[k + ahead / 2])) sets.prefetch_parent(node_b[k + ahead / 2]);
      }
      const std::uint32_t a = node_a[k], b = node_b[k];
      const std::uint32_t ra = sets.find(a);
      const bool a_spans = sets.mask(ra) == touches_both;
      if (is_boundary_end(b)) {
        if (a_spans) continue;
        sets.add_mask(ra, b == top_boundary ? touches_top : touches_bottom);
        if (sets.mask(ra) == touches_both) {
          ++spanning;
          spanning_particles += sets.size(ra);
          largest_spanning = std::max(largest_spanning, sets.size(ra));
          record_event(F, false, sets.size(ra), spanning);
        }
        continue;
      }
      const std::uint32_t rb = sets.find(b);
      if (ra == rb) continue;
      const bool b_spans = sets.mask(rb) == touches_both;
      const std::uint32_t size_a = sets.size(ra), size_b = sets.size(rb);
      const std::uint32_t r = sets.join_roots(ra, rb);
      const std::uint32_t size = sets.size(r);
      largest_cluster = std::max(largest_cluster, size);
      if (a_spans && b_spans) {
        --spanning;
        record_event(F, true, size, spanning);
      } else if (a_spans || b_spans) {
        spanning_particles += a_spans ? size_b : size_a;
      } else if (sets.mask(r) == touches_both) {
        ++spanning;
        spanning_particles += size;
        record_event(F, false, size, spanning);
      }
      if (sets.mask(r) == touches_both) largest_spanning = std::max(largest_spanning, size);
    }
    if (spanning > 0 && !out.percolates()) {
      out.F_c = F;
      out.network_contacts_at_F_c = std::uint32_t(k);
      // The spanning clusters at F_c all contain a node of this group of equal forces.
      std::vector<std::uint32_t> roots;
      for (std::size_t q = group_begin; q < k; ++q) {
        const std::uint32_t r = sets.find(node_a[q]);
        if (sets.mask(r) == touches_both) roots.push_back(r);
      }
      std::sort(roots.begin(), roots.end());
      roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
      for (std::uint32_t r : roots) out.spanning_sizes_at_F_c.push_back(sets.size(r));
      std::sort(out.spanning_sizes_at_F_c.rbegin(), out.spanning_sizes_at_F_c.rend());
    }
    const SweepPoint now{F, spanning, largest_spanning, spanning_particles, largest_cluster};
    const bool changed =
        out.curve.empty() || out.curve.back().spanning_clusters != now.spanning_clusters ||
        out.curve.back().largest_spanning_size != now.largest_spanning_size ||
        out.curve.back().spanning_particles != now.spanning_particles ||
        out.curve.back().largest_cluster_size != now.largest_cluster_size;
    if (changed) out.curve.push_back(now);
  }
  m_next = k;
  m_spanning = spanning;
  m_largest_spanning = largest_spanning;
  m_spanning_particles = spanning_particles;
  m_largest_cluster = largest_cluster;
}

}  // namespace

PercolationSweep percolation_sweep(const ContactGraph& g, const ForceSortedContacts& sorted,
                                   const SweepOptions& options) {
  Sweep sweep(g, sorted, options);
  sweep.add_until(sorted.size());
  return sweep.take();
}

PercolationSweep sort_and_sweep(const ContactGraph& g, ForceSortedContacts& sorted, int threads,
                                const SweepOptions& options) {
  const std::vector<std::uint32_t> bounds = scatter_into_buckets(g, sorted, threads);
  const std::size_t buckets = bounds.size() - 1;
  Sweep sweep(g, sorted, options);
  // Buckets sorted so far, in order; written by the sorting thread.
  std::atomic<std::size_t> ready{0};
#pragma omp parallel num_threads(threads >= 2 ? 2 : 1)
  {
    const bool alone = omp_get_num_threads() == 1;
    if (alone || omp_get_thread_num() == 1) {
      constexpr std::size_t step = 8;  // buckets per hand-over
      for (std::size_t q = 0; q < buckets; q += step) {
        const std::size_t last = std::min(q + step, buckets);
        sort_buckets(sorted, bounds, q, last, 1);
        ready.store(last, std::memory_order_release);
      }
    }
    if (alone || omp_get_thread_num() == 0) {
      for (std::size_t done = 0; done < buckets;) {
        const std::size_t now = ready.load(std::memory_order_acquire);
        if (now == done) {
          std::this_thread::yield();
          continue;
        }
        sweep.add_until(bounds[now]);
        done = now;
      }
    }
  }
  return sweep.take();
}

}  // namespace gouge::analysis
