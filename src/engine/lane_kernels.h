#pragma once
// The loops of a step that run on every pair or particle, several at a time in SIMD lanes: the
// pair pass (the contact law on every pair of the Verlet list), the Verlet list's displacement
// check and the two half steps of the integrator. One source (lane_kernels_body.h) is compiled
// for each instruction set (lane_kernels_avx512.cpp, lane_kernels_avx2.cpp,
// lane_kernels_portable.cpp, and the scalar reference) and the best the CPU has is chosen once.
// Every lane computes the bits the scalar code computes for its pair or particle (no fused
// multiply-add, the branches as selects), so the results are the same for every instruction
// set, lane position, thread count and rank count.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/snapshot.h"
#include "engine/contact_law.h"
#include "engine/pair_list.h"
#include "model/particle_store.h"

namespace gouge {

enum class KernelIsa { scalar, portable, avx2, avx512 };

// Raw views of what the pass reads and writes (Vec3 arrays as 3 doubles each).
struct PairKernelData {
  std::size_t first = 0, end = 0;  // the pairs [first, end) of the arrays below
  bool threads = true;             // on the OpenMP threads (false: on the calling thread only)
  const std::int32_t *i = nullptr, *j = nullptr;
  // per particle: x y z r, vx vy vz 1/r, wx wy wz m (what a pair reads of its two particles, in
  // one place)
  const double* packed_particles = nullptr;
  const double *effective_radius = nullptr, *effective_mass = nullptr;
  double* spring = nullptr;  // in: the history; out: this step's
  double *force_on_i = nullptr, *torque_on_i = nullptr, *torque_on_j = nullptr;
  double dt_s = 0.0, length_x_m = 0.0, length_y_m = 0.0;
  bool periodic_y = false;
  bool prefetch = false;  // the particles do not fit in the caches: fetch ahead
};

// What the per-particle sums read and write: the force pass's results of every pair and the
// PairList's index of each particle's pairs (Vec3 arrays as 3 doubles each).
struct PairSumData {
  const std::int32_t *first_of_i = nullptr, *first_of_j = nullptr, *pairs_of_j = nullptr;
  const double *force_on_i = nullptr, *torque_on_i = nullptr, *torque_on_j = nullptr;
  double *force = nullptr, *torque = nullptr;  // per particle, written (not added to)
};

// What the pair pass reads of a particle, packed by PairPass: x y z r, vx vy vz 1/r, wx wy wz
// and the mass (rows of 4 doubles, transposed into lanes in registers; the pairs do not read
// the mass, the side walls do).
inline constexpr std::size_t kPackedDoubles = 12;

// What PairPass packs from (Vec3 arrays as 3 doubles each) and into: `count` rows of
// kPackedDoubles.
struct PackData {
  std::size_t count = 0;
  const double *position = nullptr, *velocity = nullptr, *angular_velocity = nullptr;
  const double *radius = nullptr, *mass = nullptr;
  double* packed = nullptr;
};

// Above this many bytes of packed particles the pair pass prefetches them (below, the caches
// hold them and the prefetches only cost instructions).
inline constexpr std::size_t kPairKernelPrefetchBytes = std::size_t(2) << 20;

// The fastest kernel this CPU runs (GOUGE_KERNEL=scalar|portable|avx2|avx512 overrides it,
// for tests and benchmarks; an instruction set the CPU lacks is an error).
KernelIsa best_kernel();
bool cpu_runs(KernelIsa isa);
std::string name_of(KernelIsa isa);

// The pair pass, prepared once a step (the particles packed), then run on any ranges of pairs:
// the force pass runs it a block of particles at a time and sums each block while its pairs
// are still in cache. Springs, forces and torques of pair k are written in place; evaluate
// returns the largest overlap / smaller radius of the range.
class PairPass {
 public:
  PairPass(const ContactLaw& law, double dt_s, const Box& box, const ParticleStore& particles, PairList& pairs,
           KernelIsa isa = best_kernel());
  double evaluate(std::size_t first, std::size_t end) const { return run(first, end, false); }  // this thread
  double evaluate_threaded(std::size_t first, std::size_t end) const { return run(first, end, true); }
  // The contact force and torque of each of `count` particles (slots), summed from the pass's
  // results in the order of the partners' ids (as j, then as i), on the calling thread: the
  // same bits on every instruction set.
  void sum(const std::int32_t* particles, std::size_t count, ParticleStore& out) const;
  // what the pass packed of particle p: x y z r, vx vy vz 1/r, wx wy wz m
  const double* packed(std::size_t p) const { return m_data.packed_particles + kPackedDoubles * p; }

 private:
  double run(std::size_t first, std::size_t end, bool threads) const;
  PairKernelData m_data;
  PairSumData m_sums;
  const ContactLaw* m_law;
  KernelIsa m_isa;
};

// Forces, torques and springs of every pair; returns the largest overlap / smaller radius.
double evaluate_pair_forces(const ContactLaw& law, double dt_s, const Box& box,
                            const ParticleStore& particles, PairList& pairs,
                            KernelIsa isa = best_kernel());

// Whether one of the positions of slots [first, end) is more than sqrt(limit2) from its
// reference position, in the periodic box: the Verlet list's check, every step, on the same lanes.
bool any_moved(const std::vector<Vec3>& position, const std::vector<Vec3>& reference, std::size_t first,
               std::size_t end, const Box& box, double limit2, KernelIsa isa = best_kernel());

// Velocity Verlet on the first `count` particles (the gouge): with `drift`, the half kick of
// v and w then the drift of x, wrapped into the box along x (and y when periodic); without,
// the second half kick only. With a `reference`, the Verlet list's displacement check on the
// way, which integrate returns (false without one): with `drift`, whether a new position is
// more than sqrt(limit2) from its reference (in the periodic box); without, whether the next
// drift would take one that far (the half kick and drift of the next step's first half, from
// the new velocities and these forces: any_will_move's answer, one pass less).
struct IntegrationData {
  std::size_t count = 0;
  double *position = nullptr, *velocity = nullptr, *angular_velocity = nullptr;
  const double *force = nullptr, *torque = nullptr, *inverse_mass = nullptr, *inverse_inertia = nullptr;
  double dt_s = 0.0;
  double half_gravity_kick[3] = {0, 0, 0};  // body acceleration x dt / 2
  double length_x_m = 0.0, length_y_m = 0.0;
  bool periodic_y = false;
  const double* reference = nullptr;  // the list's reference positions (none: no check)
  double limit2 = 0.0;
};
bool integrate(const IntegrationData& d, bool drift, KernelIsa isa = best_kernel());

// Whether the next drift (the half kick and drift integrate would do now, from the current
// velocities and forces) takes one of the first `d.count` particles more than sqrt(limit2)
// from its reference position: the Verlet list's check one step ahead, so that ranks can
// agree on it together with the plate sums.
bool any_will_move(const IntegrationData& d, const std::vector<Vec3>& reference, const Box& box, double limit2,
                   KernelIsa isa = best_kernel());

// One instruction set's kernels (defined in its own translation unit).
#define GOUGE_DECLARE_LANE_KERNELS(ns)                                                         \
  namespace ns {                                                                              \
  double evaluate(const PairKernelData& d, const physics::HertzMindlinParams& law);           \
  double evaluate(const PairKernelData& d, const physics::LinearSpringDashpotParams& law);    \
  bool any_moved(const double* position, const double* reference, std::size_t count,          \
                 const double (&period)[3], double limit2);                                   \
  bool integrate(const IntegrationData& d, bool drift);                                       \
  void sum_pair_results(const PairSumData& d, const std::int32_t* particles, std::size_t count); \
  void pack(const PackData& d);                                                               \
  bool any_will_move(const IntegrationData& d, const double* reference, const double (&period)[3], \
                     double limit2);                                                          \
  }
GOUGE_DECLARE_LANE_KERNELS(lane_kernels_scalar)
GOUGE_DECLARE_LANE_KERNELS(lane_kernels_portable)
GOUGE_DECLARE_LANE_KERNELS(lane_kernels_avx2)
GOUGE_DECLARE_LANE_KERNELS(lane_kernels_avx512)
#undef GOUGE_DECLARE_LANE_KERNELS

}  // namespace gouge
