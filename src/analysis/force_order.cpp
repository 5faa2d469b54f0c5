#include "analysis/force_order.h"

#include <algorithm>
#include <array>
#include <omp.h>

#include "core/large_buffer.h"

namespace gouge::analysis {

namespace {

// One contact while it is being sorted.
struct Record {
  std::uint64_t key;
  std::uint32_t index, a, b;
};

// The sorted arrays seen as records; a and b are null when only the order is wanted.
struct Columns {
  explicit Columns(ForceSortedContacts& s)
      : key(s.key.data()), index(s.order.data()),
        a(s.node_a.empty() ? nullptr : s.node_a.data()),
        b(s.node_b.empty() ? nullptr : s.node_b.data()) {}
  std::uint64_t* key;
  std::uint32_t* index;
  std::uint32_t* a;
  std::uint32_t* b;
  Record get(std::size_t k) const { return {key[k], index[k], a ? a[k] : 0u, a ? b[k] : 0u}; }
  void set(std::size_t k, const Record& r) const {
    key[k] = r.key;
    index[k] = r.index;
    if (a) {
      a[k] = r.a;
      b[k] = r.b;
    }
  }
};

// Bins of the bucketing pass: the top bin_bits of (key - smallest key).
constexpr int bin_bits = 16;
// Buckets join consecutive bins up to this many contacts: small enough that a bucket and its
// scratch copy stay in the L2 cache while it is sorted.
constexpr std::size_t bucket_contacts = 8192;

// Stable LSD radix sort of col[begin, begin + n) by key, one byte per pass, skipping the passes
// in which every key has the same byte: copied into one scratch buffer, passes between the two,
// copied back.
void sort_bucket(const Columns& col, std::size_t begin, std::size_t n,
                 std::vector<Record>& scratch, std::vector<Record>& scratch2) {
  if (n < 2) return;
  if (scratch.size() < n) {
    scratch.resize(n);
    scratch2.resize(n);
  }
  std::array<std::array<std::uint32_t, 256>, 8> histogram{};
  for (std::size_t k = 0; k < n; ++k) {
    scratch[k] = col.get(begin + k);
    const std::uint64_t x = scratch[k].key;
    for (int pass = 0; pass < 8; ++pass) ++histogram[pass][(x >> (8 * pass)) & 0xFF];
  }
  Record* from = scratch.data();
  Record* to = scratch2.data();
  for (int pass = 0; pass < 8; ++pass) {
    auto& h = histogram[pass];
    const int shift = 8 * pass;
    if (h[(from[0].key >> shift) & 0xFF] == n) continue;
    std::uint32_t sum = 0;
    for (auto& count : h) {
      const std::uint32_t c = count;
      count = sum;
      sum += c;
    }
    for (std::size_t k = 0; k < n; ++k) to[h[(from[k].key >> shift) & 0xFF]++] = from[k];
    std::swap(from, to);
  }
  for (std::size_t k = 0; k < n; ++k) col.set(begin + k, from[k]);
}

// Scatters contacts 0..n-1 into buckets of consecutive key ranges (ascending index within a
// bucket); returns the bucket bounds. With several threads, each scatters a contiguous block of
// contacts to its own offsets within each bucket, so that the result does not depend on the
// thread count.
std::vector<std::uint32_t> scatter(const std::vector<double>& force_n, const std::uint32_t* node_a,
                                   const std::uint32_t* node_b, const Columns& col, int threads) {
  const std::size_t n = force_n.size();
  if (n == 0) return {0};
  threads = int(std::clamp<std::size_t>(n / 65536, 1, std::size_t(std::max(threads, 1))));
  std::uint64_t lo = ~std::uint64_t(0), hi = 0;
#pragma omp parallel for num_threads(threads) reduction(min : lo) reduction(max : hi)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t key = descending_force_key(force_n[k]);
    lo = std::min(lo, key);
    hi = std::max(hi, key);
  }
  const int width = std::bit_width(hi - lo);
  const int shift = width > bin_bits ? width - bin_bits : 0;
  const std::size_t bins = std::size_t(1) << bin_bits;
  const auto bin = [&](std::uint64_t key) { return std::size_t((key - lo) >> shift); };
  const auto block_begin = [&](int t) { return n * std::size_t(t) / std::size_t(threads); };
  std::vector<std::vector<std::uint32_t>> count(static_cast<std::size_t>(threads));  // [thread][bin]
  // Blocks are dealt to the threads the runtime gives (fewer when nested in another region).
#pragma omp parallel num_threads(threads)
  for (int t = omp_get_thread_num(); t < threads; t += omp_get_num_threads()) {
    auto& c = count[std::size_t(t)];
    c.assign(bins, 0);
    for (std::size_t k = block_begin(t); k < block_begin(t + 1); ++k)
      ++c[bin(descending_force_key(force_n[k]))];
  }

  // A bin heavier than bucket_contacts is a bucket alone (sorted all the same, just slower).
  std::vector<std::uint16_t> bucket_of_bin(bins);  // at most 2^16 buckets
  std::vector<std::uint32_t> bucket_start{0};
  std::size_t filled = 0, in_bucket = 0;
  for (std::size_t b = 0; b < bins; ++b) {
    std::size_t in_bin = 0;
    for (const auto& c : count) in_bin += c[b];
    if (in_bucket > 0 && in_bucket + in_bin > bucket_contacts) {
      bucket_start.push_back(std::uint32_t(filled));
      in_bucket = 0;
    }
    bucket_of_bin[b] = std::uint16_t(bucket_start.size() - 1);
    in_bucket += in_bin;
    filled += in_bin;
  }
  bucket_start.push_back(std::uint32_t(n));

  // next[t][q]: where thread t writes its next contact of bucket q.
  std::vector<std::vector<std::uint32_t>> next(static_cast<std::size_t>(threads));
  std::vector<std::uint32_t> offset(bucket_start.begin(), bucket_start.end() - 1);
  for (int t = 0; t < threads; ++t) {
    next[std::size_t(t)] = offset;
    for (std::size_t b = 0; b < bins; ++b) offset[bucket_of_bin[b]] += count[std::size_t(t)][b];
  }
#pragma omp parallel num_threads(threads)
  for (int t = omp_get_thread_num(); t < threads; t += omp_get_num_threads()) {
    auto& at = next[std::size_t(t)];
    for (std::size_t k = block_begin(t); k < block_begin(t + 1); ++k) {
      const std::uint64_t key = descending_force_key(force_n[k]);
      const std::uint32_t slot = at[bucket_of_bin[bin(key)]]++;
      col.set(slot, {key, std::uint32_t(k), node_a ? node_a[k] : 0u, node_a ? node_b[k] : 0u});
    }
  }
  return bucket_start;
}

}  // namespace

std::vector<std::uint32_t> scatter_into_buckets(const ContactGraph& g, ForceSortedContacts& out,
                                                int threads) {
  const std::size_t n = g.size();
  resize_large(out.order, n);
  resize_large(out.key, n);
  resize_large(out.node_a, n);
  resize_large(out.node_b, n);
  return scatter(g.force_n, g.node_a.data(), g.node_b.data(), Columns(out), threads);
}

void sort_buckets(ForceSortedContacts& out, const std::vector<std::uint32_t>& bounds,
                  std::size_t first, std::size_t last, int threads) {
  const Columns col(out);
#pragma omp parallel num_threads(std::max(threads, 1))
  {
    std::vector<Record> scratch, scratch2;
#pragma omp for schedule(dynamic, 4)
    for (std::size_t q = first; q < last; ++q)
      sort_bucket(col, bounds[q], bounds[q + 1] - bounds[q], scratch, scratch2);
  }
}

ForceSortedContacts sort_contacts_by_force(const ContactGraph& g, int threads) {
  ForceSortedContacts out;
  const auto bounds = scatter_into_buckets(g, out, threads);
  sort_buckets(out, bounds, 0, bounds.size() - 1, threads);
  return out;
}

std::vector<std::uint32_t> order_by_force_descending(const std::vector<double>& force_n) {
  ForceSortedContacts out;  // without the contact ends
  resize_large(out.order, force_n.size());
  resize_large(out.key, force_n.size());
  const auto bounds = scatter(force_n, nullptr, nullptr, Columns(out), 1);
  sort_buckets(out, bounds, 0, bounds.size() - 1, 1);
  return std::move(out.order);
}

}  // namespace gouge::analysis
