#include "model/bond_list.h"

#include <algorithm>

#include "physics/brittle_beam_bond.h"

namespace gouge {

BondList make_bonds(const ParticleStore& ps, const std::vector<std::pair<std::int32_t, std::int32_t>>& slot_pairs,
                    const Box& box) {
  std::vector<std::pair<std::int32_t, std::int32_t>> ordered;
  ordered.reserve(slot_pairs.size());
  for (auto [a, b] : slot_pairs) ordered.push_back(ps.id[a] < ps.id[b] ? std::pair{a, b} : std::pair{b, a});
  std::sort(ordered.begin(), ordered.end(), [&](const auto& x, const auto& y) {
    return std::pair{ps.id[x.first], ps.id[x.second]} < std::pair{ps.id[y.first], ps.id[y.second]};
  });
  BondList list;
  for (auto [a, b] : ordered) {
    const physics::BondReference ref =
        physics::make_bond_reference(minimum_image(box, ps.position_m[a], ps.position_m[b]), ps.orientation[a], ps.orientation[b]);
    list.id_i.push_back(ps.id[a]);
    list.id_j.push_back(ps.id[b]);
    list.grain.push_back(ps.grain[a]);
    list.rest_length_m.push_back(ref.rest_length_m);
    list.direction.push_back(ref.direction);
    list.orientation_i.push_back(ref.orientation_i);
    list.orientation_j.push_back(ref.orientation_j);
  }
  return list;
}

}  // namespace gouge
