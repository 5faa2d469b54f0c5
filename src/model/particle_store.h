#pragma once
// The particles of a simulation, structure of arrays. Index = local slot; id = global id that
// never changes. Contact history is keyed by local slot (the pair list's (i, j), remapped when
// the spatial sort re-orders the slots); snapshots and checkpoints carry the global id, which a
// later MPI decomposition would need to match ghosts.
#include <cstdint>
#include <vector>

#include "core/snapshot.h"
#include "core/vec3.h"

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

  std::size_t size() const { return id.size(); }
  void add(std::int64_t particle_id, Role particle_role, double radius, double density,
           const Vec3& position);
};

}  // namespace gouge
