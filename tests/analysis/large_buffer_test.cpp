// The large-array helpers must give exactly what the vector calls they stand for give.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "core/large_buffer.h"

namespace gouge {
namespace {

TEST(LargeBuffer, ResizeReserveAssignAndReleaseKeepVectorSemantics) {
  // 3 M elements: above 2 MiB, where huge pages are asked for.
  constexpr std::size_t n = 3'000'000;
  std::vector<std::uint32_t> v(1000);
  std::iota(v.begin(), v.end(), 5u);
  reserve_large(v, n);
  ASSERT_GE(v.capacity(), n);
  ASSERT_EQ(v.size(), 1000u);
  for (std::size_t k = 0; k < v.size(); ++k) ASSERT_EQ(v[k], 5u + k);
  resize_large(v, n);
  ASSERT_EQ(v.size(), n);
  for (std::size_t k = 0; k < 1000; ++k) ASSERT_EQ(v[k], 5u + k);
  for (std::size_t k = 1000; k < n; ++k) ASSERT_EQ(v[k], 0u);
  std::vector<std::int32_t> w{1, 2, 3};
  assign_large(w, n, -1);
  ASSERT_EQ(w.size(), n);
  for (std::int32_t x : w) ASSERT_EQ(x, -1);
  assign_large(w, 2, 7);  // smaller: no new memory, the same contents as assign
  EXPECT_EQ(w, (std::vector<std::int32_t>{7, 7}));
  release_memory(w);
  EXPECT_TRUE(w.empty());
  EXPECT_EQ(w.capacity(), 0u);
  std::vector<double> empty;
  resize_large(empty, 0);
  EXPECT_TRUE(empty.empty());
}

}  // namespace
}  // namespace gouge
