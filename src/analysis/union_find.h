#pragma once
// Disjoint sets over the gouge particles, for the percolation sweep: union by size, path
// halving (a one-pass form of path compression). Each root carries the cluster's size and a
// mask of the boundaries it touches.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/large_buffer.h"

namespace gouge::analysis {

inline constexpr std::uint8_t touches_top = 1;
inline constexpr std::uint8_t touches_bottom = 2;
inline constexpr std::uint8_t touches_both = touches_top | touches_bottom;

class UnionFind {
 public:
  explicit UnionFind(std::uint32_t n) {
    resize_large(m_word, n);
    std::fill(m_word.begin(), m_word.end(), root_flag | 1);
  }
  std::uint32_t find(std::uint32_t x) {
    std::uint64_t w = m_word[x];
    while (!(w & root_flag)) {
      const auto parent = std::uint32_t(w);
      const std::uint64_t up = m_word[parent];
      if (up & root_flag) return parent;
      m_word[x] = up;  // halving: x now points at its grandparent
      x = std::uint32_t(up);
      w = m_word[x];
    }
    return x;
  }
  // Joins the roots ra != rb; returns the new root. Sizes add, masks combine.
  std::uint32_t join_roots(std::uint32_t ra, std::uint32_t rb) {
    if (size(ra) < size(rb)) std::swap(ra, rb);
    const std::uint64_t merged = (m_word[ra] | (m_word[rb] & mask_bits)) + size(rb);
    m_word[rb] = ra;
    m_word[ra] = merged;
    return ra;
  }
  std::uint32_t size(std::uint32_t root) const { return std::uint32_t(m_word[root]); }
  std::uint8_t mask(std::uint32_t root) const { return std::uint8_t(m_word[root] >> 32) & touches_both; }
  void add_mask(std::uint32_t root, std::uint8_t bits) { m_word[root] |= std::uint64_t(bits) << 32; }
  // A hint that x will be looked up soon.
  void prefetch(std::uint32_t x) const { __builtin_prefetch(&m_word[x]); }
  // The same for x's parent, once x itself has been fetched.
  void prefetch_parent(std::uint32_t x) const {
    if (!(m_word[x] & root_flag)) __builtin_prefetch(&m_word[std::uint32_t(m_word[x])]);
  }

 private:
  // One 64-bit word per particle, so that a step of a find touches one cache line: a root holds
  // root_flag | mask << 32 | size, any other particle its parent.
  static constexpr std::uint64_t root_flag = std::uint64_t(1) << 63;
  static constexpr std::uint64_t mask_bits = std::uint64_t(touches_both) << 32;
  std::vector<std::uint64_t> m_word;
};

}  // namespace gouge::analysis
