#pragma once
// When a loop gets a parallel region. Loops shorter than kParallelMinimum run on one thread:
// below it, starting a region costs more than the loop itself. And a region is only started
// when there is more than one thread to share it: a region of one thread still costs
// libgomp's barriers, a system call each (microseconds on a virtual machine, several times a
// step). The results are the same bits either way.
#include <cstddef>
#include <omp.h>

namespace gouge {

inline constexpr std::size_t kParallelMinimum = 2048;

inline bool worth_parallel(std::size_t count) { return count > kParallelMinimum && omp_get_max_threads() > 1; }

// Calls range(b0, b1) on runs of the blocks [0, blocks) that together cover them once, and
// says whether one call returned true: one run on each thread (contiguous and about equal, as
// a static schedule) when worth_parallel(count), else the whole on the calling thread.
template <class Range>
bool any_of_ranges(std::size_t blocks, std::size_t count, const Range& range) {
  if (!worth_parallel(count)) return range(std::size_t{0}, blocks);
  long long any = 0;
#pragma omp parallel reduction(| : any)
  {
    const auto team = static_cast<std::size_t>(omp_get_num_threads());
    const auto me = static_cast<std::size_t>(omp_get_thread_num());
    if (range(blocks * me / team, blocks * (me + 1) / team)) any = 1;
  }
  return any != 0;
}

}  // namespace gouge
