#include "analysis/force_adjacency.h"

#include <algorithm>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/large_buffer.h"

namespace gouge::analysis {

ForceAdjacency force_adjacency(const ContactGraph& g, const ForceSortedContacts& sorted,
                               std::uint32_t contacts) {
  ForceAdjacency out;
  assign_large(out.start, std::size_t(g.n_nodes) + 1, 0u);
  const std::uint32_t* node_a = sorted.node_a.data();
  const std::uint32_t* node_b = sorted.node_b.data();
  for (std::uint32_t k = 0; k < contacts; ++k) {
    if (is_boundary_end(node_b[k])) continue;
    ++out.start[node_a[k] + 1];
    ++out.start[node_b[k] + 1];
  }
  std::uint64_t steps = 0;
  for (std::uint32_t v = 0; v < g.n_nodes; ++v) steps += out.start[v + 1];
  if (steps > std::numeric_limits<std::uint32_t>::max())
    throw Error("force_adjacency: " + std::to_string(steps / 2) +
                " network edges, more than this adjacency holds (2^31)");
  for (std::uint32_t v = 0; v < g.n_nodes; ++v) out.start[v + 1] += out.start[v];
  // Filled in rank order, so each node's steps come out in ascending rank.
  std::vector<std::uint32_t> fill;
  resize_large(fill, g.n_nodes);
  std::copy(out.start.begin(), out.start.end() - 1, fill.begin());
  resize_large(out.steps, out.start.back());
  for (std::uint32_t k = 0; k < contacts; ++k) {
    const std::uint32_t a = node_a[k], b = node_b[k];
    if (is_boundary_end(b)) continue;
    out.steps[fill[a]++] = {b, k, sorted.order[k], true};
    out.steps[fill[b]++] = {a, k, sorted.order[k], false};
  }
  return out;
}

}  // namespace gouge::analysis
