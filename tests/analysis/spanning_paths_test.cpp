// Chain length and backbone of a spanning cluster: hand-built graphs with known answers, a
// brute-force enumeration of every simple path on random small graphs, and one snapshot
// through analyze_snapshot.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

#include "analysis/analysis_json.h"
#include "analysis/snapshot_analysis.h"
#include "analysis/spanning_paths.h"
#include "core/error.h"
#include "network_builder.h"

namespace gouge::analysis {
namespace {

// A network of n vertices with the given edges, touching the bottom at `bottom` and the top
// at `top`.
ClusterNetwork network(std::uint32_t n, std::vector<std::pair<std::uint32_t, std::uint32_t>> edges,
                       std::vector<std::uint32_t> bottom, std::vector<std::uint32_t> top) {
  ClusterNetwork g;
  g.n = n;
  g.edges = std::move(edges);
  g.touches_bottom.assign(n, 0);
  g.touches_top.assign(n, 0);
  for (auto v : bottom) g.touches_bottom[v] = 1;
  for (auto v : top) g.touches_top[v] = 1;
  return g;
}

TEST(SpanningPaths, StraightChainIsAllBackboneAndItsOwnChain) {
  const auto p = spanning_paths(network(5, {{0, 1}, {1, 2}, {2, 3}, {3, 4}}, {0}, {4}));
  EXPECT_EQ(p.size, 5u);
  EXPECT_EQ(p.chain_length, 5u);
  EXPECT_EQ(p.backbone, 5u);
  EXPECT_EQ(p.dangling(), 0u);
}

TEST(SpanningPaths, SideBranchIsDangling) {
  // 0-1-2-3-4 bottom to top, 5-6 hanging from 2.
  const auto p = spanning_paths(network(7, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {2, 5}, {5, 6}}, {0}, {4}));
  EXPECT_EQ(p.chain_length, 5u);
  EXPECT_EQ(p.backbone, 5u);
  EXPECT_EQ(p.dangling(), 2u);
}

TEST(SpanningPaths, TwoParallelPathsAreBothBackbone) {
  // 0-1-2-5 and the longer 0-3-4-6-5.
  const auto p = spanning_paths(
      network(7, {{0, 1}, {1, 2}, {2, 5}, {0, 3}, {3, 4}, {4, 6}, {6, 5}}, {0}, {5}));
  EXPECT_EQ(p.chain_length, 4u);
  EXPECT_EQ(p.backbone, 7u);
}

TEST(SpanningPaths, CycleHangingByOneVertexIsDangling) {
  // Path 0-1-2-3; the triangle 1-4-5 shares only vertex 1 with it, and the square 6-7-8-9
  // hangs from 2 by the edge 2-6: no simple path from bottom to top enters either.
  const auto p = spanning_paths(network(
      10, {{0, 1}, {1, 2}, {2, 3}, {1, 4}, {4, 5}, {5, 1}, {2, 6}, {6, 7}, {7, 8}, {8, 9}, {9, 6}},
      {0}, {3}));
  EXPECT_EQ(p.chain_length, 4u);
  EXPECT_EQ(p.backbone, 4u);
  EXPECT_EQ(p.dangling(), 6u);
}

TEST(SpanningPaths, SeveralBoundaryParticles) {
  // Three bottom particles 0, 1, 2 meet at 3; 3-4-5 then forks to the top particles 6 and 7;
  // 8 hangs from the bottom particle 0.
  const auto p = spanning_paths(network(
      9, {{0, 3}, {1, 3}, {2, 3}, {3, 4}, {4, 5}, {5, 6}, {5, 7}, {0, 8}}, {0, 1, 2}, {6, 7}));
  EXPECT_EQ(p.chain_length, 5u);
  EXPECT_EQ(p.backbone, 8u);
  EXPECT_EQ(p.dangling(), 1u);
}

TEST(SpanningPaths, PathMayPassThroughAnotherBottomParticle) {
  // Bottom at 0 and 2, top at 3, 4 joins the two bottom particles: 0-4-2-3 is a simple path,
  // so 4 is backbone though it touches nothing; the shortest chain is 2-3.
  const auto p = spanning_paths(network(5, {{0, 1}, {1, 2}, {2, 3}, {0, 4}, {4, 2}}, {0, 2}, {3}));
  EXPECT_EQ(p.chain_length, 2u);
  EXPECT_EQ(p.backbone, 5u);
}

TEST(SpanningPaths, ParticleTouchingBothPlatesIsAChainOfOne) {
  // 0 touches both; 1 hangs from it; 2-3 lead from 0 to the top again (a second path 0-2-3).
  const auto p = spanning_paths(network(4, {{0, 1}, {0, 2}, {2, 3}}, {0}, {0, 3}));
  EXPECT_EQ(p.chain_length, 1u);
  EXPECT_EQ(p.backbone, 3u);
  EXPECT_EQ(p.dangling(), 1u);
}

TEST(SpanningPaths, BeyondTheTopParticleIsDangling) {
  // 0-1-2: bottom 0, top 1; 2 lies past the top.
  const auto p = spanning_paths(network(3, {{0, 1}, {1, 2}}, {0}, {1}));
  EXPECT_EQ(p.chain_length, 2u);
  EXPECT_EQ(p.backbone, 2u);
}

TEST(SpanningPaths, RepeatedEdgesChangeNothing) {
  const auto p = spanning_paths(network(4, {{0, 1}, {1, 0}, {1, 2}, {2, 3}, {3, 2}}, {0}, {1}));
  EXPECT_EQ(p.chain_length, 2u);
  EXPECT_EQ(p.backbone, 2u);
}

TEST(SpanningPaths, NoPathGivesZero) {
  const auto p = spanning_paths(network(4, {{0, 1}, {2, 3}}, {0}, {3}));
  EXPECT_EQ(p.chain_length, 0u);
  EXPECT_EQ(p.backbone, 0u);
  EXPECT_EQ(spanning_paths(network(0, {}, {}, {})).backbone, 0u);
}

TEST(SpanningPaths, BadEdgesAreErrors) {
  EXPECT_THROW(spanning_paths(network(2, {{0, 2}}, {0}, {1})), Error);
  EXPECT_THROW(spanning_paths(network(2, {{1, 1}}, {0}, {1})), Error);
  ClusterNetwork short_flags = network(2, {{0, 1}}, {0}, {1});
  short_flags.touches_top.pop_back();
  EXPECT_THROW(spanning_paths(short_flags), Error);
}

// A ladder of 200 000 rungs, bottom at one end, top at the other, with a tail of 100 000
// hanging from the top end: a recursive search would overflow the stack.
TEST(SpanningPaths, LongLadderNeedsNoRecursion) {
  const std::uint32_t rungs = 200000, tail = 100000;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::uint32_t k = 0; k < rungs; ++k) {
    edges.push_back({2 * k, 2 * k + 1});
    if (k + 1 < rungs) {
      edges.push_back({2 * k, 2 * k + 2});
      edges.push_back({2 * k + 1, 2 * k + 3});
    }
  }
  for (std::uint32_t k = 0; k < tail; ++k) edges.push_back({k == 0 ? 2 * rungs - 1 : 2 * rungs + k - 1, 2 * rungs + k});
  const auto p = spanning_paths(network(2 * rungs + tail, edges, {0}, {2 * rungs - 2}));
  EXPECT_EQ(p.chain_length, rungs);
  EXPECT_EQ(p.backbone, 2 * rungs);
  EXPECT_EQ(p.dangling(), tail);
}

// Every simple path from a bottom-touching vertex, recorded whenever it stands on a
// top-touching one: the union of their vertices is the backbone, the shortest the chain.
struct BruteForce {
  const ClusterNetwork& g;
  std::vector<std::vector<std::uint32_t>> adjacent;
  std::vector<std::uint8_t> on_path, on_some_path;
  std::vector<std::uint32_t> path;
  std::uint32_t shortest = 0;

  explicit BruteForce(const ClusterNetwork& network)
      : g(network), adjacent(network.n), on_path(network.n, 0), on_some_path(network.n, 0) {
    for (const auto& [u, v] : g.edges) {
      adjacent[u].push_back(v);
      adjacent[v].push_back(u);
    }
    for (std::uint32_t v = 0; v < g.n; ++v)
      if (g.touches_bottom[v]) walk(v);
  }
  void walk(std::uint32_t v) {
    on_path[v] = 1;
    path.push_back(v);
    if (g.touches_top[v]) {
      for (auto w : path) on_some_path[w] = 1;
      const auto length = std::uint32_t(path.size());
      if (shortest == 0 || length < shortest) shortest = length;
    }
    for (auto w : adjacent[v])
      if (!on_path[w]) walk(w);
    path.pop_back();
    on_path[v] = 0;
  }
  std::uint32_t backbone() const {
    return std::uint32_t(std::count(on_some_path.begin(), on_some_path.end(), 1));
  }
};

TEST(SpanningPaths, AgreesWithEveryPathOnRandomSmallGraphs) {
  std::mt19937 rng(20261222);
  int with_dangling = 0, with_path = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::uint32_t n = 1 + rng() % 12;
    const double p_edge = 0.1 + 0.25 * std::uniform_real_distribution<double>()(rng);
    ClusterNetwork g = network(n, {}, {}, {});
    for (std::uint32_t u = 0; u < n; ++u)
      for (std::uint32_t v = u + 1; v < n; ++v)
        if (std::uniform_real_distribution<double>()(rng) < p_edge) {
          g.edges.push_back(rng() % 2 ? std::pair{u, v} : std::pair{v, u});
          if (rng() % 10 == 0) g.edges.push_back({u, v});  // a repeated contact now and then
        }
    std::shuffle(g.edges.begin(), g.edges.end(), rng);
    for (std::uint32_t v = 0; v < n; ++v) {
      g.touches_bottom[v] = rng() % 5 == 0;
      g.touches_top[v] = rng() % 5 == 0;
    }
    const BruteForce brute(g);
    const SpanningPaths fast = spanning_paths(g);
    ASSERT_EQ(fast.chain_length, brute.shortest) << "trial " << trial;
    ASSERT_EQ(fast.backbone, brute.backbone()) << "trial " << trial;
    if (brute.shortest > 0) ++with_path;
    if (brute.shortest > 0 && brute.backbone() < n) ++with_dangling;
  }
  // The random graphs cover the interesting cases, not only empty or full backbones.
  EXPECT_GT(with_path, 100);
  EXPECT_GT(with_dangling, 50);
}

// Random snapshots of up to 12 gouge particles, walls and plate particles, forces with ties:
// the clusters at F_c found here from the snapshot's own contacts (F >= F_c, breadth first by
// particle id), each measured by the enumeration of every simple path, against what
// analyze_snapshot reports for its spanning clusters at 1Fc.
TEST(SpanningPaths, RandomSnapshotsAgreeWithAnIndependentCount) {
  std::mt19937 rng(7);
  int spanning_seen = 0;
  for (int trial = 0; trial < 200; ++trial) {
    testing::NetworkBuilder b;
    const int n = 2 + int(rng() % 11);
    std::vector<std::int64_t> gouge;
    for (int k = 0; k < n; ++k) gouge.push_back(b.particle({double(k % 4) + 1, 5, double(k / 4) + 2}));
    const auto bottom_plate = b.particle({5, 5, 0.5}, Role::bottom);
    const auto top_plate = b.particle({5, 5, 9.5}, Role::top);
    const auto force = [&] { return double(1 + rng() % 6); };  // few values: ties at F_c
    for (int u = 0; u < n; ++u)
      for (int v = u + 1; v < n; ++v)
        if (rng() % 3 == 0) b.contact(gouge[u], gouge[v], force());
    for (int u = 0; u < n; ++u) {
      const int r = int(rng() % 8);
      if (r == 0) b.contact(gouge[u], wall_id::bottom, force());
      if (r == 1) b.contact(bottom_plate, gouge[u], force());
      if (r == 2) b.contact(gouge[u], wall_id::top, force());
      if (r == 3) b.contact(gouge[u], top_plate, force());
      if (r == 4) b.contact(gouge[u], wall_id::side_lo, force());  // neither edge nor boundary
    }
    const SnapshotAnalysis a = analyze_snapshot(b.snapshot);
    if (!a.sweep.percolates()) {
      EXPECT_TRUE(a.thresholds[0].spanning_paths.empty());
      continue;
    }
    // The network at F_c by the snapshot's ids.
    const auto& c = b.snapshot.contacts;
    const auto index = [&](std::int64_t id) {
      return std::uint32_t(std::find(gouge.begin(), gouge.end(), id) - gouge.begin());
    };
    std::vector<std::vector<std::uint32_t>> adjacent(n);
    std::vector<std::uint8_t> bottom(n, 0), top(n, 0);
    for (std::size_t k = 0; k < c.size(); ++k) {
      // F as the analysis defines it (|f_n + f_t|), compared exactly: the network is F >= F_c.
      if (norm(c.force_normal_n[k] + c.force_tangential_n[k]) < a.sweep.F_c) continue;
      const std::int64_t i = c.id_i[k], j = c.id_j[k];
      const bool i_gouge = index(i) < std::uint32_t(n), j_gouge = !is_wall(j) && index(j) < std::uint32_t(n);
      if (i_gouge && j_gouge) {
        adjacent[index(i)].push_back(index(j));
        adjacent[index(j)].push_back(index(i));
      } else {
        const std::uint32_t g = i_gouge ? index(i) : index(j);
        const std::int64_t other = i_gouge ? j : i;
        if (other == wall_id::bottom || other == bottom_plate) bottom[g] = 1;
        if (other == wall_id::top || other == top_plate) top[g] = 1;
      }
    }
    std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> expected, got;
    std::vector<std::uint8_t> seen(n, 0);
    for (int s = 0; s < n; ++s) {
      if (seen[s] || (adjacent[s].empty() && !bottom[s] && !top[s])) continue;
      std::vector<std::uint32_t> members{std::uint32_t(s)};
      seen[s] = 1;
      for (std::size_t h = 0; h < members.size(); ++h)
        for (auto w : adjacent[members[h]])
          if (!seen[w]) { seen[w] = 1; members.push_back(w); }
      ClusterNetwork g = network(std::uint32_t(members.size()), {}, {}, {});
      for (std::uint32_t x = 0; x < members.size(); ++x) {
        g.touches_bottom[x] = bottom[members[x]];
        g.touches_top[x] = top[members[x]];
        for (auto w : adjacent[members[x]]) {
          const auto y = std::uint32_t(std::find(members.begin(), members.end(), w) - members.begin());
          if (x < y) g.edges.push_back({x, y});
        }
      }
      const BruteForce brute(g);
      if (brute.shortest > 0) expected.emplace_back(g.n, brute.shortest, brute.backbone());
    }
    for (const SpanningPaths& p : a.thresholds[0].spanning_paths) got.emplace_back(p.size, p.chain_length, p.backbone);
    std::sort(expected.begin(), expected.end());
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, expected) << "trial " << trial;
    spanning_seen += int(got.size());
  }
  EXPECT_GT(spanning_seen, 50);
}

// bottom plate - g1 - g2 - g3 - g4 - top wall at F_c = 5 N (the two boundary contacts), with
// a second path g1 - g9 - g10 - g4, a branch g2 - g5 - g6, a triangle g3 - g7 - g8 and a weak
// contact to g11 that is not in the network at F_c.
TEST(SpanningPaths, ThroughAnalyzeSnapshot) {
  testing::NetworkBuilder b;
  const auto bottom = b.particle({5, 5, 0}, Role::bottom);
  std::vector<std::int64_t> g(12);
  for (int k = 1; k <= 11; ++k) g[k] = b.particle({double(k % 4) + 3, 5, double(k % 5) + 2});
  b.contact(g[1], bottom, 5.0);
  b.contact(g[4], wall_id::top, 5.0);
  b.contact(g[1], g[2], 6.0);
  b.contact(g[2], g[3], 6.0);
  b.contact(g[3], g[4], 6.5);
  b.contact(g[1], g[9], 7.0);
  b.contact(g[9], g[10], 7.0);
  b.contact(g[10], g[4], 7.0);
  b.contact(g[2], g[5], 8.0);
  b.contact(g[5], g[6], 8.0);
  b.contact(g[3], g[7], 6.0);
  b.contact(g[7], g[8], 6.0);
  b.contact(g[8], g[3], 6.0);
  b.contact(g[6], g[11], 1.0);
  AnalysisOptions options;
  const SnapshotAnalysis a = analyze_snapshot(b.snapshot, options);
  ASSERT_DOUBLE_EQ(a.sweep.F_c, 5.0);
  ASSERT_EQ(a.sweep.K_plus_1(), 10u);
  ASSERT_EQ(a.thresholds[0].spec.name, "1Fc");
  ASSERT_EQ(a.thresholds[0].spanning_paths.size(), 1u);
  const SpanningPaths& p = a.thresholds[0].spanning_paths[0];
  EXPECT_EQ(p.size, 10u);
  EXPECT_EQ(p.chain_length, 4u);
  EXPECT_EQ(p.backbone, 6u);
  EXPECT_EQ(p.dangling(), 4u);
  for (std::size_t t = 1; t < a.thresholds.size(); ++t) EXPECT_TRUE(a.thresholds[t].spanning_paths.empty());

  const auto j = snapshot_json(a, std::nullopt, "x.h5");
  EXPECT_EQ(j["chain_length"], 4);
  EXPECT_EQ(j["backbone"], 6);
  EXPECT_EQ(j["dangling"], 4);
  EXPECT_EQ(j["thresholds"][0]["spanning"][0]["chain_length"], 4);
  EXPECT_EQ(j["thresholds"][0]["spanning"][0]["backbone"], 6);
  EXPECT_FALSE(j["thresholds"][1]["spanning"][0].contains("backbone"));
}

// Two clusters span at F_c (a tie): each gets its own measures, label order.
TEST(SpanningPaths, EverySpanningClusterAtFcIsMeasured) {
  testing::NetworkBuilder b;
  const auto a1 = b.particle({2, 5, 3}), a2 = b.particle({2, 5, 5}), a3 = b.particle({2, 5, 7});
  const auto a4 = b.particle({3, 5, 5});
  const auto b1 = b.particle({6, 5, 3}), b2 = b.particle({6, 5, 6});
  b.contact(a1, wall_id::bottom, 9.0);
  b.contact(a1, a2, 2.0);
  b.contact(a2, a3, 2.0);
  b.contact(a2, a4, 3.0);
  b.contact(a3, wall_id::top, 2.0);
  b.contact(b1, wall_id::bottom, 2.0);
  b.contact(b1, b2, 7.0);
  b.contact(b2, wall_id::top, 9.0);
  const auto a = analyze_snapshot(b.snapshot);
  ASSERT_EQ(a.sweep.spanning_sizes_at_F_c, (std::vector<std::uint32_t>{4, 2}));
  ASSERT_EQ(a.thresholds[0].spanning_paths.size(), 2u);
  EXPECT_EQ(a.thresholds[0].spanning_paths[0].chain_length, 3u);
  EXPECT_EQ(a.thresholds[0].spanning_paths[0].backbone, 3u);
  EXPECT_EQ(a.thresholds[0].spanning_paths[0].dangling(), 1u);
  EXPECT_EQ(a.thresholds[0].spanning_paths[1].chain_length, 2u);
  EXPECT_EQ(a.thresholds[0].spanning_paths[1].backbone, 2u);
}

}  // namespace
}  // namespace gouge::analysis
