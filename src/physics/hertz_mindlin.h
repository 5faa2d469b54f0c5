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

inline ContactForce hertz_mindlin_force(const HertzMindlinParams& p, const ContactState& s,
                                        Vec3& spring) {
  const double contact_radius = std::sqrt(s.effective_radius_m * s.overlap_m);  // sqrt(R* delta)
  const double kn = 4.0 / 3.0 * p.effective_youngs_pa * contact_radius;
  const double sn = 2.0 * p.effective_youngs_pa * contact_radius;
  const double kt = 8.0 * p.effective_shear_pa * contact_radius;
  const double gamma_n = p.damping_factor * std::sqrt(sn * s.effective_mass_kg);
  const double gamma_t = p.damping_factor * std::sqrt(kt * s.effective_mass_kg);

  const double vn = dot(s.relative_velocity, s.normal);
  const Vec3 vt = s.relative_velocity - s.normal * vn;
  const double fn = kn * s.overlap_m - gamma_n * vn;  // > 0 pushes i away from j
  ContactForce f;
  f.normal_n = s.normal * fn;
  f.tangential_n = tangential_spring_force(spring, s.normal, vt, s.dt_s, kt, gamma_t, p.friction,
                                           compressive_part(fn));
  return f;
}

}  // namespace gouge::physics
