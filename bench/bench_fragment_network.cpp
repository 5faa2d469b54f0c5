// The force network of breakable grains at the other levels (analysis/network_level: the
// particles with their bonds as edges, the fragments as nodes) against the contacts' analysis
// alone, on one thread, on the bonded lattice of tests/analysis/bonded_lattice.h (100^3 = 1M
// particles in grains of 5^3, 80 % or 50 % of their bonds intact) given a contact between every
// two lattice neighbours that are not bonded (as the engine keeps none between bonded
// particles) and between the bottom and top layers and their walls, forces drawn from an
// exponential distribution in directions near the branch (bench/RESULTS-analysis.md).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <random>

#include "analysis/fragment_network.h"
#include "analysis/network_level.h"
#include "core/memory_reuse.h"
#include "../tests/analysis/bonded_lattice.h"

using namespace gouge::analysis;

namespace {

constexpr std::uint32_t L = 100;

gouge::Snapshot with_contacts(double intact) {
  gouge::Snapshot s = gouge::testing::bonded_lattice(L, 5, intact);
  std::vector<std::uint8_t> bonded(std::size_t(L) * L * L * 3, 0);  // by particle and +x/+y/+z
  const auto index = [](std::uint32_t x, std::uint32_t y, std::uint32_t z) { return (std::size_t(z) * L + y) * L + x; };
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    const auto i = std::size_t(s.bonds.id_i[k]), j = std::size_t(s.bonds.id_j[k]);
    const std::size_t d = j - i;
    const std::size_t axis = d == 1 || d == L - 1 ? 0 : d == L || d == std::size_t(L) * (L - 1) ? 1 : 2;
    // The bond from the particle whose +axis neighbour the other is.
    const std::size_t from = (axis == 0 && d == L - 1) || (axis == 1 && d != L) ? j : i;
    bonded[3 * from + axis] = 1;
  }
  std::mt19937_64 rng(3);
  std::exponential_distribution<double> force(1.0);
  std::uniform_real_distribution<double> tilt(-0.3, 0.3);
  auto& c = s.contacts;
  const auto add = [&](std::int64_t i, std::int64_t j, gouge::Vec3 branch) {
    const gouge::Vec3 direction = branch + gouge::Vec3{tilt(rng), tilt(rng), tilt(rng)};
    const gouge::Vec3 f = force(rng) * direction / norm(direction);
    c.id_i.push_back(i);
    c.id_j.push_back(j);
    c.force_normal_n.push_back(0.8 * f);
    c.force_tangential_n.push_back(0.2 * f);
    c.branch_m.push_back(branch);
  };
  for (std::uint32_t z = 0; z < L; ++z)
    for (std::uint32_t y = 0; y < L; ++y)
      for (std::uint32_t x = 0; x < L; ++x) {
        const std::size_t p = index(x, y, z);
        if (!bonded[3 * p + 0]) add(std::int64_t(p), std::int64_t(index((x + 1) % L, y, z)), {1, 0, 0});
        if (!bonded[3 * p + 1]) add(std::int64_t(p), std::int64_t(index(x, (y + 1) % L, z)), {0, 1, 0});
        if (z + 1 < L && !bonded[3 * p + 2]) add(std::int64_t(p), std::int64_t(index(x, y, z + 1)), {0, 0, 1});
        if (z == 0) add(std::int64_t(p), gouge::wall_id::bottom, {0, 0, -1});
        if (z + 1 == L) add(std::int64_t(p), gouge::wall_id::top, {0, 0, 1});
      }
  s.bonds.force_on_i_n.resize(s.bonds.size());
  for (auto& f : s.bonds.force_on_i_n) f = {tilt(rng), tilt(rng), force(rng)};
  return s;
}

const gouge::Snapshot& lattice(std::int64_t percent) {
  static const gouge::Snapshot s80 = with_contacts(0.8);
  static const gouge::Snapshot s50 = with_contacts(0.5);
  return percent > 60 ? s80 : s50;
}

void report(benchmark::State& state, const gouge::Snapshot& s) {
  state.counters["contacts"] = double(s.contacts.size());
  state.counters["bonds"] = double(s.bonds.size());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MiB"] = double(usage.ru_maxrss) / 1024.0;
}

// range(0): percent of bonds intact; range(1): the level (0 contacts, 1 particles, 2 fragments).
void BM_NetworkLevel(benchmark::State& state) {
  const gouge::Snapshot& s = lattice(state.range(0));
  const auto level = NetworkLevel(state.range(1));
  std::uint64_t kp1 = 0;
  for (auto _ : state) {
    const NetworkLevelAnalysis a = analyze_network_level(s, level, AnalysisOptions{});
    kp1 = a.K_plus_1_particles;
    benchmark::DoNotOptimize(a.analysis.sweep.F_c);
  }
  state.counters["K_plus_1_particles"] = double(kp1);
  report(state, s);
}

// The fragment level's own part: the snapshot of fragments from the fragments already found.
void BM_FragmentNetworkOnly(benchmark::State& state) {
  const gouge::Snapshot& s = lattice(state.range(0));
  const FragmentSet set = find_fragments(s);
  for (auto _ : state) {
    const FragmentNetwork n = fragment_network(s, set);
    benchmark::DoNotOptimize(n.snapshot.contacts.id_i.data());
    state.counters["edges"] = double(n.snapshot.contacts.size());
  }
  report(state, s);
}

}  // namespace

BENCHMARK(BM_NetworkLevel)->ArgsProduct({{80, 50}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_FragmentNetworkOnly)->Arg(80)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

// As in the gouge binary (core/memory_reuse.h): an iteration reuses the memory the last freed.
int main(int argc, char** argv) {
  gouge::keep_freed_memory_for_reuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
