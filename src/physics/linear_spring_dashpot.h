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
  // > 0: each pair's own springs, k_n = stiffness_modulus_pa (r_i + r_j) / 4 and k_t =
  // tangential_to_normal k_n, as ESyS-Particle's frictional interaction with radius scaling
  // (normalK = the modulus); the two constants above are then unused.
  double stiffness_modulus_pa = 0.0;
  double tangential_to_normal = 0.0;
};

// Real, Vec: double and Vec3 for one contact, or SIMD lanes (physics/lane_math.h).
template <class Real, class Vec>
GOUGE_LANE_INLINE BasicContactForce<Vec> linear_spring_dashpot_force(const LinearSpringDashpotParams& p,
                                                   const BasicContactState<Real, Vec>& s, Vec& spring) {
  using M = LaneMath<Real>;
  Real kn = p.normal_stiffness_n_per_m, kt = p.tangential_stiffness_n_per_m;
  if (p.stiffness_modulus_pa > 0.0) {
    kn = 0.25 * p.stiffness_modulus_pa * s.radius_sum_m;
    kt = p.tangential_to_normal * kn;
  }
  const Real gamma_n = 2.0 * p.damping_ratio * M::sqrt(kn * s.effective_mass_kg);
  const Real gamma_t = 2.0 * p.damping_ratio * M::sqrt(kt * s.effective_mass_kg);
  const Real vn = dot(s.relative_velocity, s.normal);
  const Vec vt = s.relative_velocity - s.normal * vn;
  const Real fn = kn * s.overlap_m - gamma_n * vn;  // > 0: repulsive
  BasicContactForce<Vec> f;
  f.normal_n = s.normal * fn;
  f.tangential_n = tangential_spring_force(spring, s.normal, vt, s.dt_s, kt, gamma_t, p.friction,
                                           compressive_part(fn));
  return f;
}

}  // namespace gouge::physics
