#pragma once
// The Verlet list: every pair within r_i + r_j + skin, i the particle with the smaller global
// id, with its contact history (kept by contact_history across builds). Per-pair results of the
// force pass sit beside it so that each particle sums them in the order of its partners' ids
// (same bits for any thread count and any rank count).
#include <concepts>
#include <cstdint>
#include <vector>

#include "core/vec3.h"

namespace gouge {

struct PairList {
  std::vector<std::int32_t> i, j;
  std::vector<double> effective_radius_m, effective_mass_kg;
  std::vector<Vec3> spring_m;         // tangential history (displacement, in the tangent plane)
  // results of the last force pass
  std::vector<Vec3> force_on_i_n;     // total contact force on i from j (j gets the opposite)
  std::vector<Vec3> torque_on_i_n_m, torque_on_j_n_m;
  // The pairs with a local first member come first, by (i, id of j): local particle p's pairs
  // as i are [first_of_i[p], first_of_i[p+1]); its pairs as j are pairs_of_j[first_of_j[p] ..
  // first_of_j[p+1]), by id of i. Partners as j have the smaller ids, so "as j, then as i" is
  // the order of the partners' ids.
  std::vector<std::int32_t> first_of_i, first_of_j, pairs_of_j;
  // A number no other list has had (set by index_pairs): what was derived from the list's
  // particle slots knows whether it is still this list's.
  std::uint64_t generation = 0;
  // Derived by the force pass for the list of sum_needs_generation: for each local particle,
  // the first and last block of particles whose pairs its sum reads (contact_forces).
  std::vector<std::int32_t> sum_needs_first_block, sum_needs_last_block;
  std::uint64_t sum_needs_generation = 0;

  std::size_t size() const { return i.size(); }
};

// The per-pair arrays that outlive a force pass, with the checkpoint's names, in one list (the
// checkpoint, the gather to rank 0, the re-ordering of the list and a restore go through it;
// i and j, slots, travel as global ids beside them). The spring is the contact's history; the
// others are the last pass's results, which the checkpoint keeps for the snapshot and the
// first half kick of a resumed run. The effective radius and mass are derived (index_pairs).
template <class Visit, class... Lists>
  requires(std::derived_from<std::remove_const_t<Lists>, PairList> && ...)
void for_each_field(Visit&& visit, Lists&... lists) {
  visit("spring", lists.spring_m...);
  visit("force_on_i", lists.force_on_i_n...);
  visit("torque_on_i", lists.torque_on_i_n_m...);
  visit("torque_on_j", lists.torque_on_j_n_m...);
}

}  // namespace gouge
