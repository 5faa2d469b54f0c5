#include "engine/brick_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace gouge {

int BrickGrid::index_along(int dim, double coordinate) const {
  const int n = count(dim);
  if (n == 1) return 0;
  const auto& f = faces[dim];
  if (!f.empty()) {
    // the brick whose lower face is the last one at or below the coordinate
    const auto above = std::upper_bound(f.begin() + 1, f.end() - 1, coordinate);
    return static_cast<int>(above - f.begin()) - 1;
  }
  const double t = (coordinate - box.lo[dim]) / (box.hi[dim] - box.lo[dim]);
  return std::clamp(static_cast<int>(std::floor(t * n)), 0, n - 1);
}

double BrickGrid::lower(int dim, int index) const {
  if (!faces[dim].empty()) return faces[dim][index];
  return box.lo[dim] + (box.hi[dim] - box.lo[dim]) * index / count(dim);
}

std::vector<double> BrickGrid::faces_along(int dim) const {
  std::vector<double> out(count(dim) + 1);
  for (int k = 0; k <= count(dim); ++k) out[k] = lower(dim, k);
  return out;
}

int BrickGrid::neighbour(int rank, int dim, int step) const {
  int ix = index_of_rank(rank, 0), iy = index_of_rank(rank, 1);
  int& i = dim == 0 ? ix : iy;
  const int n = count(dim);
  i += step;
  if (i < 0 || i >= n) {
    if (!box.periodic[dim]) return -1;
    i = (i + n) % n;
  }
  return rank_of(ix, iy);
}

BrickGrid choose_brick_grid(int ranks, const Box& box, double min_width_m) {
  const Vec3 len = box.length();
  BrickGrid best;
  best.box = box;
  double best_area = std::numeric_limits<double>::max();
  bool found = false;
  for (int nx = 1; nx <= ranks; ++nx) {
    if (ranks % nx) continue;
    const int ny = ranks / nx;
    if ((nx > 1 && len.x / nx < min_width_m) || (ny > 1 && len.y / ny < min_width_m)) continue;
    // faces between bricks (a periodic direction cut n times has n faces, a walled one n - 1)
    const int faces_x = nx == 1 ? 0 : (box.periodic[0] ? nx : nx - 1);
    const int faces_y = ny == 1 ? 0 : (box.periodic[1] ? ny : ny - 1);
    const double area = faces_x * len.y * len.z + faces_y * len.x * len.z;
    if (area < best_area) {
      best_area = area;
      best.nx = nx;
      best.ny = ny;
      found = true;
    }
  }
  if (!found)
    throw Error("the cell is too small for " + std::to_string(ranks) +
                " ranks: a brick must be at least " + std::to_string(min_width_m) +
                " m (the largest particle diameter plus the neighbour skin) wide along each cut direction, and the box is " +
                std::to_string(len.x) + " x " + std::to_string(len.y) +
                " m. Use fewer ranks or a larger cell (cell.length_x_diameters, cell.width_y_diameters)");
  return best;
}

}  // namespace gouge
