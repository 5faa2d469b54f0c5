#pragma once
// The intact bonds of breakable grains (bonded-particle aggregates), structure of arrays. Each
// joins two particles by their global ids, the smaller first, with what the bond law keeps from
// the bond's creation (physics/brittle_beam_bond.h: rest length, direction, the two
// orientations). A broken bond leaves the list (and becomes a break record). Slots are not
// stored: the engine finds the two particles by id after every change of slots.
#include <concepts>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/snapshot.h"
#include "core/vec3.h"
#include "model/particle_store.h"
#include "physics/quaternion.h"

namespace gouge {

struct BondList {
  std::vector<std::int64_t> id_i, id_j;  // id_i < id_j
  std::vector<std::int64_t> grain;       // the grain both particles belong to (-1: none)
  std::vector<double> rest_length_m;     // the centre distance at creation
  std::vector<Vec3> direction;           // the unit vector i -> j at creation
  std::vector<physics::Quaternion> orientation_i, orientation_j;  // at creation

  std::size_t size() const { return id_i.size(); }
};

// BondList's arrays with the checkpoint's names (as for_each_field of the particle store).
template <class Visit, class... Lists>
  requires(std::derived_from<std::remove_const_t<Lists>, BondList> && ...)
void for_each_field(Visit&& visit, Lists&... lists) {
  visit("id_i", lists.id_i...);
  visit("id_j", lists.id_j...);
  visit("grain", lists.grain...);
  visit("rest_length", lists.rest_length_m...);
  visit("direction", lists.direction...);
  visit("orientation_i", lists.orientation_i...);
  visit("orientation_j", lists.orientation_j...);
}

// A bond for each pair of slots, made at the particles' positions (minimum image in `box`) and
// orientations now: the smaller id first, sorted by ids, the grain of the first particle.
BondList make_bonds(const ParticleStore& particles, const std::vector<std::pair<std::int32_t, std::int32_t>>& slot_pairs,
                    const Box& box);

}  // namespace gouge
