// The order of the spatial sort: slabs across x in x order (within pencils along y for a wide
// cell), so that the two particles of every neighbouring pair sit within about two slabs of
// slots of each other, which the force pass's blocks rely on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "engine/spatial_sort.h"

namespace gouge {
namespace {

Box box_of(double lx, double ly, double lz) {
  Box b;
  b.lo = {0, 0, 0};
  b.hi = {lx, ly, lz};
  b.periodic = {true, false, false};
  return b;
}

// Particles on a jittered grid of spacing h (one per cell), in random order.
std::vector<Vec3> grid_particles(const Box& box, double h, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(0.1, 0.9);
  std::vector<Vec3> x;
  const Vec3 len = box.length();
  for (int i = 0; i < static_cast<int>(len.x / h); ++i)
    for (int j = 0; j < static_cast<int>(len.y / h); ++j)
      for (int k = 0; k < static_cast<int>(len.z / h); ++k)
        x.push_back({(i + jitter(rng)) * h, (j + jitter(rng)) * h, (k + jitter(rng)) * h});
  std::shuffle(x.begin(), x.end(), rng);
  return x;
}

// The largest slot distance between two particles of one pencil closer than `reach`, once
// sorted by key, and the share of such pairs that cross into another pencil.
struct Reach {
  std::size_t widest = 0;
  double crossing_share = 0.0;
};
Reach widest_pair(const std::vector<Vec3>& x, const SpatialOrder& order, double reach, double lx, double h) {
  std::vector<std::size_t> slot(x.size());
  std::iota(slot.begin(), slot.end(), 0);
  std::stable_sort(slot.begin(), slot.end(), [&](std::size_t a, std::size_t b) { return order.key(x[a]) < order.key(x[b]); });
  std::vector<std::size_t> where(x.size());
  for (std::size_t s = 0; s < slot.size(); ++s) where[slot[s]] = s;
  Reach r;
  std::size_t pairs = 0, crossing = 0;
  const double pencil = order.pencil_cells() * h;
  for (std::size_t a = 0; a < x.size(); ++a)
    for (std::size_t b = a + 1; b < x.size(); ++b) {
      Vec3 d = x[a] - x[b];
      // (pairs across the periodic boundary lie a whole cell of slots apart: not counted)
      if (std::abs(d.x) > 0.5 * lx || norm2(d) >= reach * reach) continue;
      ++pairs;
      if (std::floor(x[a].y / pencil) != std::floor(x[b].y / pencil)) {
        ++crossing;
        continue;
      }
      r.widest = std::max(r.widest, where[a] > where[b] ? where[a] - where[b] : where[b] - where[a]);
    }
  r.crossing_share = static_cast<double>(crossing) / static_cast<double>(std::max<std::size_t>(pairs, 1));
  return r;
}

TEST(SpatialOrder, slabs_across_x_come_in_x_order) {
  const double h = 1e-3;
  const Box box = box_of(0.03, 0.005, 0.02);  // 30 x 5 x 20 cells
  const SpatialOrder order(box, h, 3000);
  EXPECT_EQ(order.pencil_cells(), 5);  // a slab of 100 particles: one pencil
  // every position of slab 3 comes before every position of slab 4, whatever its y and z
  EXPECT_LT(order.key({3.99e-3, 4.9e-3, 19.9e-3}), order.key({4.01e-3, 0.1e-3, 0.1e-3}));
  EXPECT_LT(order.key({3.5e-3, 0.5e-3, 0.5e-3}), order.key({3.5e-3, 0.5e-3, 1.5e-3}));
}

TEST(SpatialOrder, a_wide_cell_is_cut_into_pencils_along_y) {
  const double h = 1e-3;
  const Box box = box_of(0.02, 0.2, 0.01);  // 20 x 200 x 10 cells, one particle each
  const SpatialOrder order(box, h, 40000);
  // kSlabParticles per slab of a pencil: 512 / 10 cells along z, rounded down
  EXPECT_EQ(order.pencil_cells(), static_cast<int>(kSlabParticles / 10));
  const double pencil = order.pencil_cells() * h;
  // the whole of the first pencil (all x) before the second
  EXPECT_LT(order.key({19.5e-3, pencil - 0.5e-3, 9.5e-3}), order.key({0.5e-3, pencil + 0.5e-3, 0.5e-3}));
}

TEST(SpatialOrder, neighbours_in_a_pencil_lie_within_two_slabs_of_slots) {
  const double h = 1e-3;
  for (const Box& box : {box_of(0.03, 0.006, 0.012), box_of(0.012, 0.12, 0.012)}) {
    const auto x = grid_particles(box, h, 3);
    const SpatialOrder order(box, h, x.size());
    const std::size_t slab = static_cast<std::size_t>(order.pencil_cells()) * static_cast<std::size_t>(box.length().z / h + 0.5);
    const Reach r = widest_pair(x, order, h, box.length().x, h);
    EXPECT_LE(r.widest, 2 * slab) << "slab of " << slab;
    EXPECT_GE(r.widest, slab / 2);  // (the test measures something)
    // a pencil is wide: few pairs cross into the next
    EXPECT_LT(r.crossing_share, 0.05);
  }
}

}  // namespace
}  // namespace gouge
