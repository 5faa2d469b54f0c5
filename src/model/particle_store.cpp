#include "model/particle_store.h"

#include "physics/material.h"

namespace gouge {

void ParticleStore::add(std::int64_t particle_id, Role particle_role, double radius,
                        double density, const Vec3& position, std::int64_t grain_id) {
  const double mass = physics::sphere_mass_kg(radius, density);
  const bool free = particle_role == Role::gouge;
  id.push_back(particle_id);
  role.push_back(particle_role);
  radius_m.push_back(radius);
  mass_kg.push_back(mass);
  inverse_mass.push_back(free ? 1.0 / mass : 0.0);
  inverse_inertia.push_back(free ? 1.0 / (0.4 * mass * radius * radius) : 0.0);
  position_m.push_back(position);
  velocity_m_per_s.push_back({});
  angular_velocity_rad_per_s.push_back({});
  force_n.push_back({});
  torque_n_m.push_back({});
  orientation.push_back({});
  grain.push_back(grain_id);
}

}  // namespace gouge
