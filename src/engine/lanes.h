#pragma once
// The lane types of the lane kernels (engine/lane_kernels_body.h): Real is double (the scalar
// reference) or a SIMD type of doubles; Lanes<Real> loads the data of several pairs into lanes
// and stores them back. Everything here has internal linkage or depends on the lane type:
// each kernel translation unit is compiled for another instruction set, and none may hand its
// code to the others through the linker.
#include <array>
#include <cstddef>
#include <cstdint>
#include <experimental/simd>
#if defined(__AVX2__)
#include <immintrin.h>
#endif
#include <type_traits>

#include "core/vec3.h"
#include "engine/lane_kernels.h"
#include "physics/lane_math.h"

namespace gouge::physics {

// The operations of physics/lane_math.h on SIMD lanes.
template <class Abi>
struct LaneMath<std::experimental::simd<double, Abi>> {
  using Real = std::experimental::simd<double, Abi>;
  using Mask = typename Real::mask_type;
  static Real sqrt(const Real& x) { return std::experimental::sqrt(x); }
  static Real select(const Mask& take_first, const Real& first, const Real& second) {
    Real r = second;
    std::experimental::where(take_first, r) = first;
    return r;
  }
  static bool any(const Mask& mask) { return std::experimental::any_of(mask); }
};

}  // namespace gouge::physics

namespace gouge {
namespace {

// A 3-vector of lanes, with the same operations (in the same order) as Vec3.
template <class Real>
struct LaneVec3 {
  Real x = Real(0.0), y = Real(0.0), z = Real(0.0);
  LaneVec3& operator+=(const LaneVec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  LaneVec3& operator-=(const LaneVec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  LaneVec3& operator*=(const Real& s) { x *= s; y *= s; z *= s; return *this; }
};
template <class Real>
LaneVec3<Real> operator+(LaneVec3<Real> a, const LaneVec3<Real>& b) { return a += b; }
template <class Real>
LaneVec3<Real> operator-(LaneVec3<Real> a, const LaneVec3<Real>& b) { return a -= b; }
template <class Real>
LaneVec3<Real> operator*(LaneVec3<Real> a, const std::type_identity_t<Real>& s) { return a *= s; }
template <class Real>
Real dot(const LaneVec3<Real>& a, const LaneVec3<Real>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class Real>
LaneVec3<Real> cross(const LaneVec3<Real>& a, const LaneVec3<Real>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class Real>
Real norm2(const LaneVec3<Real>& a) { return dot(a, a); }

template <class Real>
struct Lanes;

template <class Vec, class Real>
struct ParticleLanes {
  Vec position;
  Real radius;
  Vec velocity, angular_velocity;
  Real inverse_radius;
};

// One pair at a time, with Vec3 itself.
template <>
struct Lanes<double> {
  static constexpr std::size_t count = 1;
  using Vec = Vec3;
  using Index = std::array<std::int32_t, 1>;
  static ParticleLanes<Vec, double> load_particles(const double* packed, const Index& at) {
    const double* p = packed + kPackedDoubles * static_cast<std::size_t>(at[0]);
    return {{p[0], p[1], p[2]}, p[3], {p[4], p[5], p[6]}, {p[8], p[9], p[10]}, p[7]};
  }
  // pair data: `run` is the pairs first .. first + count (at: the same, clamped to the list)
  static double load_run(const double* base, std::size_t first, const Index&) { return base[first]; }
  static Vec load3_run(const double* base, std::size_t first, const Index&) {
    const double* p = base + 3 * first;
    return {p[0], p[1], p[2]};
  }
  static void store3(double* base, std::size_t first, std::size_t, const Vec& v) {
    double* p = base + 3 * first;
    p[0] = v.x; p[1] = v.y; p[2] = v.z;
  }
  static bool none(bool mask) { return !mask; }
  static double largest(double value) { return value; }
};

template <class Abi>
struct Lanes<std::experimental::simd<double, Abi>> {
  using Real = std::experimental::simd<double, Abi>;
  static constexpr std::size_t count = Real::size();
  using Vec = LaneVec3<Real>;
  using Index = std::array<std::int32_t, count>;
#if defined(__AVX512F__)
  static constexpr bool avx512 = count == 8;
#else
  static constexpr bool avx512 = false;
#endif

  static Real load_field(const double* packed, const Index& at, std::size_t field) {
    return Real([&](auto l) { return packed[kPackedDoubles * static_cast<std::size_t>(at[l]) + field]; });
  }
  static ParticleLanes<Vec, Real> load_particles(const double* packed, const Index& at) {
#if defined(__AVX512F__)
    if constexpr (avx512) {  // 8 rows of 4 doubles each, transposed in registers
      ParticleLanes<Vec, Real> out;
      __m512d c[4];
      transpose8x4(packed, at, 0, c);
      out.position = {Real(c[0]), Real(c[1]), Real(c[2])};
      out.radius = Real(c[3]);
      transpose8x4(packed, at, 4, c);
      out.velocity = {Real(c[0]), Real(c[1]), Real(c[2])};
      out.inverse_radius = Real(c[3]);
      transpose8x4(packed, at, 8, c);
      out.angular_velocity = {Real(c[0]), Real(c[1]), Real(c[2])};
      return out;
    }
#endif
    auto field = [&](std::size_t f) { return load_field(packed, at, f); };
    return {{field(0), field(1), field(2)}, field(3), {field(4), field(5), field(6)},
            {field(8), field(9), field(10)}, field(7)};
  }
  static Real load_run(const double* base, std::size_t first, const Index& at) {
    if (static_cast<std::size_t>(at[count - 1]) == first + count - 1)
      return Real(base + first, std::experimental::element_aligned);
    return Real([&](auto l) { return base[at[l]]; });
  }
  static Vec load3_run(const double* base, [[maybe_unused]] std::size_t first, const Index& at) {
#if defined(__AVX512F__)
    if constexpr (avx512) {
      if (static_cast<std::size_t>(at[count - 1]) == first + count - 1) return deinterleave8(base + 3 * first);
    }
#endif
    return {Real([&](auto l) { return base[3 * static_cast<std::size_t>(at[l])]; }),
            Real([&](auto l) { return base[3 * static_cast<std::size_t>(at[l]) + 1]; }),
            Real([&](auto l) { return base[3 * static_cast<std::size_t>(at[l]) + 2]; })};
  }
  // the first `lanes` lanes to base[3 first ..]
  static void store3(double* base, std::size_t first, std::size_t lanes, const Vec& v) {
    double* p = base + 3 * first;
#if defined(__AVX512F__)
    if constexpr (avx512) {
      if (lanes == count) {
        interleave8(p, v);
        return;
      }
    }
#endif
    alignas(64) double t[3][count];  // (then one by one)
    v.x.copy_to(t[0], std::experimental::vector_aligned);
    v.y.copy_to(t[1], std::experimental::vector_aligned);
    v.z.copy_to(t[2], std::experimental::vector_aligned);
    for (std::size_t l = 0; l < lanes; ++l) {
      p[3 * l] = t[0][l];
      p[3 * l + 1] = t[1][l];
      p[3 * l + 2] = t[2][l];
    }
  }
  static bool none(const typename Real::mask_type& mask) { return std::experimental::none_of(mask); }
  static double largest(const Real& value) { return std::experimental::hmax(value); }

#if defined(__AVX512F__)
  static __m512d mix(__m512d a, __m512d b, long long i0, long long i1, long long i2, long long i3,
                     long long i4, long long i5, long long i6, long long i7) {
    return _mm512_permutex2var_pd(a, _mm512_set_epi64(i7, i6, i5, i4, i3, i2, i1, i0), b);
  }
  // c[f] = field `offset + f` of the 8 particles `at`
  static void transpose8x4(const double* packed, const Index& at, std::size_t offset, __m512d (&c)[4]) {
    __m256d row[8];
    for (std::size_t l = 0; l < 8; ++l) row[l] = _mm256_loadu_pd(packed + kPackedDoubles * static_cast<std::size_t>(at[l]) + offset);
    __m512d t[4];
    for (int q = 0; q < 4; ++q) t[q] = _mm512_insertf64x4(_mm512_castpd256_pd512(row[q]), row[q + 4], 1);
    const __m512d u0 = _mm512_unpacklo_pd(t[0], t[1]), u1 = _mm512_unpackhi_pd(t[0], t[1]);
    const __m512d u2 = _mm512_unpacklo_pd(t[2], t[3]), u3 = _mm512_unpackhi_pd(t[2], t[3]);
    c[0] = mix(u0, u2, 0, 1, 8, 9, 4, 5, 12, 13);
    c[1] = mix(u1, u3, 0, 1, 8, 9, 4, 5, 12, 13);
    c[2] = mix(u0, u2, 2, 3, 10, 11, 6, 7, 14, 15);
    c[3] = mix(u1, u3, 2, 3, 10, 11, 6, 7, 14, 15);
  }
  // The inverse of transpose8x4: row l of `rows` (at rows + l stride + offset) gets lane l
  // of c0 c1 c2 c3.
  static void store_rows(double* rows, std::size_t stride, std::size_t offset, const Real& c0, const Real& c1,
                         const Real& c2, const Real& c3) {
    const __m512d a = static_cast<__m512d>(c0), b = static_cast<__m512d>(c1), c = static_cast<__m512d>(c2),
                  d = static_cast<__m512d>(c3);
    // (a_l b_l) and (c_l d_l) pairs: even lanes in lo, odd lanes in hi
    const __m512d ab_even = _mm512_unpacklo_pd(a, b), ab_odd = _mm512_unpackhi_pd(a, b);
    const __m512d cd_even = _mm512_unpacklo_pd(c, d), cd_odd = _mm512_unpackhi_pd(c, d);
    const __m512d rows02 = mix(ab_even, cd_even, 0, 1, 8, 9, 2, 3, 10, 11);
    const __m512d rows46 = mix(ab_even, cd_even, 4, 5, 12, 13, 6, 7, 14, 15);
    const __m512d rows13 = mix(ab_odd, cd_odd, 0, 1, 8, 9, 2, 3, 10, 11);
    const __m512d rows57 = mix(ab_odd, cd_odd, 4, 5, 12, 13, 6, 7, 14, 15);
    double* at = rows + offset;
    _mm256_storeu_pd(at, _mm512_castpd512_pd256(rows02));
    _mm256_storeu_pd(at + 2 * stride, _mm512_extractf64x4_pd(rows02, 1));
    _mm256_storeu_pd(at + 4 * stride, _mm512_castpd512_pd256(rows46));
    _mm256_storeu_pd(at + 6 * stride, _mm512_extractf64x4_pd(rows46, 1));
    _mm256_storeu_pd(at + stride, _mm512_castpd512_pd256(rows13));
    _mm256_storeu_pd(at + 3 * stride, _mm512_extractf64x4_pd(rows13, 1));
    _mm256_storeu_pd(at + 5 * stride, _mm512_castpd512_pd256(rows57));
    _mm256_storeu_pd(at + 7 * stride, _mm512_extractf64x4_pd(rows57, 1));
  }
  // x0 y0 z0 x1 y1 z1 ... x7 y7 z7 to and from p[0 .. 24)
  static void interleave8(double* p, const Vec& v) {
    const __m512d x = static_cast<__m512d>(v.x), y = static_cast<__m512d>(v.y), z = static_cast<__m512d>(v.z);
    _mm512_storeu_pd(p, mix(mix(x, y, 0, 8, 0, 1, 9, 0, 2, 10), z, 0, 1, 8, 3, 4, 9, 6, 7));
    _mm512_storeu_pd(p + 8, mix(mix(x, y, 0, 3, 11, 0, 4, 12, 0, 5), z, 10, 1, 2, 11, 4, 5, 12, 7));
    _mm512_storeu_pd(p + 16, mix(mix(x, y, 13, 0, 6, 14, 0, 7, 15, 0), z, 0, 13, 2, 3, 14, 5, 6, 15));
  }
  static Vec deinterleave8(const double* p) {
    const __m512d o0 = _mm512_loadu_pd(p), o1 = _mm512_loadu_pd(p + 8), o2 = _mm512_loadu_pd(p + 16);
    return {Real(mix(mix(o0, o1, 0, 3, 6, 9, 12, 15, 0, 0), o2, 0, 1, 2, 3, 4, 5, 10, 13)),
            Real(mix(mix(o0, o1, 1, 4, 7, 10, 13, 0, 0, 0), o2, 0, 1, 2, 3, 4, 8, 11, 14)),
            Real(mix(mix(o0, o1, 2, 5, 8, 11, 14, 0, 0, 0), o2, 0, 1, 2, 3, 4, 9, 12, 15))};
  }
#endif
};

}  // namespace
}  // namespace gouge
