// The domain decomposition's geometry: the grid with the least cut area that keeps bricks at
// least the ghost reach wide, brick faces consistent with the owner of a position, neighbours
// across the periodic x boundary and none beyond a side wall.
#include <gtest/gtest.h>

#include "core/error.h"
#include "engine/brick_grid.h"

namespace gouge {
namespace {

Box shear_box(double lx, double ly) {
  Box b;
  b.lo = {0, 0, -1};
  b.hi = {lx, ly, 1};
  b.periodic = {true, false, false};
  return b;
}

TEST(BrickGrid, one_rank_is_one_brick) {
  const BrickGrid g = choose_brick_grid(1, shear_box(1, 1), 0.5);
  EXPECT_EQ(g.nx, 1);
  EXPECT_EQ(g.ny, 1);
  EXPECT_EQ(g.owner_of({0.9, 0.9, 0}), 0);
}

TEST(BrickGrid, cuts_the_long_direction_first_and_counts_faces) {
  // 4 ranks, x 4 long and y 1 wide: 4 x-cuts (periodic: 4 faces of area 1 x 2) = 8 beat
  // 2 x 2 (2 faces of area 2 + 1 face of area 8 = 12) and y cuts alone (3 faces of 8).
  BrickGrid g = choose_brick_grid(4, shear_box(4, 1), 0.1);
  EXPECT_EQ(g.nx, 4);
  EXPECT_EQ(g.ny, 1);
  // 9 ranks, 3 x 3 square: 3 x 3 (3 x-faces + 2 y-faces of area 6: 30) beats 9 x 1 (54)
  // and 1 x 9 (8 faces: 48)
  g = choose_brick_grid(9, shear_box(3, 3), 0.1);
  EXPECT_EQ(g.nx, 3);
  EXPECT_EQ(g.ny, 3);
  // 3 ranks, square: 3 x 1 (3 faces) and 1 x 3 (2 faces, walls in y): y wins
  g = choose_brick_grid(3, shear_box(2, 2), 0.1);
  EXPECT_EQ(g.nx, 1);
  EXPECT_EQ(g.ny, 3);
}

TEST(BrickGrid, keeps_bricks_as_wide_as_the_reach_or_says_why_not) {
  const BrickGrid g = choose_brick_grid(4, shear_box(4, 1), 0.6);  // y cuts too narrow, x fine
  EXPECT_EQ(g.nx, 4);
  EXPECT_THROW(choose_brick_grid(8, shear_box(4, 1), 0.6), Error);
  try {
    choose_brick_grid(8, shear_box(4, 1), 0.6);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("too small for 8 ranks"), std::string::npos);
  }
}

TEST(BrickGrid, faces_owners_and_neighbours_agree) {
  BrickGrid g;
  g.box = shear_box(3, 2);
  g.nx = 3;
  g.ny = 2;
  for (int r = 0; r < g.bricks(); ++r) {
    const int ix = g.index_of_rank(r, 0), iy = g.index_of_rank(r, 1);
    EXPECT_EQ(g.rank_of(ix, iy), r);
    const Vec3 centre{0.5 * (g.lower(0, ix) + g.upper(0, ix)), 0.5 * (g.lower(1, iy) + g.upper(1, iy)), 0};
    EXPECT_EQ(g.owner_of(centre), r);
  }
  EXPECT_EQ(g.owner_of({-0.1, -0.1, 0}), 0);  // poking through a wall: the nearest brick
  EXPECT_EQ(g.owner_of({2.99, 1.99, 0}), 5);
  // x is periodic: brick 0's lower neighbour is brick 2; y has walls: none below row 0
  EXPECT_EQ(g.neighbour(0, 0, -1), 2);
  EXPECT_EQ(g.neighbour(2, 0, +1), 0);
  EXPECT_EQ(g.neighbour(0, 1, -1), -1);
  EXPECT_EQ(g.neighbour(0, 1, +1), 3);
  EXPECT_EQ(g.neighbour(3, 1, +1), -1);
}

}  // namespace
}  // namespace gouge
