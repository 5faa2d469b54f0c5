#pragma once
// The particles of a simulation, structure of arrays. Index = local slot; id = global id that
// never changes. Contact history is keyed by local slot (the pair list's (i, j), remapped when
// the spatial sort re-orders the slots); snapshots and checkpoints carry the global id, which a
// later MPI decomposition would need to match ghosts.
#include <concepts>
#include <cstdint>
#include <vector>

#include "core/snapshot.h"
#include "core/vec3.h"
#include "physics/quaternion.h"

namespace gouge {

struct ParticleStore {
  std::vector<std::int64_t> id;
  std::vector<Role> role;
  std::vector<double> radius_m;
  std::vector<double> mass_kg;
  std::vector<double> inverse_mass;     // 0 for plate particles: they move with their plate
  std::vector<double> inverse_inertia;  // 1 / (2/5 m r^2), 0 for plate particles
  std::vector<Vec3> position_m;
  std::vector<Vec3> velocity_m_per_s;
  std::vector<Vec3> angular_velocity_rad_per_s;
  std::vector<Vec3> force_n;
  std::vector<Vec3> torque_n_m;
  // body frame to space frame; integrated only in runs with bonds (their law reads it)
  std::vector<physics::Quaternion> orientation;
  std::vector<std::int64_t> grain;  // the breakable grain the particle belongs to; -1: none

  std::size_t size() const { return id.size(); }
  void add(std::int64_t particle_id, Role particle_role, double radius, double density,
           const Vec3& position, std::int64_t grain_id = -1);
};

// Every per-particle array of the store, with the name the checkpoint gives it, in one list:
// the checkpoint, migration between ranks, the gather to rank 0 and every re-ordering of the
// slots go through it, so a new field is one line here. `visit(name, array...)` is called in
// this order (the order of the checkpoint's datasets) with that array of each store given
// (several: to walk two stores side by side).
template <class Visit, class... Stores>
  requires(std::derived_from<std::remove_const_t<Stores>, ParticleStore> && ...)
void for_each_field(Visit&& visit, Stores&... stores) {
  visit("id", stores.id...);
  visit("role", stores.role...);
  visit("radius", stores.radius_m...);
  visit("mass", stores.mass_kg...);
  visit("inverse_mass", stores.inverse_mass...);
  visit("inverse_inertia", stores.inverse_inertia...);
  visit("position", stores.position_m...);
  visit("velocity", stores.velocity_m_per_s...);
  visit("angular_velocity", stores.angular_velocity_rad_per_s...);
  visit("force", stores.force_n...);
  visit("torque", stores.torque_n_m...);
  visit("orientation", stores.orientation...);
  visit("grain", stores.grain...);
}

}  // namespace gouge
