// Breakable grains (issue 24, section 7): the brittle-beam bond kernel alone, the engine's bond
// pass (Bonds::prepare) and whole steps of a bonded aggregate cell beside an unbonded cell of
// about the same particle count. One thread throughout (run it with OMP_NUM_THREADS=1 as well).
//
//   BM_BondKernel          physics::brittle_beam_bond_force (double, Vec3) over 100 000 bonds with
//                          random small deformations, every result stored (as Bonds::prepare
//                          does): ns per bond-step
//   BM_BondKernelReduce    the same bonds, every output folded into one sum (no stores)
//   BM_ThreeAtan2          for scale: 3 x 100 000 std::atan2 of small angles (the kernel's three)
//   BM_BondedCellStep/N    grains.kind = aggregate, about N particles, shaken, sim.step()
//   BM_UnbondedCellStep/N  grains.kind = sphere, N particles, shaken, sim.step()
//   BM_BondsPrepare/N      Bonds::prepare of the bonded cell's bonds (a copy of the engine's
//                          object, on the cell's particles): gather + kernel + stores + break scan
//
// The rates are of CPU time (the benchmark's default): the machine these ran on is shared.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/memory_reuse.h"
#include "engine/bonds.h"
#include "engine/simulation.h"
#include "io/config_toml.h"
#include "model/psd.h"
#include "model/shear_cell.h"
#include "physics/brittle_beam_bond.h"
#include "physics/quaternion.h"

using namespace gouge;

namespace {

// ---- the kernel alone ---------------------------------------------------------------------

constexpr std::size_t kKernelBonds = 100'000;

struct KernelBonds {
  physics::BrittleBeamParams params;
  std::vector<physics::BondReference> reference;
  std::vector<physics::BondState> state;
  std::size_t broken = 0;  // under these deformations and the default strengths (not a cost)
};

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v{n(rng), n(rng), n(rng)};
  return v / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}

physics::Quaternion random_orientation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return physics::normalised(physics::Quaternion{n(rng), n(rng), n(rng), n(rng)});
}

// Bonds as the engine's defaults make them (bonds.*, the grains' small particles of 25 um), each
// deformed from its creation: both particles turned by their own random rotation of up to 5 mrad,
// the branch turned by up to 5 mrad and stretched or compressed by up to 1e-4.
const KernelBonds& kernel_bonds() {
  static const KernelBonds bonds = [] {
    KernelBonds b;
    b.params.youngs_modulus_pa = 5.5e10;
    b.params.poisson_ratio = 0.25;
    b.params.cohesion_pa = 1e8;
    b.params.tan_friction_angle = 1.0;
    std::mt19937_64 rng(24);
    std::uniform_real_distribution<double> u(-1.0, 1.0), radius(0.9, 1.0);
    const auto small_turn = [&] { return physics::from_axis_angle(random_unit(rng), 5e-3 * u(rng)); };
    b.reference.reserve(kKernelBonds);
    b.state.reserve(kKernelBonds);
    for (std::size_t k = 0; k < kKernelBonds; ++k) {
      const double r_i = 12.5e-6 * radius(rng), r_j = 12.5e-6 * radius(rng);
      const double rest = r_i + r_j;
      const Vec3 direction = random_unit(rng);
      const physics::Quaternion q_i = random_orientation(rng), q_j = random_orientation(rng);
      const physics::BondReference ref = physics::make_bond_reference(direction * rest, q_i, q_j);
      const Vec3 branch = physics::rotate(small_turn(), direction) * (rest * (1.0 + 1e-4 * u(rng)));
      const physics::BondState s{branch, small_turn() * q_i, small_turn() * q_j, r_i, r_j};
      b.reference.push_back(ref);
      b.state.push_back(s);
      if (physics::break_mode(physics::brittle_beam_bond_force(b.params, ref, s)) != physics::BondBreak::intact)
        ++b.broken;
    }
    return b;
  }();
  return bonds;
}

void kernel_counters(benchmark::State& state, const KernelBonds& b) {
  const auto n = static_cast<double>(b.reference.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(b.reference.size()));
  state.counters["bonds"] = n;
  state.counters["time_per_bond_step"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["broken_fraction"] = static_cast<double>(b.broken) / n;
}

// Every bond evaluated and its whole result stored (what the engine's bond pass keeps).
void BM_BondKernel(benchmark::State& state) {
  omp_set_num_threads(1);
  const KernelBonds& b = kernel_bonds();
  std::vector<physics::BondForce> out(b.reference.size());
  for (auto _ : state) {
    for (std::size_t k = 0; k < b.reference.size(); ++k)
      out[k] = physics::brittle_beam_bond_force(b.params, b.reference[k], b.state[k]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  kernel_counters(state, b);
}

// The same, every output folded into one sum instead of stored: the arithmetic alone.
void BM_BondKernelReduce(benchmark::State& state) {
  omp_set_num_threads(1);
  const KernelBonds& b = kernel_bonds();
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t k = 0; k < b.reference.size(); ++k) {
      const physics::BondForce f = physics::brittle_beam_bond_force(b.params, b.reference[k], b.state[k]);
      sum += (f.force_i.x + f.force_i.y + f.force_i.z) + (f.torque_i.x + f.torque_i.y + f.torque_i.z) +
             (f.torque_j.x + f.torque_j.y + f.torque_j.z) + f.normal_term + f.shear_term + f.elastic_energy_j +
             f.shear_force_n + f.bending_moment_nm + f.twisting_moment_nm + f.normal_force_n +
             (f.broken_in_tension ? 1.0 : 0.0) + (f.broken_in_shear ? 2.0 : 0.0);
    }
    benchmark::DoNotOptimize(sum);
  }
  kernel_counters(state, b);
}

// For scale: the three atan2 the kernel calls per bond (the shear, bending and twisting
// angles), on arguments like the kernel's (a small angle's sine against a cosine near 1).
void BM_ThreeAtan2(benchmark::State& state) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> small(0.0, 1e-2);
  std::vector<double> y(3 * kKernelBonds), x(3 * kKernelBonds);
  for (std::size_t k = 0; k < y.size(); ++k) {
    y[k] = small(rng);
    x[k] = std::sqrt(1.0 - y[k] * y[k]);
  }
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t k = 0; k < y.size(); ++k) sum += std::atan2(y[k], x[k]);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["time_per_bond_step"] = benchmark::Counter(
      double(kKernelBonds), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// ---- the engine ---------------------------------------------------------------------------

double resident_mib() {
  long pages_total = 0, pages_resident = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages_total, &pages_resident) != 2) pages_resident = 0;
    std::fclose(f);
  }
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

SimulationConfig cell_config(bool aggregate, std::int64_t count) {
  return parse_config_text("", "<bench>",
                           {aggregate ? "grains.kind=aggregate" : "grains.kind=sphere",
                            "cell.particles=" + std::to_string(count)});
}

ShearCell cell_of(const SimulationConfig& config) {
  return build_shear_cell(config, sample_diameters(config.psd, config.cell.particles, config.seed),
                          psd_mean_diameter(config.psd));
}

// Random velocities and spins for the gouge, as tests/engine/bonded_grains_test.cpp shakes.
void shake(Simulation& sim, double speed_m_per_s, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  ParticleStore& ps = sim.particles_for_editing();
  for (std::size_t p = 0; p < sim.cell().gouge_count; ++p) {
    ps.velocity_m_per_s[p] = Vec3{n(rng), n(rng), n(rng)} * speed_m_per_s;
    ps.angular_velocity_rad_per_s[p] = Vec3{n(rng), n(rng), n(rng)} * (speed_m_per_s / ps.radius_m[p]);
  }
}

struct Cell {
  bool aggregate = false;
  std::int64_t target = 0;
  std::int64_t grains = 0;  // cell.particles
  double build_s = 0.0;
  double resident_delta_mib = 0.0;  // resident memory after the build and warm-up, less before
  std::unique_ptr<Simulation> sim;
};

// One cell at a time (repetitions of one benchmark reuse it); an aggregate cell's grain count is
// chosen from a probe of 100 grains so that its particles come to about `target`.
Cell& cell(bool aggregate, std::int64_t target) {
  static Cell held;
  if (held.sim && held.aggregate == aggregate && held.target == target) return held;
  held.sim.reset();
  held.aggregate = aggregate;
  held.target = target;
  std::int64_t grains = target;
  if (aggregate) {
    const std::int64_t probe_grains = 100;
    const ShearCell probe = cell_of(cell_config(true, probe_grains));
    const double per_grain = static_cast<double>(probe.gouge_count) / static_cast<double>(probe_grains);
    grains = std::max<std::int64_t>(1, std::llround(static_cast<double>(target) / per_grain));
  }
  held.grains = grains;
  const double before = resident_mib();
  const auto start = std::chrono::steady_clock::now();
  const SimulationConfig config = cell_config(aggregate, grains);
  held.sim = std::make_unique<Simulation>(config, cell_of(config));
  shake(*held.sim, 0.02, 3);
  for (int s = 0; s < 20; ++s) held.sim->step();  // the first list builds, the first breaks
  held.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  held.resident_delta_mib = resident_mib() - before;
  return held;
}

// The bonds' pass alone: a copy of the engine's Bonds (remapped to the cell's slots) evaluated
// on the cell's particles, `passes` times; seconds per pass.
double time_prepare(const Simulation& sim, int passes) {
  Bonds copy = sim.bonds();
  copy.set_clock(sim.cell().box, sim.step_count(), sim.time_s());
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < passes; ++k) {
    copy.prepare(sim.cell().particles, sim.local_count(), 0);
    benchmark::DoNotOptimize(copy.last_forces().data());
    benchmark::ClobberMemory();
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / passes;
}

void cell_counters(benchmark::State& state, const Cell& c, double step_s) {
  const Simulation& sim = *c.sim;
  const auto gouge = static_cast<double>(sim.gouge_count());
  const auto bonds = static_cast<double>(sim.bonds().intact_count());
  state.counters["grains"] = static_cast<double>(c.grains);
  state.counters["particles"] = gouge;  // gouge particles (the plates' are counted below)
  state.counters["all_particles"] = static_cast<double>(sim.particle_count());
  state.counters["bonds"] = bonds;
  state.counters["pairs"] = static_cast<double>(sim.pairs().size());
  state.counters["contacts"] = static_cast<double>(sim.measure().contacts);
  state.counters["particle_steps_per_s"] = benchmark::Counter(gouge, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bond_steps_per_s"] = benchmark::Counter(bonds, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["time_per_particle_step"] =
      benchmark::Counter(gouge, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["build_s"] = c.build_s;
  state.counters["rss_delta_B_per_particle"] = c.resident_delta_mib * 1024.0 * 1024.0 / gouge;
  state.counters["peak_rss_B_per_particle"] = peak_rss_mib() * 1024.0 * 1024.0 / gouge;
  state.counters["peak_rss_MiB"] = peak_rss_mib();
  if (bonds > 0 && step_s > 0) {
    const double prepare_s = time_prepare(sim, 10);
    state.counters["prepare_ns_per_bond"] = prepare_s * 1e9 / bonds;
    state.counters["prepare_share_of_step"] = prepare_s / step_s;
  }
}

void cell_step(benchmark::State& state, bool aggregate) {
  omp_set_num_threads(1);
  Cell& c = cell(aggregate, state.range(0));
  Simulation& sim = *c.sim;
  std::int64_t steps = 0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    sim.step();
    ++steps;
  }
  const double step_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
                        static_cast<double>(std::max<std::int64_t>(steps, 1));
  cell_counters(state, c, step_s);
}

void BM_BondedCellStep(benchmark::State& state) { cell_step(state, true); }
void BM_UnbondedCellStep(benchmark::State& state) { cell_step(state, false); }

void BM_BondsPrepare(benchmark::State& state) {
  omp_set_num_threads(1);
  const Cell& c = cell(true, state.range(0));
  const Simulation& sim = *c.sim;
  Bonds copy = sim.bonds();
  copy.set_clock(sim.cell().box, sim.step_count(), sim.time_s());
  for (auto _ : state) {
    copy.prepare(sim.cell().particles, sim.local_count(), 0);
    benchmark::DoNotOptimize(copy.last_forces().data());
    benchmark::ClobberMemory();
  }
  const auto bonds = static_cast<double>(copy.list().size());
  state.counters["bonds"] = bonds;
  state.counters["time_per_bond_step"] =
      benchmark::Counter(bonds, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_BondKernel)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BondKernelReduce)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThreeAtan2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BondsPrepare)->Arg(20'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BondedCellStep)->Arg(20'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UnbondedCellStep)->Arg(20'000)->Arg(100'000)->Unit(benchmark::kMillisecond);

// As in the gouge binary (core/memory_reuse.h).
int main(int argc, char** argv) {
  gouge::keep_freed_memory_for_reuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
