#pragma once
// Hertz normal force with Mindlin tangential stiffness, Coulomb friction and viscous damping
// from the coefficient of restitution, as LIGGGHTS `model hertz tangential history`. The
// normal force is not clamped at zero (the dashpot pulls at the end of unloading, as LIGGGHTS
// without limitForce), so the rebound is e; friction needs compression: |F_t| <= mu max(F_n, 0).
#include <cmath>

#include "physics/contact_state.h"

namespace gouge::physics {

struct HertzMindlinParams {
  double effective_youngs_pa;  // Y*
  double effective_shear_pa;   // G*
  double friction;             // mu
  // gamma = damping_factor * sqrt(S m*), with damping_factor = -2 sqrt(5/6) beta >= 0
  double damping_factor;
};

// Real, Vec: double and Vec3 for one contact, or SIMD lanes (physics/lane_math.h).
template <class Real, class Vec>
GOUGE_LANE_INLINE BasicContactForce<Vec> hertz_mindlin_force(const HertzMindlinParams& p,
                                           const BasicContactState<Real, Vec>& s, Vec& spring) {
  using M = LaneMath<Real>;
  const Real contact_radius = M::sqrt(s.effective_radius_m * s.overlap_m);  // sqrt(R* delta)
  const Real kn = 4.0 / 3.0 * p.effective_youngs_pa * contact_radius;
  const Real kt = 8.0 * p.effective_shear_pa * contact_radius;
  // gamma = factor sqrt(S m*) with S = 2 Y* a (normal), 8 G* a (tangential): one square root
  const Real root_am = M::sqrt(contact_radius * s.effective_mass_kg);
  const Real gamma_n = p.damping_factor * std::sqrt(2.0 * p.effective_youngs_pa) * root_am;
  const Real gamma_t = p.damping_factor * std::sqrt(8.0 * p.effective_shear_pa) * root_am;

  const Real vn = dot(s.relative_velocity, s.normal);
  const Vec vt = s.relative_velocity - s.normal * vn;
  const Real fn = kn * s.overlap_m - gamma_n * vn;  // > 0 pushes i away from j
  BasicContactForce<Vec> f;
  f.normal_n = s.normal * fn;
  f.tangential_n = tangential_spring_force(spring, s.normal, vt, s.dt_s, kt, gamma_t, p.friction,
                                           compressive_part(fn));
  return f;
}

}  // namespace gouge::physics
