// The load balance's cuts, against widths worked out by hand: a slab that took twice as long
// per metre gets half the width (half way there per balance), a face never moves further than
// allowed nor leaves a slab narrower than the minimum, and nothing moves without times.
#include <gtest/gtest.h>

#include "engine/brick_balance.h"
#include "engine/brick_grid.h"

namespace gouge {
namespace {

TEST(BrickBalance, equal_times_leave_the_faces_where_they_are) {
  const std::vector<double> faces{0, 1, 3, 4};
  // 1 s each, for 1 m, 2 m and 1 m (the middle CPU is twice as fast): balanced already
  auto out = balanced_faces(faces, {1.0, 1.0, 1.0}, 0.1, 10.0);
  for (std::size_t k = 0; k < faces.size(); ++k) EXPECT_NEAR(out[k], faces[k], 1e-12);
  // 1 s, 2 s, 1 s: the same cost per metre everywhere, so even widths (4/3 m) are the goal,
  // and half way there the faces are at 7/6 and 17/6
  out = balanced_faces(faces, {1.0, 2.0, 1.0}, 0.1, 10.0);
  EXPECT_NEAR(out[1], 7.0 / 6.0, 1e-12);
  EXPECT_NEAR(out[2], 17.0 / 6.0, 1e-12);
}

TEST(BrickBalance, a_slower_slab_gets_a_narrower_brick_half_way_per_balance) {
  // two slabs of 6 m; the first took 2 s, the second 1 s: the equal-time cut is at 4 m (a
  // metre of the first costs twice as much), half way from 6 is 5
  auto out = balanced_faces({0, 6, 12}, {2.0, 1.0}, 0.1, 10.0);
  EXPECT_NEAR(out[1], 5.0, 1e-12);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(out[2], 12.0);
  // again with the times that cut gives (2 s per 6 m -> 5 m take 5/3 s; 7 m at 1/6 s per m
  // take 7/6 s): the cut goes on towards 4
  out = balanced_faces(out, {5.0 / 3.0, 7.0 / 6.0}, 0.1, 10.0);
  EXPECT_NEAR(out[1], 4.5, 1e-12);
}

TEST(BrickBalance, faces_move_at_most_the_step_and_keep_the_minimum_width) {
  // first slab 100 times as costly: the cut would go far down; only 0.5 m a balance
  auto out = balanced_faces({0, 6, 12}, {100.0, 1.0}, 0.1, 0.5);
  EXPECT_NEAR(out[1], 5.5, 1e-12);
  // the minimum width stops it: slabs of 1.2 m, 0.8 m at least
  out = balanced_faces({0, 1.2, 2.4}, {100.0, 1.0}, 0.8, 10.0);
  EXPECT_NEAR(out[1], 0.8, 1e-12);
  out = balanced_faces({0, 1.2, 2.4}, {1.0, 100.0}, 0.8, 10.0);
  EXPECT_NEAR(out[1], 1.6, 1e-12);
}

TEST(BrickBalance, no_times_no_move) {
  const std::vector<double> faces{0, 1, 2};
  EXPECT_EQ(balanced_faces(faces, {0.0, 1.0}, 0.1, 1.0), faces);
  EXPECT_EQ(balanced_faces({0, 2}, {1.0}, 0.1, 1.0), (std::vector<double>{0, 2}));
}

TEST(BrickBalance, a_grid_with_set_faces_places_positions_between_them) {
  BrickGrid g;
  g.box.lo = {0, 0, 0};
  g.box.hi = {12, 5, 1};
  g.box.periodic = {true, false, false};
  g.nx = 3;
  EXPECT_EQ(g.index_along(0, 4.1), 1);  // even: faces at 0, 4, 8, 12
  g.faces[0] = {0, 4.5, 7, 12};
  EXPECT_EQ(g.lower(0, 1), 4.5);
  EXPECT_EQ(g.upper(0, 1), 7.0);
  EXPECT_EQ(g.index_along(0, 4.1), 0);
  EXPECT_EQ(g.index_along(0, 4.5), 1);  // a face belongs to the brick above it
  EXPECT_EQ(g.index_along(0, 6.99), 1);
  EXPECT_EQ(g.index_along(0, 7.0), 2);
  EXPECT_EQ(g.index_along(0, 12.5), 2);  // (clamped, as the even grid)
  EXPECT_EQ(g.index_along(0, -0.1), 0);
  EXPECT_EQ(g.faces_along(0), g.faces[0]);
  EXPECT_EQ(g.owner_of({7.5, 1, 0}), 2);
}

}  // namespace
}  // namespace gouge
