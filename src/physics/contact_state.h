#pragma once
// What a contact law needs to know about one contact now, and what it returns.
#include <algorithm>
#include <cmath>

#include "core/vec3.h"

namespace gouge::physics {

struct ContactState {
  Vec3 normal;                 // unit vector from body j to body i
  double overlap_m;            // > 0 when touching
  double effective_radius_m;   // R* (R_i for a flat wall)
  double effective_mass_kg;    // m* (m_i against a wall or a kinematic plate particle)
  Vec3 relative_velocity;      // velocity of i minus velocity of j at the contact point
  double dt_s;
  double radius_sum_m = 0.0;   // r_i + r_j (2 R_i for a flat wall): radius-scaled linear springs
};

struct ContactForce {
  Vec3 normal_n;      // force on i along the normal
  Vec3 tangential_n;  // force on i in the tangent plane
};

// The tangential spring of a contact: kept while the contact lasts, rotated into the current
// tangent plane every step and cut back so that the Coulomb limit holds.
inline void rotate_into_tangent_plane(Vec3& spring, const Vec3& normal) {
  const double before2 = norm2(spring);
  if (before2 == 0.0) return;
  spring -= normal * dot(spring, normal);
  const double after2 = norm2(spring);
  if (after2 > 0.0) spring *= std::sqrt(before2 / after2);
}

// Coulomb: if |F_t| > mu |F_n| cap it there and set the spring to what gives the capped force,
// so that sliding does not store elastic energy beyond the limit.
inline Vec3 coulomb_limited(Vec3 trial_force, double limit_n, Vec3& spring,
                            double tangential_stiffness, const Vec3& damping_force) {
  const double f2 = norm2(trial_force);
  if (f2 > limit_n * limit_n) {
    if (f2 > 0.0) trial_force *= limit_n / std::sqrt(f2);
    // trial = -k xi - damping  =>  xi = -(F + damping) / k
    spring = (trial_force + damping_force) * (-1.0 / tangential_stiffness);
  }
  return trial_force;
}

// The normal force friction may use: none under tension. The dashpot pulls at the end of a
// fast unloading; a Coulomb limit of mu |F_n| would then let the contact resist sliding.
inline double compressive_part(double normal_force_n) { return std::max(normal_force_n, 0.0); }

// The tangential part shared by the laws: rotate the spring into the tangent plane, add this
// step's slip, damp, and cap at mu times the (compressive) normal force. Frictionless contacts
// keep no spring.
inline Vec3 tangential_spring_force(Vec3& spring, const Vec3& normal, const Vec3& vt, double dt,
                                    double stiffness, double damping_coefficient, double friction,
                                    double normal_force_n) {
  rotate_into_tangent_plane(spring, normal);
  spring += vt * dt;
  if (friction <= 0.0) {
    spring = Vec3{};
    return {};
  }
  const Vec3 damping = vt * damping_coefficient;
  const Vec3 trial = spring * (-stiffness) - damping;
  return coulomb_limited(trial, friction * normal_force_n, spring, stiffness, damping);
}

}  // namespace gouge::physics
