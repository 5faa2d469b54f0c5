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

// Runs block(b) for every b in [0, blocks) and says whether one of them returned true: on the
// threads (each a contiguous run, as a static schedule) when worth_parallel(count).
template <class Block>
[[gnu::always_inline]] inline bool any_of_blocks(std::size_t blocks, std::size_t count, const Block& block) {
  if (!worth_parallel(count)) {
    bool any = false;
    for (std::size_t b = 0; b < blocks; ++b) any |= block(b);
    return any;
  }
  long long any = 0;
#pragma omp parallel for schedule(static) reduction(| : any)
  for (std::size_t b = 0; b < blocks; ++b)
    if (block(b)) any = 1;
  return any != 0;
}

}  // namespace gouge
