#pragma once
// Linear spring-dashpot with Coulomb friction (ESyS-Particle's frictional interaction, with a
// normal dashpot for restitution): constant stiffnesses k_n, k_t. As the Hertz law, the normal
// force may pull at the end of unloading (the damping ratio is exact for a contact that ends at
// zero overlap) and friction needs compression.
#include "physics/contact_state.h"

namespace gouge::physics {

struct LinearSpringDashpotParams {
  double normal_stiffness_n_per_m;
  double tangential_stiffness_n_per_m;
  double friction;
  double damping_ratio;  // zeta = gamma / (2 sqrt(m* k)), from the restitution exactly
};

inline ContactForce linear_spring_dashpot_force(const LinearSpringDashpotParams& p,
                                                const ContactState& s, Vec3& spring) {
  const double gamma_n =
      2.0 * p.damping_ratio * std::sqrt(p.normal_stiffness_n_per_m * s.effective_mass_kg);
  const double gamma_t =
      2.0 * p.damping_ratio * std::sqrt(p.tangential_stiffness_n_per_m * s.effective_mass_kg);
  const double vn = dot(s.relative_velocity, s.normal);
  const Vec3 vt = s.relative_velocity - s.normal * vn;
  const double fn = p.normal_stiffness_n_per_m * s.overlap_m - gamma_n * vn;  // > 0: repulsive
  ContactForce f;
  f.normal_n = s.normal * fn;
  f.tangential_n = tangential_spring_force(spring, s.normal, vt, s.dt_s,
                                           p.tangential_stiffness_n_per_m, gamma_t, p.friction,
                                           compressive_part(fn));
  return f;
}

}  // namespace gouge::physics
