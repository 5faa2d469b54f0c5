#pragma once
// Unit quaternions for particle orientations: q = (w, x, y, z) maps a body-frame vector to the
// space frame, v_space = q v_body q*. Templated on the number type as the contact laws are
// (double, or SIMD lanes through physics/lane_math.h), with a 3-vector type Vec that has
// members x, y, z and brace construction {x, y, z} (Vec3, or the lanes' own).
//
// The operations are written so that negation passes through them exactly: conj(a b) is
// computed with the same bits as conj(b) conj(a), rotate(-q, v) == rotate(q, v) and
// rotate(q, -v) == -rotate(q, v). The bond laws rely on this for their swap symmetry.
#include <cmath>

#include "physics/lane_math.h"

namespace gouge::physics {

template <class Real>
struct BasicQuaternion {
  Real w = Real(1.0), x = Real(0.0), y = Real(0.0), z = Real(0.0);
};

using Quaternion = BasicQuaternion<double>;

template <class Real>
GOUGE_LANE_INLINE BasicQuaternion<Real> conj(const BasicQuaternion<Real>& q) {
  return {q.w, -q.x, -q.y, -q.z};
}

template <class Real>
GOUGE_LANE_INLINE BasicQuaternion<Real> operator-(const BasicQuaternion<Real>& q) {
  return {-q.w, -q.x, -q.y, -q.z};
}

// The Hamilton product a b (rotate by b, then by a):
//   w = a.w b.w - a.v . b.v,  v = (a.w b.v + b.w a.v) + a.v x b.v
template <class Real>
GOUGE_LANE_INLINE BasicQuaternion<Real> operator*(const BasicQuaternion<Real>& a, const BasicQuaternion<Real>& b) {
  return {a.w * b.w - (a.x * b.x + a.y * b.y + a.z * b.z),
          (a.w * b.x + b.w * a.x) + (a.y * b.z - a.z * b.y),
          (a.w * b.y + b.w * a.y) + (a.z * b.x - a.x * b.z),
          (a.w * b.z + b.w * a.z) + (a.x * b.y - a.y * b.x)};
}

template <class Real>
GOUGE_LANE_INLINE Real squared_norm(const BasicQuaternion<Real>& q) {
  return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
}

template <class Real>
GOUGE_LANE_INLINE BasicQuaternion<Real> normalised(const BasicQuaternion<Real>& q) {
  const Real s = Real(1.0) / LaneMath<Real>::sqrt(squared_norm(q));
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}

// q v q* for a unit q: v + 2 w (u x v) + 2 u x (u x v), u the vector part.
template <class Real, class Vec>
GOUGE_LANE_INLINE Vec rotate(const BasicQuaternion<Real>& q, const Vec& v) {
  const Real cx = q.y * v.z - q.z * v.y, cy = q.z * v.x - q.x * v.z, cz = q.x * v.y - q.y * v.x;  // u x v
  const Real dx = q.y * cz - q.z * cy, dy = q.z * cx - q.x * cz, dz = q.x * cy - q.y * cx;        // u x (u x v)
  return {v.x + 2.0 * (q.w * cx + dx), v.y + 2.0 * (q.w * cy + dy), v.z + 2.0 * (q.w * cz + dz)};
}

// q* v q: a space-frame vector in the body frame of q.
template <class Real, class Vec>
GOUGE_LANE_INLINE Vec rotate_inverse(const BasicQuaternion<Real>& q, const Vec& v) {
  return rotate(conj(q), v);
}

// The rotation by `angle` (radians) about the unit vector `axis`.
template <class Vec>
inline Quaternion from_axis_angle(const Vec& axis, double angle) {
  const double s = std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), axis.x * s, axis.y * s, axis.z * s};
}

// The orientation after turning at the space-frame angular velocity omega for dt, exactly
// for a constant omega: exp(omega dt / 2) q, renormalised against the drift of rounding.
// (sin and cos found by argument-dependent lookup, so that SIMD types with their own serve.)
template <class Real, class Vec>
inline BasicQuaternion<Real> integrate_orientation(const BasicQuaternion<Real>& q, const Vec& omega,
                                                   const Real& dt) {
  using M = LaneMath<Real>;
  using std::cos;
  using std::sin;
  const Real rate = M::sqrt(omega.x * omega.x + omega.y * omega.y + omega.z * omega.z);
  const Real half = 0.5 * rate * dt;
  // sin(half) / rate, with its limit dt/2 at rest
  const Real s = M::select(rate > 0.0, sin(half) / M::select(rate > 0.0, rate, Real(1.0)), 0.5 * dt);
  const BasicQuaternion<Real> turn{cos(half), omega.x * s, omega.y * s, omega.z * s};
  return normalised(turn * q);
}

}  // namespace gouge::physics
