#pragma once
// Disjoint sets that also know where each element sits relative to its set's root: every
// element keeps its displacement from its parent, and a find adds them up on the way. Joining
// two elements with the vector between them then places whole sets relative to each other, so
// one pass over the bonds of a fragment unwraps it across periodic sides (fragments.cpp).
// Union by size, path halving (each halving step folds the parent's displacement in).
#include <cstdint>
#include <utility>
#include <vector>

#include "core/large_buffer.h"
#include "core/vec3.h"

namespace gouge::analysis {

class OffsetUnionFind {
 public:
  explicit OffsetUnionFind(std::uint32_t n) {
    resize_large(m_node, n);
    for (std::uint32_t k = 0; k < n; ++k) m_node[k] = {k, 1, {}};
  }
  // The root of x, with x's position minus the root's in `offset`.
  std::uint32_t find(std::uint32_t x, Vec3& offset) {
    offset = {};
    while (m_node[x].parent != x) {
      Node& node = m_node[x];
      const Node& up = m_node[node.parent];
      if (up.parent != node.parent) {  // halving: x now points at its grandparent
        node.offset += up.offset;
        node.parent = up.parent;
      }
      offset += node.offset;
      x = node.parent;
    }
    return x;
  }
  // Joins the sets of a and b, b sitting at a + d. Returns false when they were one set already.
  bool join(std::uint32_t a, std::uint32_t b, const Vec3& d) {
    Vec3 oa, ob;
    std::uint32_t ra = find(a, oa), rb = find(b, ob);
    if (ra == rb) return false;
    Vec3 rb_from_ra = oa + d - ob;  // root b's position minus root a's
    if (m_node[ra].size < m_node[rb].size) {
      std::swap(ra, rb);
      rb_from_ra = -rb_from_ra;
    }
    m_node[rb].parent = ra;
    m_node[rb].offset = rb_from_ra;
    m_node[ra].size += m_node[rb].size;
    return true;
  }
  std::uint32_t size(std::uint32_t root) const { return m_node[root].size; }
  void prefetch(std::uint32_t x) const { __builtin_prefetch(&m_node[x]); }

 private:
  struct Node {
    std::uint32_t parent, size;  // size: of the set, at its root
    Vec3 offset;                 // position minus the parent's
  };
  std::vector<Node> m_node;
};

}  // namespace gouge::analysis
