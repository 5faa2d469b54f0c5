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

// The two stages of sort_contacts_by_force, for a caller that works on the buckets already
// sorted while the others are sorted: the scatter fills out in bucket order and returns the
// bucket bounds (bucket q holds out[bounds[q], bounds[q+1]); equal forces are never split
// between buckets); sort_buckets then sorts buckets first..last-1 in place.
std::vector<std::uint32_t> scatter_into_buckets(const ContactGraph& graph, ForceSortedContacts& out,
                                                int threads);
void sort_buckets(ForceSortedContacts& out, const std::vector<std::uint32_t>& bounds,
                  std::size_t first, std::size_t last, int threads);

// The order alone (the same order as sort_contacts_by_force).
std::vector<std::uint32_t> order_by_force_descending(const std::vector<double>& force_n);

}  // namespace gouge::analysis
