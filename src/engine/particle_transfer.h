#pragma once
// A particle as it travels between ranks: everything the store and the side walls hold for it.
// Plain data, copied into messages as bytes (all ranks run the same binary).
#include <cstdint>
#include <vector>

#include "engine/contact_forces.h"
#include "model/particle_store.h"

namespace gouge {

struct ParticleRecord {
  std::int64_t id;
  double radius_m, mass_kg, inverse_mass, inverse_inertia;
  Vec3 position_m, velocity_m_per_s, angular_velocity_rad_per_s, force_n, torque_n_m;
  Vec3 wall_spring_lo_m, wall_spring_hi_m, wall_force_lo_n, wall_force_hi_n;
  Vec3 bin_position_m;  // where the neighbour grid places it (a periodic image for a ghost)
  Role role;
};

ParticleRecord record_of(const ParticleStore& particles, const SideWalls& walls, std::size_t slot);
// Appends the particle; `walls` (null for a ghost, which has no wall contacts here) gets its
// wall history when the wall arrays are in use.
void append_record(ParticleStore& particles, SideWalls* walls, const ParticleRecord& r);
// Keeps the first `count` slots of the particle arrays (drops the ghosts).
void truncate_particles(ParticleStore& particles, SideWalls& walls, std::size_t count);
// Re-orders (and drops) local slots: slot k of the result is old slot order[k].
void reorder_particles(ParticleStore& particles, SideWalls& walls,
                       const std::vector<std::size_t>& order);

}  // namespace gouge
