#pragma once
// The few operations beyond + - * / that a contact law needs, for one contact (double) or for
// several contacts side by side in SIMD lanes (engine/lanes.h specialises LaneMath for
// its lane type). The laws are written once against this, branch-free, so that a lane computes
// exactly the bits the scalar code computes for the same contact.
#include <cmath>

// The laws are small and called in the pair pass's inner loop, once per block of lanes:
// inlined, the lanes stay in registers.
#define GOUGE_LANE_INLINE [[gnu::always_inline]] inline

namespace gouge::physics {

template <class Real>
struct LaneMath;

template <>
struct LaneMath<double> {
  using Mask = bool;
  static double sqrt(double x) { return std::sqrt(x); }
  static double select(bool take_first, double first, double second) { return take_first ? first : second; }
  static bool any(bool mask) { return mask; }
};

// As std::max (the first argument when they compare equal), for any lane type.
template <class Real>
GOUGE_LANE_INLINE Real lane_max(const Real& a, const Real& b) { return LaneMath<Real>::select(a < b, b, a); }

// Per component, for a 3-vector of any lane type (Vec3 or the lanes' own).
template <class Mask, class Vec>
GOUGE_LANE_INLINE Vec select_vec(const Mask& take_first, const Vec& first, const Vec& second) {
  using Real = decltype(first.x);
  using M = LaneMath<Real>;
  return {M::select(take_first, first.x, second.x), M::select(take_first, first.y, second.y),
          M::select(take_first, first.z, second.z)};
}

}  // namespace gouge::physics
