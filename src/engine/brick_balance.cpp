#include "engine/brick_balance.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace gouge {

std::vector<double> balanced_faces(const std::vector<double>& faces, const std::vector<double>& busy_s,
                                   double min_width_m, double max_move_m) {
  const std::size_t n = busy_s.size();
  if (faces.size() != n + 1) throw Error("internal: balanced_faces needs one more face than slabs");
  if (n < 2) return faces;
  const double length = faces[n] - faces[0];
  std::vector<double> speed(n);  // metres of slab per busy second
  double total_speed = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double width = faces[k + 1] - faces[k];
    if (!(busy_s[k] > 0.0) || !(width > 0.0)) return faces;
    speed[k] = width / busy_s[k];
    total_speed += speed[k];
  }
  std::vector<double> out = faces;
  double target = faces[0];
  for (std::size_t k = 0; k + 1 < n; ++k) {
    target += length * speed[k] / total_speed;  // where face k + 1 would equalise the times
    const double half_way = 0.5 * (faces[k + 1] + target);
    out[k + 1] = std::clamp(half_way, faces[k + 1] - max_move_m, faces[k + 1] + max_move_m);
  }
  // every slab at least the minimum wide: from the low end up, then from the high end down
  for (std::size_t k = 1; k < n; ++k) out[k] = std::max(out[k], out[k - 1] + min_width_m);
  for (std::size_t k = n - 1; k >= 1; --k) out[k] = std::min(out[k], out[k + 1] - min_width_m);
  return out;
}

}  // namespace gouge
