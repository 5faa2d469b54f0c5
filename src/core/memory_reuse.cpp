#include "core/memory_reuse.h"

#include <cstdint>
#include <cstdlib>  // defines __GLIBC__ where the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

#if defined(__GLIBC__)
extern char end;  // the end of the program's data: the main heap lies above it
#endif

namespace gouge {

namespace {

#if defined(__GLIBC__)
std::uintptr_t heap_low = 0;  // the heap's end when keep_freed_memory_for_reuse was called
#endif

}  // namespace

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);  // glibc's largest (HEAP_MAX / 2 on 64 bits)
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
  // The heap grows 64 MiB at a time, so that most of what a snapshot will use is already there
  // (and advised for huge pages) when the next one starts.
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);
  heap_low = reinterpret_cast<std::uintptr_t>(sbrk(0));
#endif
}

void advise_huge_pages_in_heap() {
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  if (heap_low == 0) return;
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  const auto advise = [&](std::uintptr_t low, std::uintptr_t high) {
    low = (low + huge - 1) & ~(huge - 1);
    high &= ~(huge - 1);
    if (high > low) madvise(reinterpret_cast<void*>(low), high - low, MADV_HUGEPAGE);
  };
  // Which heap this thread allocates from: the main one (between the program's end and the
  // break), or a thread arena, which glibc maps as one 64 MiB block aligned to 64 MiB.
  void* probe = std::malloc(1);
  const auto at = reinterpret_cast<std::uintptr_t>(probe);
  std::free(probe);
  const auto brk_now = reinterpret_cast<std::uintptr_t>(sbrk(0));
  if (at > reinterpret_cast<std::uintptr_t>(&end) && at < brk_now) {
    advise(heap_low, brk_now);
  } else {
    constexpr std::uintptr_t arena = std::uintptr_t(64) << 20;
    const std::uintptr_t base = at & ~(arena - 1);
    advise(base, base + arena);
  }
#endif
}

}  // namespace gouge
