#include "engine/lane_kernels.h"

#include "engine/parallel.h"

#include <cstdlib>
#include <variant>

#include "core/error.h"
#include "core/large_buffer.h"

namespace gouge {

namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "the kernels read Vec3 arrays as doubles");

double* doubles(std::vector<Vec3>& v) { return reinterpret_cast<double*>(v.data()); }

KernelIsa kernel_from_environment() {
  const char* asked = std::getenv("GOUGE_KERNEL");
  if (!asked || !*asked) {
    for (KernelIsa isa : {KernelIsa::avx512, KernelIsa::avx2})
      if (cpu_runs(isa)) return isa;
    return KernelIsa::portable;
  }
  for (KernelIsa isa : {KernelIsa::scalar, KernelIsa::portable, KernelIsa::avx2,
                            KernelIsa::avx512}) {
    if (name_of(isa) != asked) continue;
    if (!cpu_runs(isa)) throw Error("GOUGE_KERNEL=" + name_of(isa) + ": this CPU (or this build) has no " + name_of(isa));
    return isa;
  }
  throw Error(std::string("GOUGE_KERNEL=") + asked + ": expected scalar, portable, avx2 or avx512");
}

// One instruction set's kernels, as a table, so that each entry point below is one call.
struct KernelTable {
  double (*hertz)(const PairKernelData&, const physics::HertzMindlinParams&);
  double (*linear)(const PairKernelData&, const physics::LinearSpringDashpotParams&);
  bool (*any_moved)(const double*, const double*, std::size_t, const double (&)[3], double);
  bool (*integrate)(const IntegrationData&, bool);
  bool (*any_will_move)(const IntegrationData&, const double*, const double (&)[3], double);
  void (*sum_pair_results)(const PairSumData&, const std::int32_t*, std::size_t);
  void (*pack)(const PackData&);
};

#define GOUGE_KERNEL_TABLE(ns) \
  KernelTable{ns::evaluate, ns::evaluate, ns::any_moved, ns::integrate, ns::any_will_move, ns::sum_pair_results, ns::pack}

const KernelTable& kernels_for(KernelIsa isa) {
  static const KernelTable scalar = GOUGE_KERNEL_TABLE(lane_kernels_scalar);
  static const KernelTable portable = GOUGE_KERNEL_TABLE(lane_kernels_portable);
  switch (isa) {
    case KernelIsa::scalar: return scalar;
    case KernelIsa::portable: return portable;
#if GOUGE_LANE_KERNELS_X86
    case KernelIsa::avx2: {
      static const KernelTable avx2 = GOUGE_KERNEL_TABLE(lane_kernels_avx2);
      return avx2;
    }
    case KernelIsa::avx512: {
      static const KernelTable avx512 = GOUGE_KERNEL_TABLE(lane_kernels_avx512);
      return avx512;
    }
#else
    default: break;
#endif
  }
  throw Error("internal: kernel " + name_of(isa) + " is not in this build");
}
#undef GOUGE_KERNEL_TABLE

// The box's period along each axis (0: not periodic), as the kernels take it.
struct Periods {
  double axis[3];
};
Periods periods_of(const Box& box) {
  const Vec3 len = box.length();
  return {{box.periodic[0] ? len.x : 0.0, box.periodic[1] ? len.y : 0.0, box.periodic[2] ? len.z : 0.0}};
}

double run_kernel(const KernelTable& k, const PairKernelData& d, const physics::HertzMindlinParams& law) {
  return k.hertz(d, law);
}
double run_kernel(const KernelTable& k, const PairKernelData& d, const physics::LinearSpringDashpotParams& law) {
  return k.linear(d, law);
}

// x y z r, vx vy vz 1/r, wx wy wz m per particle (reused from step to step)
const double* pack_particles(const ParticleStore& particles, KernelIsa isa) {
  thread_local std::vector<double> packed;
  const std::size_t n = particles.size();
  resize_large(packed, kPackedDoubles * n);  // (huge pages: a big cell's pairs reach all over it)
  PackData d;
  d.count = n;
  d.position = reinterpret_cast<const double*>(particles.position_m.data());
  d.velocity = reinterpret_cast<const double*>(particles.velocity_m_per_s.data());
  d.angular_velocity = reinterpret_cast<const double*>(particles.angular_velocity_rad_per_s.data());
  d.radius = particles.radius_m.data();
  d.mass = particles.mass_kg.data();
  d.packed = packed.data();
  kernels_for(isa).pack(d);
  return packed.data();
}

}  // namespace

bool any_moved(const std::vector<Vec3>& position, const std::vector<Vec3>& reference, std::size_t first,
               std::size_t end, const Box& box, double limit2, KernelIsa isa) {
  if (end <= first) return false;
  const double* x = reinterpret_cast<const double*>(position.data() + first);
  const double* ref = reinterpret_cast<const double*>(reference.data() + first);
  return kernels_for(isa).any_moved(x, ref, end - first, periods_of(box).axis, limit2);
}

bool any_will_move(const IntegrationData& d, const std::vector<Vec3>& reference, const Box& box, double limit2,
                   KernelIsa isa) {
  if (reference.size() < d.count) throw Error("internal: fewer reference positions than particles");
  return kernels_for(isa).any_will_move(d, reinterpret_cast<const double*>(reference.data()),
                                        periods_of(box).axis, limit2);
}

bool integrate(const IntegrationData& d, bool drift, KernelIsa isa) {
  return kernels_for(isa).integrate(d, drift);
}

bool cpu_runs(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::scalar:
    case KernelIsa::portable: return true;
#if GOUGE_LANE_KERNELS_X86
    case KernelIsa::avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case KernelIsa::avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
#else
    default: return false;
#endif
  }
  return false;
}

std::string name_of(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::scalar: return "scalar";
    case KernelIsa::portable: return "portable";
    case KernelIsa::avx2: return "avx2";
    case KernelIsa::avx512: return "avx512";
  }
  return "?";
}

KernelIsa best_kernel() {
  static const KernelIsa chosen = kernel_from_environment();
  return chosen;
}

PairPass::PairPass(const ContactLaw& law, double dt_s, const Box& box, const ParticleStore& particles,
                   PairList& pairs, KernelIsa isa)
    : m_law(&law), m_isa(isa) {
  PairKernelData& d = m_data;
  d.i = pairs.i.data();
  d.j = pairs.j.data();
  d.packed_particles = pack_particles(particles, isa);
  d.effective_radius = pairs.effective_radius_m.data();
  d.effective_mass = pairs.effective_mass_kg.data();
  d.spring = doubles(pairs.spring_m);
  d.force_on_i = doubles(pairs.force_on_i_n);
  d.torque_on_i = doubles(pairs.torque_on_i_n_m);
  d.torque_on_j = doubles(pairs.torque_on_j_n_m);
  d.dt_s = dt_s;
  d.length_x_m = box.length().x;
  d.length_y_m = box.length().y;
  d.periodic_y = box.periodic[1];
  d.prefetch = particles.size() * kPackedDoubles * sizeof(double) > kPairKernelPrefetchBytes;
  m_sums.first_of_i = pairs.first_of_i.data();
  m_sums.first_of_j = pairs.first_of_j.data();
  m_sums.pairs_of_j = pairs.pairs_of_j.data();
  m_sums.force_on_i = d.force_on_i;
  m_sums.torque_on_i = d.torque_on_i;
  m_sums.torque_on_j = d.torque_on_j;
}

void PairPass::sum(const std::int32_t* particles, std::size_t count, ParticleStore& out) const {
  PairSumData d = m_sums;
  d.force = doubles(out.force_n);
  d.torque = doubles(out.torque_n_m);
  kernels_for(m_isa).sum_pair_results(d, particles, count);
}

double PairPass::run(std::size_t first, std::size_t end, bool threads) const {
  PairKernelData d = m_data;
  d.first = first;
  d.end = end;
  d.threads = threads;
  return std::visit([&](const auto& l) { return run_kernel(kernels_for(m_isa), d, l.params); }, *m_law);
}

double evaluate_pair_forces(const ContactLaw& law, double dt_s, const Box& box,
                            const ParticleStore& particles, PairList& pairs, KernelIsa isa) {
  return PairPass(law, dt_s, box, particles, pairs, isa).evaluate_threaded(0, pairs.size());
}

}  // namespace gouge
