#pragma once
// Sizing of large arrays (the analysis' per-contact arrays, a snapshot's datasets). Fresh
// memory is paid for page by page when it is first written (a page fault per 4 KiB, which
// costs more than the work itself on some virtual machines: bench/RESULTS-analysis.md); asking
// for transparent huge pages before the first write makes that one fault per 2 MiB. The
// contents are those of vector::reserve, vector::resize and vector::assign; release_memory
// frees.
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace gouge {

template <class T>
void reserve_large(std::vector<T>& v, std::size_t n) {
  if (v.capacity() >= n) return;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  std::vector<T> fresh;
  fresh.reserve(n);
  fresh.insert(fresh.end(), v.begin(), v.end());  // nothing is written to the new pages yet
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  const auto first = (reinterpret_cast<std::uintptr_t>(fresh.data() + fresh.size()) + huge - 1) & ~(huge - 1);
  const auto last = (reinterpret_cast<std::uintptr_t>(fresh.data() + n)) & ~(huge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  v = std::move(fresh);
#else
  v.reserve(n);
#endif
}

template <class T>
void resize_large(std::vector<T>& v, std::size_t n) {
  reserve_large(v, n);
  v.resize(n);
}

template <class T>
void assign_large(std::vector<T>& v, std::size_t n, const T& value) {
  v.clear();
  reserve_large(v, n);
  v.assign(n, value);
}

// Gives v's memory back. (`v = {}` only clears: it picks the initializer-list assignment, which
// keeps the capacity.)
template <class T>
void release_memory(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

}  // namespace gouge
