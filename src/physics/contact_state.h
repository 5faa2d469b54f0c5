#pragma once
// What a contact law needs to know about one contact now, and what it returns. Templated on the
// number type so that one law serves a single contact (double, Vec3) and the SIMD lanes of the
// pair kernel (several contacts at once): see physics/lane_math.h.
#include "core/vec3.h"
#include "physics/lane_math.h"

namespace gouge::physics {

template <class Real, class Vec>
struct BasicContactState {
  Vec normal;                  // unit vector from body j to body i
  Real overlap_m;              // > 0 when touching
  Real effective_radius_m;     // R* (R_i for a flat wall)
  Real effective_mass_kg;      // m* (m_i against a wall or a kinematic plate particle)
  Vec relative_velocity;       // velocity of i minus velocity of j at the contact point
  Real dt_s;
  Real radius_sum_m = 0.0;     // r_i + r_j (2 R_i for a flat wall): radius-scaled linear springs
};

template <class Vec>
struct BasicContactForce {
  Vec normal_n;      // force on i along the normal
  Vec tangential_n;  // force on i in the tangent plane
};

using ContactState = BasicContactState<double, Vec3>;
using ContactForce = BasicContactForce<Vec3>;

// The tangential spring of a contact: kept while the contact lasts, rotated into the current
// tangent plane every step with its length kept (a zero spring stays zero).
template <class Vec>
GOUGE_LANE_INLINE void rotate_into_tangent_plane(Vec& spring, const Vec& normal) {
  using Real = decltype(spring.x);
  using M = LaneMath<Real>;
  const Real before2 = norm2(spring);
  spring -= normal * dot(spring, normal);
  const Real after2 = norm2(spring);
  spring *= M::select(after2 > 0.0, M::sqrt(before2 / after2), Real(1.0));
}

// Coulomb: if |F_t| > mu |F_n| cap it there and set the spring to what gives the capped force,
// so that sliding does not store elastic energy beyond the limit.
template <class Real, class Vec>
GOUGE_LANE_INLINE Vec coulomb_limited(Vec trial_force, const Real& limit_n, Vec& spring,
                    const Real& tangential_stiffness, const Vec& damping_force) {
  using M = LaneMath<Real>;
  const Real f2 = norm2(trial_force);
  const auto sliding = f2 > limit_n * limit_n;  // (so f2 > 0: the limit is >= 0)
  if (!M::any(sliding)) return trial_force;     // (most contacts stick: skip the divisions)
  trial_force *= M::select(sliding, limit_n / M::sqrt(f2), Real(1.0));
  // trial = -k xi - damping  =>  xi = -(F + damping) / k
  spring = select_vec(sliding, (trial_force + damping_force) * (-1.0 / tangential_stiffness), spring);
  return trial_force;
}

// The normal force friction may use: none under tension. The dashpot pulls at the end of a
// fast unloading; a Coulomb limit of mu |F_n| would then let the contact resist sliding.
template <class Real>
GOUGE_LANE_INLINE Real compressive_part(const Real& normal_force_n) { return lane_max(normal_force_n, Real(0.0)); }

// The tangential part shared by the laws: rotate the spring into the tangent plane, add this
// step's slip, damp, and cap at mu times the (compressive) normal force. Frictionless contacts
// keep no spring.
template <class Real, class Vec>
GOUGE_LANE_INLINE Vec tangential_spring_force(Vec& spring, const Vec& normal, const Vec& vt, const Real& dt,
                            const Real& stiffness, const Real& damping_coefficient, double friction,
                            const Real& normal_force_n) {
  if (friction <= 0.0) {
    spring = Vec{};
    return Vec{};
  }
  rotate_into_tangent_plane(spring, normal);
  spring += vt * dt;
  const Vec damping = vt * damping_coefficient;
  const Vec trial = spring * (-stiffness) - damping;
  return coulomb_limited(trial, Real(friction * normal_force_n), spring, stiffness, damping);
}

}  // namespace gouge::physics
