// The one-pass sweep against a plain check: for every distinct force as threshold, find the
// clusters by breadth-first search and count what spans.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

#include "analysis/cluster_set.h"
#include "analysis/force_order.h"
#include "analysis/percolation_sweep.h"

namespace gouge::analysis {
namespace {

struct BruteState {
  std::uint32_t spanning = 0, largest_spanning = 0, spanning_particles = 0, largest_cluster = 0;
  std::vector<std::uint32_t> spanning_sizes;  // descending
};

BruteState brute_force(const ContactGraph& g, double F_t) {
  std::vector<std::vector<std::uint32_t>> adjacent(g.n_nodes);
  std::vector<std::uint8_t> touch(g.n_nodes, 0), active(g.n_nodes, 0);
  for (std::size_t c = 0; c < g.size(); ++c) {
    if (g.force_n[c] < F_t) continue;
    active[g.node_a[c]] = 1;
    if (g.node_b[c] == top_boundary) touch[g.node_a[c]] |= 1;
    else if (g.node_b[c] == bottom_boundary) touch[g.node_a[c]] |= 2;
    else {
      active[g.node_b[c]] = 1;
      adjacent[g.node_a[c]].push_back(g.node_b[c]);
      adjacent[g.node_b[c]].push_back(g.node_a[c]);
    }
  }
  BruteState s;
  std::vector<std::uint8_t> seen(g.n_nodes, 0);
  for (std::uint32_t v = 0; v < g.n_nodes; ++v) {
    if (!active[v] || seen[v]) continue;
    std::vector<std::uint32_t> queue{v};
    seen[v] = 1;
    std::uint8_t mask = 0;
    for (std::size_t h = 0; h < queue.size(); ++h) {
      mask |= touch[queue[h]];
      for (auto w : adjacent[queue[h]])
        if (!seen[w]) { seen[w] = 1; queue.push_back(w); }
    }
    const auto size = std::uint32_t(queue.size());
    s.largest_cluster = std::max(s.largest_cluster, size);
    if (mask == 3) {
      ++s.spanning;
      s.spanning_particles += size;
      s.largest_spanning = std::max(s.largest_spanning, size);
      s.spanning_sizes.push_back(size);
    }
  }
  std::sort(s.spanning_sizes.rbegin(), s.spanning_sizes.rend());
  return s;
}

ContactGraph random_graph(std::mt19937_64& rng) {
  ContactGraph g;
  g.n_nodes = std::uniform_int_distribution<std::uint32_t>(1, 30)(rng);
  const int edges = std::uniform_int_distribution<int>(0, 3 * int(g.n_nodes))(rng);
  const int boundary = std::uniform_int_distribution<int>(0, 8)(rng);
  // Few distinct force values, so that ties are common.
  const int levels = std::uniform_int_distribution<int>(1, 12)(rng);
  std::uniform_int_distribution<std::uint32_t> node(0, g.n_nodes - 1);
  std::uniform_int_distribution<int> level(0, levels);
  auto add = [&](std::uint32_t a, std::uint32_t b) {
    g.node_a.push_back(a);
    g.node_b.push_back(b);
    g.force_n.push_back(0.25 * level(rng));
  };
  for (int e = 0; e < edges; ++e) {
    const auto a = node(rng), b = node(rng);
    if (a != b) add(a, b);
  }
  for (int e = 0; e < boundary; ++e)
    add(node(rng), std::bernoulli_distribution(0.5)(rng) ? top_boundary : bottom_boundary);
  return g;
}

TEST(SweepBruteForce, MatchesBreadthFirstSearchOnThousandsOfRandomNetworks) {
  std::mt19937_64 rng(20190101);
  int percolating = 0, multi_spanning = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const ContactGraph g = random_graph(rng);
    const ForceSortedContacts sorted = sort_contacts_by_force(g);
    const auto& order = sorted.order;
    const PercolationSweep sweep = percolation_sweep(g, sorted);
    std::set<double> distinct(g.force_n.begin(), g.force_n.end());
    double expected_F_c = NAN;
    for (auto it = distinct.rbegin(); it != distinct.rend(); ++it) {
      const BruteState want = brute_force(g, *it);
      const SweepPoint got = sweep.at(*it);
      ASSERT_EQ(got.spanning_clusters, want.spanning) << "trial " << trial << " F_t " << *it;
      ASSERT_EQ(got.largest_spanning_size, want.largest_spanning) << "trial " << trial;
      ASSERT_EQ(got.spanning_particles, want.spanning_particles) << "trial " << trial;
      ASSERT_EQ(got.largest_cluster_size, want.largest_cluster) << "trial " << trial;
      const ClusterSet set = clusters_at_threshold(g, order, *it);
      ASSERT_EQ(set.spanning_clusters, want.spanning) << "trial " << trial;
      for (std::uint32_t k = 0; k < set.spanning_clusters; ++k)
        ASSERT_EQ(set.clusters[k].size, want.spanning_sizes[k]) << "trial " << trial;
      if (want.spanning > 0 && std::isnan(expected_F_c)) {
        expected_F_c = *it;
        ASSERT_EQ(sweep.spanning_sizes_at_F_c, want.spanning_sizes) << "trial " << trial;
        if (want.spanning > 1) ++multi_spanning;
      }
    }
    if (std::isnan(expected_F_c)) {
      ASSERT_TRUE(std::isnan(sweep.F_c)) << "trial " << trial;
    } else {
      ++percolating;
      ASSERT_EQ(sweep.F_c, expected_F_c) << "trial " << trial;
    }
  }
  // The random family must exercise both outcomes and ties at F_c.
  EXPECT_GT(percolating, 300);
  EXPECT_LT(percolating, 2900);
  EXPECT_GT(multi_spanning, 10);
}

// Every distinct force as a threshold, all labelled in one call (shuffled, one repeated):
// each set must be the clusters a breadth-first search finds, with consistent labels.
TEST(SweepBruteForce, LabelsAtManyThresholdsInOnePassMatchBreadthFirstSearch) {
  std::mt19937_64 rng(20261216);
  for (int trial = 0; trial < 1000; ++trial) {
    const ContactGraph g = random_graph(rng);
    const ForceSortedContacts sorted = sort_contacts_by_force(g);
    const std::set<double> distinct(g.force_n.begin(), g.force_n.end());
    std::vector<double> levels(distinct.begin(), distinct.end());
    std::shuffle(levels.begin(), levels.end(), rng);
    if (!levels.empty()) levels.push_back(levels.front());
    const std::vector<ClusterSet> sets = clusters_at_thresholds(g, sorted, levels);
    ASSERT_EQ(sets.size(), levels.size());
    for (std::size_t t = 0; t < levels.size(); ++t) {
      const double F_t = levels[t];
      const ClusterSet& set = sets[t];
      const BruteState want = brute_force(g, F_t);
      ASSERT_EQ(set.F_t, F_t);
      ASSERT_EQ(set.spanning_clusters, want.spanning) << "trial " << trial << " F_t " << F_t;
      for (std::uint32_t k = 0; k < set.spanning_clusters; ++k)
        ASSERT_EQ(set.clusters[k].size, want.spanning_sizes[k]) << "trial " << trial;
      ASSERT_EQ(set.largest_cluster_size(), want.largest_cluster) << "trial " << trial;
      std::uint32_t network = 0;
      for (std::size_t c = 0; c < g.size(); ++c) {
        if (g.force_n[c] < F_t) {
          ASSERT_EQ(set.label_of_contact[c], -1);
          continue;
        }
        ++network;
        const std::int32_t label = set.label_of_node[g.node_a[c]];
        ASSERT_GE(label, 0);
        ASSERT_EQ(set.label_of_contact[c], label);
        if (!is_boundary_end(g.node_b[c])) {
          ASSERT_EQ(set.label_of_node[g.node_b[c]], label);
        }
      }
      ASSERT_EQ(set.network_contacts, network) << "trial " << trial;
    }
  }
}

TEST(ForceOrder, RadixSortMatchesStableSortWithTiesAndZeros) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(0, 5000)(rng);
    std::vector<double> F(n);
    for (auto& f : F) {
      const int kind = std::uniform_int_distribution<int>(0, 9)(rng);
      f = kind == 0 ? 0.0 : (kind == 1 ? -0.0 : (kind == 2 ? 1.5 : std::exp(std::normal_distribution<>(0, 5)(rng))));
    }
    std::vector<std::uint32_t> want(n);
    std::iota(want.begin(), want.end(), 0u);
    std::stable_sort(want.begin(), want.end(), [&](auto a, auto b) { return F[a] > F[b]; });
    const auto got = order_by_force_descending(F);
    ASSERT_EQ(got.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_EQ(F[got[k]], F[want[k]]) << k;  // -0.0 == 0.0, so zero ties are compared by value
      if (F[want[k]] != 0.0) {
        ASSERT_EQ(got[k], want[k]) << k;
      }
    }
  }
}

// Large arrays, so that the sort uses many buckets, and distributions that put most forces in
// one bin of the bucketing pass (a bucket heavier than the cache-sized ones).
TEST(ForceOrder, BucketedSortMatchesStableSortOnLargeAndConcentratedArrays) {
  std::mt19937_64 rng(11);
  for (int kind = 0; kind < 4; ++kind) {
    const std::size_t n = 300000;
    ContactGraph g;
    g.n_nodes = 1000;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t k = 0; k < n; ++k) {
      double F = 0.0;
      if (kind == 0) F = std::exponential_distribution<double>(1.0)(rng);
      if (kind == 1) F = 1.0 + 1e-12 * unit(rng);  // all in one bin but for the two below
      if (kind == 2) F = k % 3 ? 2.5 : std::floor(100 * unit(rng));  // heavy ties and zeros
      if (kind == 3) F = std::ldexp(unit(rng), -int(k % 1000));  // a thousand octaves
      if (kind == 1 && k == 7) F = 1e-300;
      if (kind == 1 && k == 8) F = 1e300;
      if (F == 0.0 && k % 2) F = -0.0;
      g.force_n.push_back(F);
      g.node_a.push_back(std::uint32_t(k % 1000));
      g.node_b.push_back(k % 5 ? std::uint32_t((k * 7) % 1000) : top_boundary);
    }
    std::vector<std::uint32_t> want(n);
    std::iota(want.begin(), want.end(), 0u);
    std::stable_sort(want.begin(), want.end(),
                     [&](auto a, auto b) { return g.force_n[a] > g.force_n[b]; });
    const ForceSortedContacts got = sort_contacts_by_force(g);
    ASSERT_EQ(got.order, want) << "kind " << kind;
    ASSERT_EQ(order_by_force_descending(g.force_n), want) << "kind " << kind;
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_EQ(got.key[k], descending_force_key(g.force_n[want[k]])) << k;
      ASSERT_EQ(got.node_a[k], g.node_a[want[k]]) << k;
      ASSERT_EQ(got.node_b[k], g.node_b[want[k]]) << k;
    }
  }
}

}  // namespace
}  // namespace gouge::analysis
