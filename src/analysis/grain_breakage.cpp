#include "analysis/grain_breakage.h"

#include <algorithm>
#include <numbers>
#include <vector>

#include "analysis/particle_index.h"

namespace gouge::analysis {

GrainBreakage grain_breakage(const FragmentSet& set, double abrasion_ratio, const Snapshot* snapshot,
                             const BreakGrains* breaks) {
  // (grain, volume) of every fragment with a parent, grouped by grain.
  std::vector<std::pair<std::int64_t, double>> daughters;
  for (const Fragment& f : set.fragments)
    if (f.grain >= 0) daughters.emplace_back(f.grain, f.volume_m3);
  std::sort(daughters.begin(), daughters.end());
  GrainBreakage out;
  enum Kind : std::uint8_t { whole, split, abraded };
  std::vector<std::pair<std::int64_t, Kind>> kind;  // by grain, sorted
  for (std::size_t a = 0; a < daughters.size();) {
    std::size_t b = a;
    double total = 0, largest = 0;
    for (; b < daughters.size() && daughters[b].first == daughters[a].first; ++b) {
      total += daughters[b].second;
      largest = std::max(largest, daughters[b].second);
    }
    ++out.grains;
    Kind k = whole;
    if (b - a > 1) {
      ++out.broken_grains;
      k = largest > abrasion_ratio * total ? abraded : split;
      ++(k == abraded ? out.abrasion : out.splitting);
    }
    kind.emplace_back(daughters[a].first, k);
    a = b;
  }
  if (out.broken_grains > 0) out.splitting_share = double(out.splitting) / double(out.broken_grains);
  if (!snapshot || !breaks || out.broken_grains == 0) return out;
  const ParticleIndex index(snapshot->particles.id, snapshot->step);
  const auto radius = [&](std::int64_t id) {
    const std::int64_t k = index.find(id);
    return k < 0 ? 0.0 : snapshot->particles.radius_m[std::size_t(k)];
  };
  double area[3] = {0, 0, 0};
  for (const BreakGrains::Break& b : breaks->breaks()) {
    if (b.step > snapshot->step) break;  // in step order
    const auto it = std::lower_bound(kind.begin(), kind.end(), std::pair{b.grain, whole});
    if (it == kind.end() || it->first != b.grain || it->second == whole) continue;
    const double rbar = 0.5 * (radius(b.id_i) + radius(b.id_j));
    area[it->second] += std::numbers::pi / 4 * rbar * rbar;
  }
  if (area[split] + area[abraded] > 0)
    out.splitting_area_share = area[split] / (area[split] + area[abraded]);
  return out;
}

}  // namespace gouge::analysis
