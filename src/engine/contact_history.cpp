#include "engine/contact_history.h"

#include <algorithm>

namespace gouge {

namespace {

bool key_less(const SpringRecord& a, const SpringRecord& b) {
  return a.id_i != b.id_i ? a.id_i < b.id_i : a.id_j < b.id_j;
}

}  // namespace

void sort_unique(std::vector<SpringRecord>& records) {
  std::sort(records.begin(), records.end(), key_less);
  records.erase(std::unique(records.begin(), records.end(),
                            [](const SpringRecord& a, const SpringRecord& b) {
                              return a.id_i == b.id_i && a.id_j == b.id_j;
                            }),
                records.end());
}

std::vector<SpringRecord> spring_records(const PairList& pairs, const ParticleStore& particles) {
  std::vector<SpringRecord> out;
  out.reserve(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Vec3& s = pairs.spring_m[k];
    if (s.x == 0.0 && s.y == 0.0 && s.z == 0.0) continue;
    out.push_back({particles.id[pairs.i[k]], particles.id[pairs.j[k]], s});
  }
  sort_unique(out);
  return out;
}

void apply_spring_records(PairList& pairs, const ParticleStore& particles,
                          const std::vector<SpringRecord>& sorted) {
  const std::size_t count = pairs.size();
  pairs.spring_m.assign(count, Vec3{});
  if (sorted.empty()) return;
  // The pairs in id order, then one merge with the records.
  std::vector<SpringRecord> keys(count);
  std::vector<std::uint32_t> order(count);
  for (std::size_t k = 0; k < count; ++k) {
    keys[k] = {particles.id[pairs.i[k]], particles.id[pairs.j[k]], {}};
    order[k] = static_cast<std::uint32_t>(k);
  }
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return key_less(keys[a], keys[b]); });
  std::size_t r = 0;
  for (std::uint32_t k : order) {
    while (r < sorted.size() && key_less(sorted[r], keys[k])) ++r;
    if (r == sorted.size()) break;
    if (sorted[r].id_i == keys[k].id_i && sorted[r].id_j == keys[k].id_j)
      pairs.spring_m[k] = sorted[r].spring_m;
  }
}

void carry_springs_by_slot(const PairList& previous, PairList& pairs, std::size_t local_count) {
  pairs.spring_m.assign(pairs.size(), Vec3{});
  if (previous.first_of_i.size() != local_count + 1) return;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::int32_t a = pairs.i[k], b = pairs.j[k];
    for (std::int32_t q = previous.first_of_i[a]; q < previous.first_of_i[a + 1]; ++q) {
      if (previous.j[q] == b) {
        pairs.spring_m[k] = previous.spring_m[q];
        break;
      }
    }
  }
}

}  // namespace gouge
