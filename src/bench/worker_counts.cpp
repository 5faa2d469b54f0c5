#include "bench/worker_counts.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"

namespace gouge::bench {

namespace {

void check_counts(const std::vector<int>& counts, const char* option, const char* what) {
  for (int n : counts)
    if (n < 1) throw Error(fmt::format("{}: {} is not a {} count (give counts >= 1, e.g. 1,2)", option, n, what));
}

}  // namespace

WorkerCounts worker_counts(const std::vector<int>& threads, bool threads_given,
                           const std::vector<int>& ranks) {
  WorkerCounts c;
  if (threads_given || ranks.empty()) c.gouge_threads = threads;
  c.gouge_ranks = ranks;
  if (c.gouge_threads.empty() && c.gouge_ranks.empty())
    throw Error("--threads needs at least one count, e.g. --threads 1,2 (or --ranks 1,2)");
  check_counts(c.gouge_threads, "--threads", "thread");
  check_counts(c.gouge_ranks, "--ranks", "rank");
  c.peer_ranks = c.gouge_threads;
  c.peer_ranks.insert(c.peer_ranks.end(), c.gouge_ranks.begin(), c.gouge_ranks.end());
  std::sort(c.peer_ranks.begin(), c.peer_ranks.end());
  c.peer_ranks.erase(std::unique(c.peer_ranks.begin(), c.peer_ranks.end()), c.peer_ranks.end());
  return c;
}

}  // namespace gouge::bench
