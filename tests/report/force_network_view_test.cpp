// The 3D view's network built from a snapshot: which contacts count, and where they end.
#include <gtest/gtest.h>

#include "report/force_network_view.h"

namespace gouge {
namespace {

// Two gouge particles in contact, a top-plate particle above the first (written plate first),
// a bottom wall below the second and a side wall beside it.
Snapshot small_snapshot() {
  Snapshot s;
  s.step = 7;
  s.box = {{0, 0, 0}, {1, 1, 1}, {true, false, false}};
  s.particles.id = {10, 11, 12};
  s.particles.radius_m = {0.05, 0.05, 0.05};
  s.particles.position_m = {{0.05, 0.5, 0.5}, {0.95, 0.5, 0.5}, {0.05, 0.5, 0.6}};
  s.particles.velocity_m_per_s.assign(3, {});
  s.particles.angular_velocity_rad_per_s.assign(3, {});
  s.particles.role = {Role::gouge, Role::gouge, Role::top};
  auto add = [&](std::int64_t i, std::int64_t j, Vec3 f, Vec3 branch) {
    s.contacts.id_i.push_back(i);
    s.contacts.id_j.push_back(j);
    s.contacts.contact_point_m.push_back({});
    s.contacts.force_normal_n.push_back(f);
    s.contacts.force_tangential_n.push_back({});
    s.contacts.branch_m.push_back(branch);
    s.contacts.overlap_m.push_back(1e-4);
  };
  add(10, 11, {3, 0, 0}, {-0.1, 0, 0});       // across the periodic x boundary
  add(12, 10, {0, 0, 2}, {0, 0, -0.1});       // plate first
  add(11, wall_id::bottom, {0, 0, 1}, {0, 0, -0.2});
  add(11, wall_id::side_lo, {0, 5, 0}, {0, -0.1, 0});  // not part of the network
  return s;
}

TEST(ForceNetworkView, KeepsGougeAndBoundaryContactsButNotSideWalls) {
  const auto net = network_from_snapshot(small_snapshot(), 0.0);
  EXPECT_EQ(net.size(), 3u);
  EXPECT_EQ(net.contacts_total, 3u);
  EXPECT_DOUBLE_EQ(net.f_mean_n, 2.0);
  EXPECT_DOUBLE_EQ(net.f_max_n, 3.0);
}

TEST(ForceNetworkView, ListsBoundaryContactsFromTheirGougeParticle) {
  const auto net = network_from_snapshot(small_snapshot(), 0.0);
  for (std::size_t k = 0; k < net.size(); ++k) EXPECT_EQ(net.role[net.i[k]], 0u);
  // The plate contact, written plate first, ends at the plate particle: x_10 + (x_12 - x_10).
  EXPECT_NEAR(net.end_m[1].z, 0.6, 1e-12);
  EXPECT_EQ(net.role[net.j[1]], 1u);
}

TEST(ForceNetworkView, UnwrapsByTheBranchAndStopsWallContactsAtTheWall) {
  const auto net = network_from_snapshot(small_snapshot(), 0.0);
  EXPECT_NEAR(net.end_m[0].x, -0.05, 1e-12);  // outside the box, not across it
  EXPECT_EQ(net.j[2], -1);
  EXPECT_NEAR(net.end_m[2].z, 0.4, 1e-12);    // half the doubled branch
}

TEST(ForceNetworkView, CountsTheContactsTheAnalysisCountsAWallInIdIIncluded) {
  // Foreign files may write the wall first: the analysis takes it as a boundary contact of
  // particle 11, so the view does too (it used to refuse the snapshot).
  Snapshot s = small_snapshot();
  s.contacts.id_i[2] = wall_id::bottom;
  s.contacts.id_j[2] = 11;
  s.contacts.branch_m[2] = {0, 0, 0.2};  // from the wall's mirror image to particle 11
  const auto net = network_from_snapshot(s, 0.0);
  ASSERT_EQ(net.size(), 3u);
  EXPECT_DOUBLE_EQ(net.f_mean_n, 2.0);  // (3 + 2 + 1) / 3, the side wall left out
  EXPECT_EQ(net.j[2], -1);
  EXPECT_EQ(net.role[net.i[2]], 0u);
  EXPECT_NEAR(net.end_m[2].z, 0.4, 1e-12);  // still the contact point at the wall
}

TEST(ForceNetworkView, CutKeepsContactsAtOrAboveTheFraction) {
  const auto net = network_from_snapshot(small_snapshot(), 1.0);  // F >= F_mean = 2
  EXPECT_EQ(net.size(), 2u);
  EXPECT_EQ(net.contacts_total, 3u);
}

TEST(ForceNetworkView, EmbeddingSortsByForceDescending) {
  const auto j = embed_network(network_from_snapshot(small_snapshot(), 0.0));
  EXPECT_EQ(j["contacts"]["count"], 3);
  // forces 3, 2, 1 as float64 little endian
  EXPECT_EQ(j["contacts"]["force"], "AAAAAAAACEAAAAAAAAAAQAAAAAAAAPA/");  // python: struct.pack("<3d", 3, 2, 1)
}

}  // namespace
}  // namespace gouge
