#pragma once
// The domain decomposition: the box cut into nx x ny bricks along x (the shear direction,
// periodic) and y (across it); the layer normal z stays whole. Rank r holds brick
// (r % nx, r / nx). The cuts are even unless set (the load balance moves them). Pure
// geometry: the same answer on every rank.
#include <array>
#include <vector>

#include "core/snapshot.h"
#include "core/vec3.h"

namespace gouge {

struct BrickGrid {
  Box box;
  int nx = 1, ny = 1;
  // The faces along x and y (count + 1 each, from box.lo to box.hi); empty: even cuts.
  std::array<std::vector<double>, 2> faces{};

  int bricks() const { return nx * ny; }
  int count(int dim) const { return dim == 0 ? nx : dim == 1 ? ny : 1; }
  // brick index along dim (0 = x, 1 = y) of rank r, and the rank of a brick
  int index_of_rank(int rank, int dim) const { return dim == 0 ? rank % nx : rank / nx; }
  int rank_of(int ix, int iy) const { return iy * nx + ix; }
  // The brick a position belongs to along dim (clamped: grains poke slightly through side walls).
  int index_along(int dim, double coordinate) const;
  int owner_of(const Vec3& x) const { return rank_of(index_along(0, x.x), index_along(1, x.y)); }
  double lower(int dim, int index) const;  // brick faces
  double upper(int dim, int index) const { return lower(dim, index + 1); }
  std::vector<double> faces_along(int dim) const;  // (count + 1, set or even)
  // The neighbour of `rank` one brick up (+1) or down (-1) along dim; -1 where a wall ends it.
  int neighbour(int rank, int dim, int step) const;
};

// The grid for `ranks` ranks with the least cut area, among those whose bricks are at least
// `min_width_m` wide (the ghost reach) along each cut direction. Throws when none is.
BrickGrid choose_brick_grid(int ranks, const Box& box, double min_width_m);

}  // namespace gouge
