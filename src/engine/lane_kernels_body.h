// The lane kernels, included once per instruction set by lane_kernels_*.cpp with
// GOUGE_LANE_KERNELS_NS naming its namespace and GOUGE_LANES its lane type (a SIMD type of
// doubles, or double itself for the scalar reference). Nothing here may be an inline function
// of external linkage shared with other translation units: they are compiled for other CPUs.
#include <algorithm>
#include <cstddef>
#include <omp.h>

#include "engine/lane_kernels.h"
#include "engine/lanes.h"
#include "engine/parallel.h"

namespace gouge::GOUGE_LANE_KERNELS_NS {

namespace {

using Real = GOUGE_LANES;
using L = Lanes<Real>;
using Vec = L::Vec;
using M = physics::LaneMath<Real>;
constexpr std::size_t kLanes = L::count;
constexpr std::size_t kPrefetchPairs = 4 * kLanes;  // how far ahead the particles are fetched

// One block of up to kLanes pairs from `first`; returns the largest overlap / smaller radius.
template <class Law>
[[gnu::always_inline]] inline double evaluate_block(const PairKernelData& d, const Law& law, std::size_t first, std::size_t lanes) {
  const double hx = 0.5 * d.length_x_m, hy = 0.5 * d.length_y_m;
  // the last block repeats its last pair in the unused lanes (computed, never stored)
  L::Index a{}, b{}, k{};
  if (lanes == kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l) {  // (contiguous: vectorised)
      k[l] = static_cast<std::int32_t>(first + l);
      a[l] = d.i[first + l];
      b[l] = d.j[first + l];
    }
  } else {
    for (std::size_t l = 0; l < kLanes; ++l) {
      k[l] = static_cast<std::int32_t>(first + (l < lanes ? l : lanes - 1));
      a[l] = d.i[k[l]];
      b[l] = d.j[k[l]];
    }
  }
  // The second particles are scattered over the cell: in a cell too big for the caches, ask
  // for those of a few blocks ahead now (the first ones come in order, which the hardware
  // prefetches by itself).
  for (std::size_t l = 0, ahead = first + kPrefetchPairs; d.prefetch && l < kLanes && ahead + l < d.end; ++l) {
    const double* row = d.packed_particles + kPackedDoubles * static_cast<std::size_t>(d.j[ahead + l]);
    __builtin_prefetch(row);
    __builtin_prefetch(row + kPackedDoubles - 1);
  }
  const ParticleLanes<Vec, Real> pa = L::load_particles(d.packed_particles, a);
  const ParticleLanes<Vec, Real> pb = L::load_particles(d.packed_particles, b);
  Vec dx = pa.position - pb.position;
  // positions are kept inside the box, so one shift is the minimum image
  dx.x = M::select(dx.x > hx, dx.x - d.length_x_m, M::select(dx.x < -hx, dx.x + d.length_x_m, dx.x));
  if (d.periodic_y)
    dx.y = M::select(dx.y > hy, dx.y - d.length_y_m, M::select(dx.y < -hy, dx.y + d.length_y_m, dx.y));
  const Real r2 = norm2(dx);
  const Real ra = pa.radius, rb = pb.radius;
  const Real rsum = ra + rb;
  const auto touching = r2 < rsum * rsum;
  if (L::none(touching)) {
    for (std::size_t l = 0; l < lanes; ++l) {
      for (int c = 0; c < 3; ++c) {
        const std::size_t o = 3 * (first + l) + c;
        d.spring[o] = d.force_on_i[o] = d.torque_on_i[o] = d.torque_on_j[o] = 0.0;
      }
    }
    return 0.0;
  }
  const Real dist = M::sqrt(r2);
  physics::BasicContactState<Real, Vec> s;
  s.normal = dx * (1.0 / dist);
  s.overlap_m = rsum - dist;
  s.effective_radius_m = L::load_run(d.effective_radius, first, k);
  s.radius_sum_m = rsum;
  s.effective_mass_kg = L::load_run(d.effective_mass, first, k);
  s.dt_s = d.dt_s;
  const Real arm_a = ra - 0.5 * s.overlap_m, arm_b = rb - 0.5 * s.overlap_m;
  // contact-point velocities: v + w x arm, arm_a = -arm_a n, arm_b = +arm_b n
  s.relative_velocity = pa.velocity - pb.velocity -
                        cross(pa.angular_velocity * arm_a + pb.angular_velocity * arm_b, s.normal);
  Vec spring = L::load3_run(d.spring, first, k);
  const physics::BasicContactForce<Vec> f = law(s, spring);
  const Vec total = f.normal_n + f.tangential_n;
  const Vec nxf = cross(s.normal, f.tangential_n);
  const Vec zero{};
  // (the stability check only: no division)
  const Real overlap_fraction =
      M::select(touching, s.overlap_m * physics::lane_max(pa.inverse_radius, pb.inverse_radius), Real(0.0));
  L::store3(d.spring, first, lanes, physics::select_vec(touching, spring, zero));
  L::store3(d.force_on_i, first, lanes, physics::select_vec(touching, total, zero));
  L::store3(d.torque_on_i, first, lanes, physics::select_vec(touching, nxf * (-arm_a), zero));
  L::store3(d.torque_on_j, first, lanes, physics::select_vec(touching, nxf * (-arm_b), zero));
  // (the unused lanes repeat a used one: the largest of all lanes is that of the pairs)
  return L::largest(overlap_fraction);
}

// The pairs [first, end) on the calling thread. (The one place the block's code is inlined:
// a second copy would leave the compiler's inlining budget short for the lane helpers.)
template <class Law>
[[gnu::noinline]] double evaluate_range(const PairKernelData& d, const Law& law, std::size_t first,
                                        std::size_t end) {
  // (local copies: the stores through the result pointers cannot alias them, so what the
  // blocks derive from the law's constants and the box is computed once, not once a block)
  const PairKernelData data = d;
  const Law local_law = law;
  double worst = 0.0;
  for (std::size_t at = first; at < end; at += kLanes)
    worst = std::max(worst, evaluate_block(data, local_law, at, end - at < kLanes ? end - at : kLanes));
  return worst;
}

template <class Law>
double evaluate_pairs(const PairKernelData& d, const Law& law) {
  const std::size_t count = d.end > d.first ? d.end - d.first : 0;
  if (!d.threads || !worth_parallel(count)) return evaluate_range(d, law, d.first, d.end);
  const std::size_t blocks = (count + kLanes - 1) / kLanes;
  double worst = 0.0;
#pragma omp parallel reduction(max : worst)
  {
    // each thread a contiguous run of SIMD blocks, as a static schedule would give it
    const std::size_t team = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t me = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t first = d.first + blocks * me / team * kLanes;
    const std::size_t end = std::min(d.end, d.first + blocks * (me + 1) / team * kLanes);
    worst = evaluate_range(d, law, first, end);
  }
  return worst;
}

}  // namespace

namespace {

// Whether one lane's displacement `d` is longer than sqrt(limit2), wrapped once along the
// periodic axes (positions stay inside the box; period 0: not periodic).
[[gnu::always_inline]] inline bool lane_moved(Vec d, const double (&period)[3], double limit2) {
  Real* c[3] = {&d.x, &d.y, &d.z};
  for (int a = 0; a < 3; ++a) {
    if (period[a] > 0.0) {
      const double half = 0.5 * period[a];
      *c[a] = M::select(*c[a] < -half, *c[a] + period[a], M::select(*c[a] > half, *c[a] - period[a], *c[a]));
    }
  }
  return M::any(norm2(d) > limit2);
}

L::Index lane_slots(std::size_t first, std::size_t lanes) {
  L::Index k{};
  for (std::size_t l = 0; l < kLanes; ++l) k[l] = static_cast<std::int32_t>(first + (l < lanes ? l : lanes - 1));
  return k;
}

}  // namespace

namespace {

// The loops of the entry points below, over the blocks [b0, b1) of kLanes particles each.
// (Functions of their own, called once a thread: the lanes' constants stay in registers.)
[[gnu::noinline]] bool any_moved_range(const double* position, const double* reference, std::size_t count,
                                       const double (&period)[3], double limit2, std::size_t b0, std::size_t b1) {
  bool moved = false;
  for (std::size_t block = b0; block < b1; ++block) {
    const std::size_t first = block * kLanes;
    const L::Index k = lane_slots(first, count - first < kLanes ? count - first : kLanes);
    if (lane_moved(L::load3_run(position, first, k) - L::load3_run(reference, first, k), period, limit2)) moved = true;
  }
  return moved;
}

[[gnu::noinline]] bool any_will_move_range(const IntegrationData& d, const double* reference, const double (&period)[3],
                                           double limit2, std::size_t b0, std::size_t b1) {
  const std::size_t count = d.count;
  const double half = 0.5 * d.dt_s;
  const Vec g_half{Real(d.half_gravity_kick[0]), Real(d.half_gravity_kick[1]), Real(d.half_gravity_kick[2])};
  bool moved = false;
  for (std::size_t block = b0; block < b1; ++block) {
    const std::size_t first = block * kLanes;
    const L::Index k = lane_slots(first, count - first < kLanes ? count - first : kLanes);
    // the next step's half kick and drift, as integrate does them (not wrapped: the
    // displacement is)
    Vec v = L::load3_run(d.velocity, first, k);
    v += L::load3_run(d.force, first, k) * (half * L::load_run(d.inverse_mass, first, k)) + g_half;
    const Vec x = L::load3_run(d.position, first, k) + v * d.dt_s;
    if (lane_moved(x - L::load3_run(reference, first, k), period, limit2)) moved = true;
  }
  return moved;
}

[[gnu::noinline]] bool integrate_range(const IntegrationData& d, bool drift, std::size_t b0, std::size_t b1) {
  const std::size_t count = d.count;
  const double half = 0.5 * d.dt_s;
  const Vec g_half{Real(d.half_gravity_kick[0]), Real(d.half_gravity_kick[1]), Real(d.half_gravity_kick[2])};
  const double lx = d.length_x_m, ly = d.length_y_m;
  // (positions wrap along x, and along y when periodic: the displacements too)
  const double period[3] = {lx, d.periodic_y ? ly : 0.0, 0.0};
  bool moved = false;
  for (std::size_t block = b0; block < b1; ++block) {
    const std::size_t first = block * kLanes;
    const std::size_t lanes = count - first < kLanes ? count - first : kLanes;
    const L::Index k = lane_slots(first, lanes);
    Vec v = L::load3_run(d.velocity, first, k), w = L::load3_run(d.angular_velocity, first, k);
    const Vec kick = L::load3_run(d.force, first, k) * (half * L::load_run(d.inverse_mass, first, k)) + g_half;
    v += kick;
    w += L::load3_run(d.torque, first, k) * (half * L::load_run(d.inverse_inertia, first, k));
    L::store3(d.velocity, first, lanes, v);
    L::store3(d.angular_velocity, first, lanes, w);
    if (!drift) {
      // where the next step's half kick (the same forces) and drift would take it, unwrapped
      if (d.reference &&
          lane_moved(L::load3_run(d.position, first, k) + (v + kick) * d.dt_s - L::load3_run(d.reference, first, k),
                     period, d.limit2))
        moved = true;
      continue;
    }
    Vec x = L::load3_run(d.position, first, k);
    x += v * d.dt_s;
    x.x = M::select(x.x >= lx, x.x - lx, M::select(x.x < 0.0, x.x + lx, x.x));
    if (d.periodic_y) x.y = M::select(x.y >= ly, x.y - ly, M::select(x.y < 0.0, x.y + ly, x.y));
    L::store3(d.position, first, lanes, x);
    if (d.reference && lane_moved(x - L::load3_run(d.reference, first, k), period, d.limit2)) moved = true;
  }
  return moved;
}

std::size_t blocks_of(std::size_t count) { return (count + kLanes - 1) / kLanes; }

[[gnu::noinline]] void pack_range(const PackData& d, std::size_t b0, std::size_t b1) {
  double* out = d.packed;
  for (std::size_t block = b0; block < b1; ++block) {
    const std::size_t first = block * kLanes;
    const std::size_t lanes = d.count - first < kLanes ? d.count - first : kLanes;
#if defined(__AVX512F__)
    if constexpr (L::avx512) {
      if (lanes == kLanes) {  // 8 particles at once, transposed into their rows in registers
        const L::Index k = lane_slots(first, lanes);
        const Vec x = L::load3_run(d.position, first, k), v = L::load3_run(d.velocity, first, k),
                  w = L::load3_run(d.angular_velocity, first, k);
        const Real r = L::load_run(d.radius, first, k), m = L::load_run(d.mass, first, k);
        const Real inverse_r = 1.0 / r;
        double* rows = out + kPackedDoubles * first;
        L::store_rows(rows, kPackedDoubles, 0, x.x, x.y, x.z, r);
        L::store_rows(rows, kPackedDoubles, 4, v.x, v.y, v.z, inverse_r);
        L::store_rows(rows, kPackedDoubles, 8, w.x, w.y, w.z, m);
        continue;
      }
    }
#endif
    for (std::size_t p = first; p < first + lanes; ++p) {
      const double *x = d.position + 3 * p, *v = d.velocity + 3 * p, *w = d.angular_velocity + 3 * p;
      double* o = out + kPackedDoubles * p;
      o[0] = x[0]; o[1] = x[1]; o[2] = x[2]; o[3] = d.radius[p];
      o[4] = v[0]; o[5] = v[1]; o[6] = v[2]; o[7] = 1.0 / d.radius[p];
      o[8] = w[0]; o[9] = w[1]; o[10] = w[2]; o[11] = d.mass[p];
    }
  }
}

}  // namespace

bool any_moved(const double* position, const double* reference, std::size_t count, const double (&period)[3],
               double limit2) {
  return any_of_ranges(blocks_of(count), count, [&](std::size_t b0, std::size_t b1) {
    return any_moved_range(position, reference, count, period, limit2, b0, b1);
  });
}

bool any_will_move(const IntegrationData& d, const double* reference, const double (&period)[3], double limit2) {
  return any_of_ranges(blocks_of(d.count), d.count, [&](std::size_t b0, std::size_t b1) {
    return any_will_move_range(d, reference, period, limit2, b0, b1);
  });
}

void pack(const PackData& d) {
  any_of_ranges(blocks_of(d.count), d.count, [&](std::size_t b0, std::size_t b1) {
    pack_range(d, b0, b1);
    return false;
  });
}

bool integrate(const IntegrationData& d, bool drift) {
  return any_of_ranges(blocks_of(d.count), d.count,
                       [&](std::size_t b0, std::size_t b1) { return integrate_range(d, drift, b0, b1); });
}

void sum_pair_results(const PairSumData& d, const std::int32_t* particles, std::size_t count) {
#if defined(__AVX2__)
  // (x y z of a pair's force or torque in one register, the fourth lane zero: the same adds
  // as the scalar code's, a third of the instructions)
  using Xyz = __m256d;
  const auto add = [](Xyz a, Xyz b) { return _mm256_add_pd(a, b); };
  const auto sub = [](Xyz a, Xyz b) { return _mm256_sub_pd(a, b); };
#if defined(__AVX512VL__)
  const auto load3 = [](const double* at) { return _mm256_maskz_loadu_pd(0x7, at); };
  const auto store3 = [](double* at, Xyz v) { _mm256_mask_storeu_pd(at, 0x7, v); };
#else
  const __m256i xyz = _mm256_setr_epi64x(-1, -1, -1, 0);
  const auto load3 = [&](const double* at) { return _mm256_maskload_pd(at, xyz); };
  const auto store3 = [&](double* at, Xyz v) { _mm256_maskstore_pd(at, xyz, v); };
#endif
  const Xyz zero = _mm256_setzero_pd();
#else
  using Xyz = Vec3;
  const auto add = [](const Xyz& a, const Xyz& b) { return a + b; };
  const auto sub = [](const Xyz& a, const Xyz& b) { return a - b; };
  const auto load3 = [](const double* at) { return Xyz{at[0], at[1], at[2]}; };
  const auto store3 = [](double* at, const Xyz& v) { at[0] = v.x; at[1] = v.y; at[2] = v.z; };
  const Xyz zero{};
#endif
  for (std::size_t n = 0; n < count; ++n) {
    const std::size_t p = static_cast<std::size_t>(particles[n]);
    // partners by id: those with smaller ids (p is their j), then the larger (p is i)
    Xyz force = zero, torque = zero;
    for (std::int32_t q = d.first_of_j[p]; q < d.first_of_j[p + 1]; ++q) {
      const std::size_t k = 3 * static_cast<std::size_t>(d.pairs_of_j[q]);
      force = sub(force, load3(d.force_on_i + k));
      torque = add(torque, load3(d.torque_on_j + k));
    }
    for (std::size_t k = 3 * static_cast<std::size_t>(d.first_of_i[p]), end = 3 * static_cast<std::size_t>(d.first_of_i[p + 1]);
         k < end; k += 3) {
      force = add(force, load3(d.force_on_i + k));
      torque = add(torque, load3(d.torque_on_i + k));
    }
    store3(d.force + 3 * p, force);
    store3(d.torque + 3 * p, torque);
  }
}

double evaluate(const PairKernelData& d, const physics::HertzMindlinParams& law) {
  return evaluate_pairs(d, HertzMindlinLaw{law});
}
double evaluate(const PairKernelData& d, const physics::LinearSpringDashpotParams& law) {
  return evaluate_pairs(d, LinearSpringDashpotLaw{law});
}

}  // namespace gouge::GOUGE_LANE_KERNELS_NS
