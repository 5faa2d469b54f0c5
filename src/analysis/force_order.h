#pragma once
// The order in which the percolation sweep adds contacts: strongest first.
#include <bit>
#include <cstdint>
#include <vector>

#include "analysis/contact_graph.h"

namespace gouge::analysis {

// A force contact's sort key: ascending key = descending F (the complemented IEEE bits, sign
// cleared so that +0.0 and -0.0 tie). Equal keys <=> equal F, for F finite and >= 0.
inline std::uint64_t descending_force_key(double F) {
  return ~(std::bit_cast<std::uint64_t>(F) & ~(std::uint64_t(1) << 63));
}

// The graph's force contacts strongest first, with what the sweep reads of each one laid out
// in that order, so that the sweep reads memory in sequence.
struct ForceSortedContacts {
  std::vector<std::uint32_t> order;   // graph contact indices; equal F keep ascending index
  std::vector<std::uint64_t> key;     // descending_force_key(F) of order[k]
  std::vector<std::uint32_t> node_a;  // graph.node_a[order[k]]
  std::vector<std::uint32_t> node_b;  // graph.node_b[order[k]]
  std::size_t size() const { return order.size(); }
};

// Exact and stable (no two distinct forces are merged; equal F by ascending index). F must be
// finite and >= 0. One bucketing pass over the whole array by the key's leading bits (buckets
// of a few thousand contacts), then an LSD radix sort of each bucket while it is in cache.
// threads: OpenMP threads for the sort (the result is the same for any number).
ForceSortedContacts sort_contacts_by_force(const ContactGraph& graph, int threads = 1);

// The order alone (the same order as sort_contacts_by_force).
std::vector<std::uint32_t> order_by_force_descending(const std::vector<double>& force_n);

}  // namespace gouge::analysis
