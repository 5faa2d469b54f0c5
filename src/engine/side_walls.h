#pragma once
// The frictionless (or frictional) planar walls at y = lo and y = hi of a box that is not
// periodic in y: an added interaction of the force pass (engine/interaction.h). A grain's wall
// contacts come after its pair contacts, lower wall first, on every rank.
#include <concepts>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/vec3.h"
#include "engine/contact_law.h"
#include "engine/interaction.h"

namespace gouge {

// Per particle: the tangential history and the last force from each side wall (what travels
// with a particle and what a checkpoint keeps of the walls).
struct WallHistory {
  std::vector<Vec3> spring_lo_m, spring_hi_m, force_lo_n, force_hi_n;
};

// WallHistory's arrays with the checkpoint's names (as for_each_field of the particle store).
template <class Visit, class... Histories>
  requires(std::derived_from<std::remove_const_t<Histories>, WallHistory> && ...)
void for_each_field(Visit&& visit, Histories&... walls) {
  visit("spring_lo", walls.spring_lo_m...);
  visit("spring_hi", walls.spring_hi_m...);
  visit("force_lo", walls.force_lo_n...);
  visit("force_hi", walls.force_hi_n...);
}

struct SideWalls : WallHistory, Interaction {
  bool present = false;   // frictionless (or frictional) planes at y = lo and y = hi
  double y_lo_m = 0.0, y_hi_m = 0.0;
  ContactLaw law;         // wall contacts: R* = r_i, m* = m_i, Y* and G* of a rigid wall
  // Per particle, whether the grain may touch a wall before the next neighbour-list build:
  // within the skin of one when the list was built (it moves less than half of it before the
  // next), or still holding a wall spring. Marked again for every new list (its generation).
  double skin_m = 0.0;
  std::vector<std::uint8_t> is_candidate;
  std::uint64_t candidates_generation = 0;

  // (Interaction) Sizes the history for the local particles and lists the candidates of a new list.
  void prepare(const ParticleStore& particles, std::size_t local_count, std::uint64_t list_generation) override;
  // (Interaction) Both walls' contacts of the listed candidates; the larger overlap / radius.
  double add_to(const ForcePass& pass, const std::int32_t* particles, std::size_t count) override;
};

}  // namespace gouge
