// The fragments of a bonded snapshot on one thread (analysis/fragments: one union-find pass
// over the intact bonds, unwrapping as it joins; the per-fragment moments and shapes), the
// size-distribution fits and the splitting/abrasion count, on the synthetic bonded lattice of
// tests/analysis/bonded_lattice.h: 100^3 = 1M particles in grains of 5^3 (8000 grains),
// 80 % or 50 % of their bonds intact (1.9M or 1.2M bonds), grains straddling the periodic seam
// (bench/RESULTS-analysis.md). (The lattice's fragment sizes are a few discrete values: the
// fits' numbers mean nothing here, only their cost.)
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "analysis/fragment_analysis.h"
#include "analysis/fragments.h"
#include "core/memory_reuse.h"
#include "../tests/analysis/bonded_lattice.h"

using namespace gouge::analysis;

namespace {

const gouge::Snapshot& lattice(double intact) {
  static const gouge::Snapshot s80 = gouge::testing::bonded_lattice(100, 5, 0.8);
  static const gouge::Snapshot s50 = gouge::testing::bonded_lattice(100, 5, 0.5);
  return intact > 0.6 ? s80 : s50;
}

void report(benchmark::State& state, const gouge::Snapshot& s, std::size_t fragments) {
  state.counters["particles"] = double(s.particles.size());
  state.counters["bonds"] = double(s.bonds.size());
  state.counters["fragments"] = double(fragments);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MiB"] = double(usage.ru_maxrss) / 1024.0;
}

// find_fragments alone; range(0): percent of bonds intact.
void BM_FindFragments(benchmark::State& state) {
  const gouge::Snapshot& s = lattice(double(state.range(0)) / 100.0);
  std::size_t fragments = 0;
  for (auto _ : state) {
    const FragmentSet set = find_fragments(s);
    fragments = set.fragments.size();
    benchmark::DoNotOptimize(set.fragments.data());
  }
  report(state, s, fragments);
}

// What `gouge analyze` does per bonded snapshot: the fragments, the fits, the breakage and the
// fragment table's text.
void BM_FragmentAnalysis(benchmark::State& state) {
  const gouge::Snapshot& s = lattice(double(state.range(0)) / 100.0);
  std::size_t fragments = 0;
  for (auto _ : state) {
    const FragmentSet set = find_fragments(s);
    const FragmentSummary summary = summarize_fragments(s, set, FragmentOptions{});
    const std::string table = fragment_table_csv(set);
    fragments = set.fragments.size();
    benchmark::DoNotOptimize(summary.fit.power_law.D);
    benchmark::DoNotOptimize(table.data());
  }
  report(state, s, fragments);
}

}  // namespace

BENCHMARK(BM_FindFragments)->Arg(80)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_FragmentAnalysis)->Arg(80)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

// As in the gouge binary (core/memory_reuse.h): an iteration reuses the memory the last freed.
int main(int argc, char** argv) {
  gouge::keep_freed_memory_for_reuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
