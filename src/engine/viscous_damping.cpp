#include "engine/viscous_damping.h"

namespace gouge {

double ViscousDamping::add_to(const ForcePass& pass, const std::int32_t* list, std::size_t count) {
  ParticleStore& ps = pass.particles;
  for (std::size_t q = 0; q < count; ++q) {
    const auto p = static_cast<std::size_t>(list[q]);
    if (ps.inverse_mass[p] == 0.0) continue;  // plate particles move with their plate
    ps.force_n[p] -= ps.velocity_m_per_s[p] * (m_linear_per_s * ps.mass_kg[p]);
    ps.torque_n_m[p] -= ps.angular_velocity_rad_per_s[p] * (m_rotational_per_s / ps.inverse_inertia[p]);
  }
  return 0.0;
}

}  // namespace gouge
