// The fast sweep (bucketed radix sort with the contact ends gathered, packed union-find with
// prefetch) against the slow path (stable comparison sort, plain union-find through the order)
// on networks of a million contacts, bit for bit in every output of the sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "analysis/force_order.h"
#include "analysis/percolation_sweep.h"
#include "lattice_network.h"
#include "reference_sweep.h"

namespace gouge::analysis {
namespace {

void expect_agreement(const ContactGraph& g) {
  const ForceSortedContacts sorted = sort_contacts_by_force(g);
  std::vector<std::uint32_t> want(g.size());
  std::iota(want.begin(), want.end(), 0u);
  std::stable_sort(want.begin(), want.end(),
                   [&](std::uint32_t x, std::uint32_t y) { return g.force_n[x] > g.force_n[y]; });
  // Zeros: +0.0 and -0.0 compare equal, so both sorts keep them by index.
  ASSERT_EQ(sorted.order, want);
  for (std::size_t k = 0; k < g.size(); ++k) {
    ASSERT_EQ(sorted.node_a[k], g.node_a[want[k]]) << k;
    ASSERT_EQ(sorted.node_b[k], g.node_b[want[k]]) << k;
  }
  const ForceSortedContacts two_threads = sort_contacts_by_force(g, 2);
  ASSERT_EQ(two_threads.order, want);
  ASSERT_EQ(two_threads.key, sorted.key);
  ASSERT_EQ(two_threads.node_a, sorted.node_a);
  ASSERT_EQ(two_threads.node_b, sorted.node_b);
  const PercolationSweep fast = percolation_sweep(g, sorted);
  const PercolationSweep slow = testing::reference_sweep(g);
  ASSERT_TRUE(slow.percolates());
  EXPECT_GT(slow.curve.size(), 100u);
  EXPECT_EQ(fast.F_c, slow.F_c);
  EXPECT_EQ(fast.spanning_sizes_at_F_c, slow.spanning_sizes_at_F_c);
  EXPECT_EQ(fast.curve.size(), slow.curve.size());
  EXPECT_EQ(fast.events.size(), slow.events.size());
  EXPECT_TRUE(testing::same_sweep(fast, slow));
  for (int threads : {1, 2}) {
    ForceSortedContacts resorted;
    EXPECT_TRUE(testing::same_sweep(sort_and_sweep(g, resorted, threads), slow)) << threads;
    EXPECT_EQ(resorted.order, want) << threads;
  }
  // Asked for two threads inside a parallel region (as when snapshots run in parallel), the
  // runtime gives one: the blocks of the scatter must still all be done.
  std::vector<PercolationSweep> nested(2);
#pragma omp parallel for num_threads(2)
  for (int t = 0; t < 2; ++t) {
    ForceSortedContacts resorted;
    nested[std::size_t(t)] = sort_and_sweep(g, resorted, 2);
  }
  for (const PercolationSweep& sweep : nested) EXPECT_TRUE(testing::same_sweep(sweep, slow));
}

TEST(SweepAgreement, MillionContactLatticeWithDistinctForces) {
  expect_agreement(testing::lattice_network(1'000'000));
}

TEST(SweepAgreement, MillionContactLatticeWithTiesAndSignedZeros) {
  const ContactGraph g = testing::lattice_network(1'000'000, 0.01);
  std::size_t negative_zeros = 0;
  for (double F : g.force_n) negative_zeros += F == 0.0 && std::signbit(F);
  ASSERT_GT(negative_zeros, 1000u);
  expect_agreement(g);
}

// The sort key drops the sign of F: a group of zero forces must still report the force of its
// first contact, -0.0 here, as the slow path does.
TEST(SweepAgreement, NegativeZeroAtFcKeepsItsSign) {
  ContactGraph g;
  g.n_nodes = 2;
  auto add = [&](std::uint32_t a, std::uint32_t b, double F) {
    g.node_a.push_back(a);
    g.node_b.push_back(b);
    g.force_n.push_back(F);
  };
  add(0, 1, -0.0);
  add(0, top_boundary, 2.0);
  add(1, bottom_boundary, 0.0);
  const PercolationSweep fast = percolation_sweep(g, sort_contacts_by_force(g));
  ASSERT_TRUE(fast.percolates());
  EXPECT_TRUE(std::signbit(fast.F_c));
  EXPECT_TRUE(testing::same_sweep(fast, testing::reference_sweep(g)));
}

}  // namespace
}  // namespace gouge::analysis
