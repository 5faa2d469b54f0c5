// The percolation sweep (sort + union-find pass) against a plain bisection-plus-BFS search of
// F_c and against the slow path of the sweep, on the synthetic lattice networks of
// tests/analysis/lattice_network.h.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "analysis/contact_graph.h"
#include "analysis/force_order.h"
#include "analysis/percolation_sweep.h"
#include "core/memory_reuse.h"
#include "../tests/analysis/lattice_network.h"
#include "../tests/analysis/reference_sweep.h"

using namespace gouge::analysis;

namespace {

const ContactGraph& network(std::size_t contacts) {
  static std::map<std::size_t, ContactGraph> cache;
  auto it = cache.find(contacts);
  if (it == cache.end()) it = cache.emplace(contacts, gouge::testing::lattice_network(contacts)).first;
  return it->second;
}

void report(benchmark::State& state, const ContactGraph& g, double F_c) {
  state.counters["contacts"] = double(g.size());
  state.counters["contacts_per_s"] =
      benchmark::Counter(double(g.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["F_c"] = F_c;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MiB"] = double(usage.ru_maxrss) / 1024.0;
}

// The production path: radix order + one union-find pass (curve and events recorded);
// range(1): threads (2: the pass runs beside the sort of the buckets it has not reached).
void BM_Sweep(benchmark::State& state) {
  const ContactGraph& g = network(std::size_t(state.range(0)));
  double F_c = NAN;
  for (auto _ : state) {
    ForceSortedContacts sorted;
    const PercolationSweep sweep = sort_and_sweep(g, sorted, int(state.range(1)));
    F_c = sweep.F_c;
    benchmark::DoNotOptimize(sweep.curve.data());
  }
  report(state, g, F_c);
}

// The sweep alone, on contacts already sorted.
void BM_SweepOnly(benchmark::State& state) {
  const ContactGraph& g = network(std::size_t(state.range(0)));
  const ForceSortedContacts sorted = sort_contacts_by_force(g);
  double F_c = NAN;
  for (auto _ : state) {
    const PercolationSweep sweep = percolation_sweep(g, sorted);
    F_c = sweep.F_c;
    benchmark::DoNotOptimize(sweep.curve.data());
  }
  report(state, g, F_c);
}

// The slow path (stable comparison sort, plain union-find through the order) once, and whether
// the production path gives the same bits in every output (agrees = 1).
void BM_SlowPathAgreement(benchmark::State& state) {
  const ContactGraph& g = network(std::size_t(state.range(0)));
  bool agrees = false;
  for (auto _ : state) {
    const PercolationSweep slow = gouge::testing::reference_sweep(g);
    ForceSortedContacts one, two;
    agrees = gouge::testing::same_sweep(slow, sort_and_sweep(g, one, 1)) &&
             gouge::testing::same_sweep(slow, sort_and_sweep(g, two, 2));
  }
  report(state, g, NAN);
  state.counters["agrees"] = agrees ? 1.0 : 0.0;
}

void BM_OrderOnly(benchmark::State& state) {
  const ContactGraph& g = network(std::size_t(state.range(0)));
  for (auto _ : state) {
    auto sorted = sort_contacts_by_force(g);
    benchmark::DoNotOptimize(sorted.order.data());
  }
  report(state, g, NAN);
}

// The plain way: bisection on the sorted distinct forces, a BFS over the network at each probe.
bool spans_at(const ContactGraph& g, double F_t, std::vector<std::uint32_t>& start,
              std::vector<std::uint32_t>& adjacent, std::vector<std::uint8_t>& touch,
              std::vector<std::uint8_t>& seen, std::vector<std::uint32_t>& queue) {
  std::fill(start.begin(), start.end(), 0);
  std::fill(touch.begin(), touch.end(), 0);
  std::fill(seen.begin(), seen.end(), 0);
  for (std::size_t c = 0; c < g.size(); ++c) {
    if (g.force_n[c] < F_t) continue;
    if (is_boundary_end(g.node_b[c])) {
      touch[g.node_a[c]] |= g.node_b[c] == top_boundary ? 1 : 2;
    } else {
      ++start[g.node_a[c] + 1];
      ++start[g.node_b[c] + 1];
    }
  }
  for (std::size_t v = 0; v < g.n_nodes; ++v) start[v + 1] += start[v];
  adjacent.resize(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t c = 0; c < g.size(); ++c) {
    if (g.force_n[c] < F_t || is_boundary_end(g.node_b[c])) continue;
    adjacent[fill[g.node_a[c]]++] = g.node_b[c];
    adjacent[fill[g.node_b[c]]++] = g.node_a[c];
  }
  for (std::uint32_t v = 0; v < g.n_nodes; ++v) {
    if (seen[v] || !(touch[v] & 2)) continue;  // start from the bottom
    queue.assign(1, v);
    seen[v] = 1;
    for (std::size_t h = 0; h < queue.size(); ++h) {
      const std::uint32_t u = queue[h];
      if (touch[u] & 1) return true;
      for (std::uint32_t q = start[u]; q < start[u + 1]; ++q)
        if (!seen[adjacent[q]]) { seen[adjacent[q]] = 1; queue.push_back(adjacent[q]); }
    }
  }
  return false;
}

void BM_BisectionBfs(benchmark::State& state) {
  const ContactGraph& g = network(std::size_t(state.range(0)));
  double F_c = NAN;
  for (auto _ : state) {
    std::vector<double> distinct(g.force_n);
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    std::vector<std::uint32_t> start(g.n_nodes + 1), adjacent, queue;
    std::vector<std::uint8_t> touch(g.n_nodes), seen(g.n_nodes);
    // The largest index whose force spans (spanning is monotone in F_t).
    std::size_t lo = 0, hi = distinct.size();  // distinct[lo] spans (all contacts), hi does not
    if (!spans_at(g, distinct[0], start, adjacent, touch, seen, queue)) { F_c = NAN; continue; }
    while (hi - lo > 1) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (spans_at(g, distinct[mid], start, adjacent, touch, seen, queue)) lo = mid;
      else hi = mid;
    }
    F_c = distinct[lo];
  }
  report(state, g, F_c);
}

}  // namespace

BENCHMARK(BM_Sweep)->Args({1'000'000, 1})->Args({10'000'000, 1})->Args({1'000'000, 2})->Args({10'000'000, 2})->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_SweepOnly)->Arg(1'000'000)->Arg(10'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OrderOnly)->Arg(1'000'000)->Arg(10'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BisectionBfs)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK(BM_SlowPathAgreement)->Arg(10'000'000)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// As in the gouge binary (core/memory_reuse.h): an iteration reuses the memory the last freed.
int main(int argc, char** argv) {
  gouge::keep_freed_memory_for_reuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
