#pragma once
// Sizing of the analysis' large per-contact arrays. Fresh memory is paid for page by page when
// it is first written (a page fault per 4 KiB, which costs more than the sort itself on some
// virtual machines: bench/RESULTS-analysis.md); asking for transparent huge pages before the
// first write makes that one fault per 2 MiB. The contents are those of vector::resize.
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace gouge::analysis {

template <class T>
void resize_large(std::vector<T>& v, std::size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (v.capacity() < n) {
    v = std::vector<T>();
    v.reserve(n);
    constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
    const auto first = (reinterpret_cast<std::uintptr_t>(v.data()) + huge - 1) & ~(huge - 1);
    const auto last = (reinterpret_cast<std::uintptr_t>(v.data() + n)) & ~(huge - 1);
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
#endif
  v.resize(n);
}

}  // namespace gouge::analysis
