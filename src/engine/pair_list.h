#pragma once
// The Verlet list: every pair within r_i + r_j + skin, i the particle with the smaller global
// id, with its contact history (kept by contact_history across builds). Per-pair results of the
// force pass sit beside it so that each particle sums them in the order of its partners' ids
// (same bits for any thread count and any rank count).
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
  // local particle p's pairs: refs[first_ref[p] .. first_ref[p+1]), by partner id; a ref is
  // 2 k for pair k with p as i, 2 k + 1 with p as j
  std::vector<std::int32_t> first_ref, refs;

  std::size_t size() const { return i.size(); }
  static std::int32_t ref_as_i(std::size_t k) { return static_cast<std::int32_t>(2 * k); }
  static std::int32_t ref_as_j(std::size_t k) { return static_cast<std::int32_t>(2 * k + 1); }
  static std::int32_t pair_of(std::int32_t ref) { return ref >> 1; }
  static bool is_j(std::int32_t ref) { return ref & 1; }
};

}  // namespace gouge
