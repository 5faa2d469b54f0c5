// The analysis of one snapshot file stage by stage, as `gouge analyze` runs it on one thread:
// reading the HDF5 file, the contact graph, sort + sweep, the labelling at the named
// thresholds, the spanning clusters' geometry and (at 1Fc) paths, the orientation, the two JSON
// outputs. For the million-grain snapshot of bench/make_lattice_snapshot.py
// (bench/RESULTS-analysis.md):
//   bench_snapshot_analysis SNAPSHOT.h5 [repeats]
// prints each stage's median wall and CPU time over the repeats (CPU: this thread's, page faults
// and file reads included; on a shared machine the steadier of the two), the totals and the
// process's peak RSS.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "analysis/analysis_json.h"
#include "analysis/snapshot_analysis.h"
#include "core/memory_reuse.h"
#include "io/snapshot_hdf5.h"

using namespace gouge;
using namespace gouge::analysis;

namespace {

using Clock = std::chrono::steady_clock;

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

class StageTimes {
 public:
  template <class F>
  auto time(const std::string& stage, F&& run) {
    const auto wall0 = Clock::now();
    const double cpu0 = thread_cpu_s();
    auto result = run();
    m_cpu[stage].push_back(thread_cpu_s() - cpu0);
    m_wall[stage].push_back(std::chrono::duration<double>(Clock::now() - wall0).count());
    if (std::find(m_stages.begin(), m_stages.end(), stage) == m_stages.end()) m_stages.push_back(stage);
    return result;
  }
  void print() const {
    double wall = 0.0, cpu = 0.0;
    std::printf("%-28s %12s %12s\n", "stage", "wall", "CPU");
    for (const auto& stage : m_stages) {
      const double w = median(m_wall.at(stage)), c = median(m_cpu.at(stage));
      wall += w;
      cpu += c;
      std::printf("%-28s %9.2f ms %9.2f ms\n", stage.c_str(), 1e3 * w, 1e3 * c);
    }
    std::printf("%-28s %9.1f ms %9.1f ms (sums of the medians)\n", "total", 1e3 * wall, 1e3 * cpu);
  }

 private:
  std::vector<std::string> m_stages;
  std::map<std::string, std::vector<double>> m_wall, m_cpu;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SNAPSHOT.h5 [repeats]\n", argv[0]);
    return 2;
  }
  keep_freed_memory_for_reuse();
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const AnalysisOptions options;
  StageTimes times;
  std::size_t contacts = 0, particles = 0;
  for (int r = 0; r < repeats; ++r) {
    const Snapshot s = times.time("read HDF5", [&] { return read_snapshot_hdf5(argv[1], SnapshotContent::analysis); });
    {  // analyze_snapshot's stages one by one
      const ContactGraph g = times.time("  contact graph", [&] { return build_contact_graph(s); });
      ForceSortedContacts sorted;
      const PercolationSweep sweep =
          times.time("  sort + sweep", [&] { return sort_and_sweep(g, sorted, 1); });
      const ForceStatistics f =
          times.time("  force statistics", [&] { return force_statistics(g, sorted.order); });
      times.time("  orientation", [&] {
        return contact_orientation(g, f.F_mean, s.shear_axis, s.normal_axis);
      });
      std::vector<double> levels;
      for (const auto& spec : options.thresholds)
        if (auto F_t = spec.resolve(sweep.F_c, f.F_max, f.F_mean)) levels.push_back(*F_t);
      const auto sets = times.time("  labels at the thresholds", [&] {
        return clusters_at_thresholds(g, sorted, levels);
      });
      const ForceAdjacency adjacency = times.time("  force adjacency", [&] {
        std::uint32_t walked = 0;
        for (const auto& set : sets) walked = std::max(walked, set.network_contacts);
        return force_adjacency(g, sorted, walked);
      });
      times.time("  spanning geometry", [&] {
        std::size_t n = 0;
        for (const auto& set : sets) n += spanning_cluster_geometry(s, g, adjacency, set).size();
        return n;
      });
      // Chain length and backbone of the clusters at 1Fc (levels[0]: 1Fc is first).
      times.time("  spanning paths (1Fc)", [&] {
        return sets.empty() ? std::size_t(0) : spanning_cluster_paths(g, sorted, sets[0]).size();
      });
    }
    SnapshotAnalysis a = times.time("analyze_snapshot (all)", [&] { return analyze_snapshot(s, options); });
    const std::string line = times.time("snapshot_json", [&] {
      return snapshot_json(a, std::nullopt, argv[1]).dump();
    });
    const std::string network = times.time("network_json", [&] {
      return network_json(s, a, 200000);
    });
    contacts = a.graph.size();
    particles = s.particles.size();
    const SpanningPaths* paths = kp1_spanning_paths(a);
    std::printf("repeat %d: F_c %.17g, K+1 %u, chain length %u, backbone %u, %zu + %zu bytes of JSON\n",
                r, a.sweep.F_c, a.sweep.K_plus_1(), paths ? paths->chain_length : 0u,
                paths ? paths->backbone : 0u, line.size(), network.size());
  }
  std::printf("%zu particles, %zu force contacts, median of %d\n", particles, contacts, repeats);
  times.print();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak RSS %.0f MiB (%.0f bytes per force contact)\n", double(usage.ru_maxrss) / 1024.0,
              double(usage.ru_maxrss) * 1024.0 / double(std::max<std::size_t>(contacts, 1)));
}
