#pragma once
// Which gouge series `gouge bench` measures (OpenMP threads of one process, MPI ranks of one
// thread each) and at which rank counts the peers run, from --threads and --ranks.
#include <vector>

namespace gouge::bench {

struct WorkerCounts {
  std::vector<int> gouge_threads;  // one gouge series per count: one process, N threads
  std::vector<int> gouge_ranks;    // one gouge series per count: mpirun -np N, 1 thread each
  std::vector<int> peer_ranks;     // every count of either list, ascending, once
};

// --ranks alone measures ranks only; --threads (given or default) alone threads only; both
// given, both. Throws Error naming the option for an empty list or a count below 1.
WorkerCounts worker_counts(const std::vector<int>& threads, bool threads_given,
                           const std::vector<int>& ranks);

}  // namespace gouge::bench
