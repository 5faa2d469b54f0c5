#include <gtest/gtest.h>

#include <cmath>

#include "analysis/snapshot_analysis.h"
#include "core/error.h"
#include "network_builder.h"

namespace gouge::analysis {
namespace {

using testing::NetworkBuilder;

AnalysisOptions thresholds(std::initializer_list<const char*> names) {
  AnalysisOptions o;
  o.thresholds.clear();
  for (const char* n : names) o.thresholds.push_back(parse_threshold(n));
  return o;
}

// bottom plate - g1 - g2 - g3 - top plate, with a weak side branch g4 on g2.
TEST(Percolation, SingleChainHasFcAtItsWeakestLink) {
  NetworkBuilder b;
  const auto bottom = b.particle({5, 5, 0}, Role::bottom);
  const auto g1 = b.particle({5, 5, 1}), g2 = b.particle({5, 5, 2}), g3 = b.particle({5, 5, 3});
  const auto top = b.particle({5, 5, 4}, Role::top);
  const auto g4 = b.particle({6, 5, 2});
  b.contact(g1, bottom, 5.0);
  b.contact(g1, g2, 3.0);
  b.contact(g2, g3, 4.0);
  b.contact(top, g3, 6.0);  // plate particle first: the order of a contact's ends is free
  b.contact(g2, g4, 1.0);
  const auto a = analyze_snapshot(b.snapshot, thresholds({"1Fc", "1N", "3.5N"}));
  EXPECT_DOUBLE_EQ(a.forces.F_mean, 19.0 / 5.0);
  EXPECT_DOUBLE_EQ(a.forces.F_max, 6.0);
  EXPECT_DOUBLE_EQ(a.sweep.F_c, 3.0);
  EXPECT_EQ(a.sweep.K_plus_1(), 3u);
  ASSERT_EQ(a.sweep.spanning_sizes_at_F_c.size(), 1u);
  EXPECT_EQ(a.sweep.network_contacts_at_F_c, 4u);
  EXPECT_EQ(a.sweep.at(3.0).spanning_clusters, 1u);
  EXPECT_EQ(a.sweep.at(3.0000001).spanning_clusters, 0u);
  EXPECT_EQ(a.sweep.at(1.0).largest_spanning_size, 4u);
  EXPECT_EQ(a.sweep.at(0.5).largest_spanning_size, 4u);
  ASSERT_EQ(a.thresholds.size(), 3u);
  EXPECT_EQ(a.thresholds[0].clusters.spanning_clusters, 1u);
  EXPECT_EQ(a.thresholds[0].clusters.clusters[0].size, 3u);
  EXPECT_EQ(a.thresholds[0].clusters.clusters[0].top_particles, 1u);
  EXPECT_EQ(a.thresholds[0].clusters.clusters[0].bottom_particles, 1u);
  EXPECT_EQ(a.thresholds[1].clusters.clusters[0].size, 4u);
  EXPECT_EQ(a.thresholds[1].clusters.clusters[0].contacts, 5u);
  // At 3.5 N the chain is broken in two, neither spans.
  EXPECT_EQ(a.thresholds[2].clusters.spanning_clusters, 0u);
  EXPECT_EQ(a.thresholds[2].clusters.clusters.size(), 2u);
}

// A run keeps every snapshot's analysis after release_per_contact_data: the per-contact arrays
// must really be freed (assigning {} to a vector only clears it), the numbers kept.
TEST(Percolation, ReleasedAnalysisHoldsNoPerContactMemory) {
  NetworkBuilder b;
  const auto bottom = b.particle({5, 5, 0}, Role::bottom);
  const auto g1 = b.particle({5, 5, 1}), g2 = b.particle({5, 5, 2});
  const auto top = b.particle({5, 5, 3}, Role::top);
  const auto g3 = b.particle({6, 5, 1}), g4 = b.particle({7, 5, 1});
  b.contact(g1, bottom, 5.0);
  b.contact(g1, g2, 3.0);
  b.contact(g2, top, 4.0);
  b.contact(g3, g4, 1.0);  // a second, non-spanning cluster
  auto a = analyze_snapshot(b.snapshot, thresholds({"1Fc", "0.1Fc"}));
  ASSERT_EQ(a.thresholds[1].clusters.clusters.size(), 2u);
  a.release_per_contact_data();
  const auto& g = a.graph;
  for (std::size_t capacity :
       {g.particle_of_node.capacity(), g.contact_index.capacity(), g.force_n.capacity(),
        g.node_a.capacity(), g.node_b.capacity(), g.branch_m.capacity(),
        g.force_vector_n.capacity(), a.order.capacity(), a.sweep.curve.capacity(),
        a.sweep.events.capacity()})
    EXPECT_EQ(capacity, 0u);
  EXPECT_EQ(g.node_of_particle.capacity(), 0u);
  for (const auto& t : a.thresholds) {
    EXPECT_EQ(t.clusters.label_of_contact.capacity(), 0u);
    EXPECT_EQ(t.clusters.label_of_node.capacity(), 0u);
    ASSERT_EQ(t.clusters.spanning_clusters, 1u);
    ASSERT_EQ(t.clusters.clusters.size(), 1u);  // the spanning cluster's info stays
    EXPECT_EQ(t.clusters.clusters[0].size, 2u);
    EXPECT_EQ(t.spanning_geometry.size(), 1u);
  }
  EXPECT_DOUBLE_EQ(a.sweep.F_c, 3.0);
  EXPECT_EQ(a.sweep.K_plus_1(), 2u);
}

// Two chains that share only a top-plate particle stay two clusters.
TEST(Percolation, ChainsMeetingOnlyAtAPlateStayTwoClusters) {
  NetworkBuilder b;
  const auto top = b.particle({5, 5, 9}, Role::top);
  const auto a1 = b.particle({4, 5, 3}), a2 = b.particle({4, 5, 6});
  const auto b1 = b.particle({6, 5, 3}), b2 = b.particle({6, 5, 6});
  b.contact(a1, wall_id::bottom, 9.0);
  b.contact(a1, a2, 5.0);
  b.contact(a2, top, 9.0);
  b.contact(b1, wall_id::bottom, 9.0);
  b.contact(b1, b2, 3.0);
  b.contact(b2, top, 9.0);
  const auto a = analyze_snapshot(b.snapshot, thresholds({"1Fc", "3N", "0.1N"}));
  EXPECT_DOUBLE_EQ(a.sweep.F_c, 5.0);
  EXPECT_EQ(a.sweep.K_plus_1(), 2u);
  const auto at3 = a.sweep.at(3.0);
  EXPECT_EQ(at3.spanning_clusters, 2u);
  EXPECT_EQ(at3.largest_spanning_size, 2u);
  EXPECT_EQ(at3.spanning_particles, 4u);
  EXPECT_EQ(a.thresholds[1].clusters.spanning_clusters, 2u);
  EXPECT_EQ(a.thresholds[2].clusters.spanning_clusters, 2u);
  // Labels: the clusters differ and every contact has one.
  const auto& labels = a.thresholds[1].clusters.label_of_contact;
  EXPECT_NE(labels[1], labels[4]);
  for (auto l : labels) EXPECT_GE(l, 0);
  ASSERT_EQ(a.sweep.events.size(), 2u);
  EXPECT_FALSE(a.sweep.events[1].merge);
}

TEST(Percolation, MergingSpanningClustersCountsAsOne) {
  NetworkBuilder b;
  const auto a1 = b.particle({4, 5, 3}), b1 = b.particle({6, 5, 3});
  b.contact(a1, wall_id::bottom, 9.0);
  b.contact(a1, wall_id::top, 9.0);
  b.contact(b1, wall_id::bottom, 8.0);
  b.contact(b1, wall_id::top, 8.0);
  b.contact(a1, b1, 2.0);
  const auto a = analyze_snapshot(b.snapshot, thresholds({"1Fc"}));
  EXPECT_DOUBLE_EQ(a.sweep.F_c, 9.0);
  EXPECT_EQ(a.sweep.K_plus_1(), 1u);  // one particle touching both walls spans alone
  EXPECT_EQ(a.sweep.at(8.0).spanning_clusters, 2u);
  EXPECT_EQ(a.sweep.at(2.0).spanning_clusters, 1u);
  EXPECT_EQ(a.sweep.at(2.0).largest_spanning_size, 2u);
  ASSERT_EQ(a.sweep.events.size(), 3u);
  EXPECT_TRUE(a.sweep.events[2].merge);
  EXPECT_EQ(a.sweep.events[2].size, 2u);
}

// Two chains whose weakest links have exactly the same force: both span at F_c.
TEST(Percolation, TiesAtFcGiveEverySpanningCluster) {
  NetworkBuilder b;
  const auto a1 = b.particle({2, 5, 3}), a2 = b.particle({2, 5, 5}), a3 = b.particle({2, 5, 7});
  const auto b1 = b.particle({6, 5, 3}), b2 = b.particle({6, 5, 6});
  b.contact(a1, wall_id::bottom, 9.0);
  b.contact(a1, a2, 2.0);
  b.contact(a2, a3, 2.0);
  b.contact(a3, wall_id::top, 2.0);
  b.contact(b1, wall_id::bottom, 2.0);
  b.contact(b1, b2, 7.0);
  b.contact(b2, wall_id::top, 9.0);
  const auto a = analyze_snapshot(b.snapshot, thresholds({"1Fc"}));
  EXPECT_DOUBLE_EQ(a.sweep.F_c, 2.0);
  EXPECT_EQ(a.sweep.spanning_sizes_at_F_c, (std::vector<std::uint32_t>{3, 2}));
  EXPECT_EQ(a.sweep.K_plus_1(), 3u);
  EXPECT_EQ(a.thresholds[0].clusters.spanning_clusters, 2u);
  EXPECT_EQ(a.thresholds[0].clusters.clusters[0].size, 3u);  // largest first
  EXPECT_EQ(a.thresholds[0].clusters.clusters[1].size, 2u);
  EXPECT_EQ(a.sweep.network_contacts_at_F_c, 7u);
}

TEST(Percolation, NetworkThatNeverSpansReportsNoFc) {
  NetworkBuilder b;
  const auto g1 = b.particle({5, 5, 1}), g2 = b.particle({5, 5, 2});
  b.contact(g1, wall_id::bottom, 2.0);
  b.contact(g1, g2, 1.0);
  b.contact(g2, wall_id::side_lo, 100.0);  // side walls are neither boundaries nor forces
  const auto a = analyze_snapshot(b.snapshot, thresholds({"1Fc", "0.5N"}));
  EXPECT_TRUE(std::isnan(a.sweep.F_c));
  EXPECT_FALSE(a.sweep.percolates());
  EXPECT_EQ(a.sweep.K_plus_1(), 0u);
  EXPECT_TRUE(a.sweep.spanning_sizes_at_F_c.empty());
  EXPECT_DOUBLE_EQ(a.forces.F_max, 2.0);
  EXPECT_EQ(a.graph.n_ignored, 1u);
  EXPECT_FALSE(a.thresholds[0].F_t.has_value());
  ASSERT_TRUE(a.thresholds[1].F_t.has_value());
  EXPECT_EQ(a.thresholds[1].clusters.spanning_clusters, 0u);
  EXPECT_EQ(a.thresholds[1].clusters.clusters.size(), 1u);
  EXPECT_EQ(a.thresholds[1].clusters.clusters[0].size, 2u);
}

TEST(Percolation, EmptySnapshotDoesNotCrash) {
  NetworkBuilder b;
  const auto a = analyze_snapshot(b.snapshot);
  EXPECT_TRUE(std::isnan(a.forces.F_mean));
  EXPECT_FALSE(a.sweep.percolates());
  EXPECT_TRUE(a.sweep.curve.empty());
}

// A ladder with known answers at several thresholds:
//   left chain  L1-L2-L3 (forces 8, 6 to walls 10/10): spans at 6
//   right chain R1-R2    (forces 4, walls 10/10):      spans at 4 (a second cluster)
//   rung L2-R1 at 3:     merges them: one cluster of 5
//   dangling D on R2 at 1
TEST(Percolation, KnownSpanningCountsAtSeveralThresholds) {
  NetworkBuilder b;
  const auto L1 = b.particle({2, 5, 2}), L2 = b.particle({2, 5, 5}), L3 = b.particle({2, 5, 8});
  const auto R1 = b.particle({5, 5, 2}), R2 = b.particle({5, 5, 8}), D = b.particle({7, 5, 8});
  b.contact(L1, wall_id::bottom, 10.0);
  b.contact(L1, L2, 8.0);
  b.contact(L2, L3, 6.0);
  b.contact(L3, wall_id::top, 10.0);
  b.contact(R1, wall_id::bottom, 10.0);
  b.contact(R1, R2, 4.0);
  b.contact(R2, wall_id::top, 10.0);
  b.contact(L2, R1, 3.0);
  b.contact(R2, D, 1.0);
  const auto a = analyze_snapshot(b.snapshot, thresholds({"1Fc", "0.5Fc", "0.4Fmax", "2N"}));
  EXPECT_DOUBLE_EQ(a.sweep.F_c, 6.0);
  EXPECT_DOUBLE_EQ(a.sweep.F_c / a.forces.F_max, 0.6);
  EXPECT_EQ(a.sweep.K_plus_1(), 3u);
  struct Expect { double F_t; std::uint32_t spanning, largest, total; };
  for (const Expect& e : {Expect{10.0, 0, 0, 0}, Expect{7.0, 0, 0, 0}, Expect{6.0, 1, 3, 3},
                          Expect{5.0, 1, 3, 3}, Expect{4.0, 2, 3, 5}, Expect{3.0, 1, 5, 5},
                          Expect{2.0, 1, 5, 5}, Expect{1.0, 1, 6, 6}, Expect{0.0, 1, 6, 6}}) {
    const SweepPoint p = a.sweep.at(e.F_t);
    EXPECT_EQ(p.spanning_clusters, e.spanning) << "F_t " << e.F_t;
    EXPECT_EQ(p.largest_spanning_size, e.largest) << "F_t " << e.F_t;
    EXPECT_EQ(p.spanning_particles, e.total) << "F_t " << e.F_t;
  }
  // Named thresholds: 0.5Fc = 3 N, 0.4Fmax = 4 N, 2 N.
  EXPECT_DOUBLE_EQ(*a.thresholds[1].F_t, 3.0);
  EXPECT_EQ(a.thresholds[1].clusters.spanning_clusters, 1u);
  EXPECT_EQ(a.thresholds[1].clusters.clusters[0].size, 5u);
  EXPECT_DOUBLE_EQ(*a.thresholds[2].F_t, 4.0);
  EXPECT_EQ(a.thresholds[2].clusters.spanning_clusters, 2u);
  EXPECT_EQ(a.thresholds[2].clusters.clusters[0].size, 3u);
  EXPECT_EQ(a.thresholds[2].clusters.clusters[1].size, 2u);
  EXPECT_EQ(a.thresholds[2].spanning_geometry.size(), 2u);
  EXPECT_EQ(a.thresholds[3].clusters.spanning_clusters, 1u);
  EXPECT_EQ(a.thresholds[3].clusters.largest_cluster_size(), 5u);
  EXPECT_EQ(a.thresholds[3].clusters.clusters.size(), 1u);  // D has no contact >= 2 N
}

TEST(Percolation, UnknownParticleIdIsAnError) {
  NetworkBuilder b;
  const auto g1 = b.particle({5, 5, 1});
  b.contact(g1, wall_id::bottom, 2.0);
  b.snapshot.contacts.id_j[0] = 99999;
  try {
    analyze_snapshot(b.snapshot);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("99999"), std::string::npos) << e.what();
  }
}

TEST(Percolation, InconsistentArraysAreAnError) {
  NetworkBuilder b;
  const auto g1 = b.particle({5, 5, 1});
  b.contact(g1, wall_id::bottom, 2.0);
  b.snapshot.contacts.branch_m.clear();
  EXPECT_THROW(analyze_snapshot(b.snapshot), Error);
}

// --force normal: F = |f_n|. Chain A carries its load as normal force (3 N in every link),
// chain B (three links) with a large tangential part: f_n 2 N and f_t 2.5 N at right angles,
// |f_n + f_t| = 3.20 N. The total force makes B the percolating chain; the normal force makes A.
TEST(Percolation, NormalForceMeasureChangesWhichChainPercolates) {
  NetworkBuilder b;
  const auto a1 = b.particle({2, 5, 4}), a2 = b.particle({2, 5, 6});
  const auto b1 = b.particle({6, 5, 3}), b2 = b.particle({6, 5, 5}), b3 = b.particle({6, 5, 7});
  const auto link = [&](std::int64_t i, std::int64_t j, double normal, double tangential) {
    b.contact(i, j, 1.0);
    auto& c = b.snapshot.contacts;
    const Vec3 along = c.branch_m.back() / norm(c.branch_m.back());
    c.force_normal_n.back() = along * normal;
    c.force_tangential_n.back() = Vec3{1, 0, 0} * tangential;  // branches are along z
  };
  link(a1, wall_id::bottom, 3.0, 0.0);
  link(a1, a2, 3.0, 0.0);
  link(a2, wall_id::top, 3.0, 0.0);
  link(b1, wall_id::bottom, 2.0, 2.5);
  link(b1, b2, 2.0, 2.5);
  link(b2, b3, 2.0, 2.5);
  link(b3, wall_id::top, 2.0, 2.5);
  AnalysisOptions options = thresholds({"1Fc"});
  const auto total = analyze_snapshot(b.snapshot, options);
  EXPECT_EQ(total.force, ForceMeasure::total);
  EXPECT_NEAR(total.sweep.F_c, std::sqrt(2.0 * 2.0 + 2.5 * 2.5), 1e-12);
  EXPECT_EQ(total.sweep.K_plus_1(), 3u);
  EXPECT_NEAR(total.forces.F_mean, (3 * 3.0 + 4 * std::sqrt(10.25)) / 7.0, 1e-12);
  options.force = ForceMeasure::normal;
  const auto normal = analyze_snapshot(b.snapshot, options);
  EXPECT_EQ(normal.force, ForceMeasure::normal);
  EXPECT_DOUBLE_EQ(normal.sweep.F_c, 3.0);
  EXPECT_EQ(normal.sweep.K_plus_1(), 2u);
  EXPECT_NEAR(normal.forces.F_mean, (3 * 3.0 + 4 * 2.0) / 7.0, 1e-12);
  // The orientation analysis sees the normal force's direction: along z, so the fabric of the
  // strong (F > F_mean) contacts is vertical.
  EXPECT_NEAR(normal.orientation.fabric_strong.angle_deg, 90.0, 1e-9);
}

}  // namespace
}  // namespace gouge::analysis
