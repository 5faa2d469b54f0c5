#include "analysis/grain_breakage.h"

#include <algorithm>
#include <vector>

namespace gouge::analysis {

GrainBreakage grain_breakage(const FragmentSet& set, double abrasion_ratio) {
  // (grain, volume) of every fragment with a parent, grouped by grain.
  std::vector<std::pair<std::int64_t, double>> daughters;
  for (const Fragment& f : set.fragments)
    if (f.grain >= 0) daughters.emplace_back(f.grain, f.volume_m3);
  std::sort(daughters.begin(), daughters.end());
  GrainBreakage out;
  for (std::size_t a = 0; a < daughters.size();) {
    std::size_t b = a;
    double total = 0, largest = 0;
    for (; b < daughters.size() && daughters[b].first == daughters[a].first; ++b) {
      total += daughters[b].second;
      largest = std::max(largest, daughters[b].second);
    }
    ++out.grains;
    if (b - a > 1) {
      ++out.broken_grains;
      if (largest > abrasion_ratio * total) ++out.abrasion;
      else ++out.splitting;
    }
    a = b;
  }
  if (out.broken_grains > 0) out.splitting_share = double(out.splitting) / double(out.broken_grains);
  return out;
}

}  // namespace gouge::analysis
