// gouge bench --sizes: the copies a size asks for, and the table's bytes per particle and
// throughput over the smallest cell (hand-picked numbers with known quotients).
#include <gtest/gtest.h>

#include "bench/size_scaling.h"
#include "core/error.h"

namespace gouge::bench {
namespace {

TEST(CellSizes, RoundToTheNearestWholeNumberOfCopies) {
  // The default cell: 4800 grains, 5280 particles with the plates.
  const auto s = cell_sizes({5000, 50000, 500000, 100, 7200}, 4800, 5280);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[0].copies, 1);
  EXPECT_EQ(s[0].grains, 4800);
  EXPECT_EQ(s[1].copies, 10);  // 10.4
  EXPECT_EQ(s[1].particles, 52800);
  EXPECT_EQ(s[2].copies, 104);  // 104.2
  EXPECT_EQ(s[2].grains, 499200);
  EXPECT_EQ(s[2].particles, 549120);
  EXPECT_EQ(s[3].copies, 1);  // at least one
  EXPECT_EQ(s[4].copies, 2);  // 1.5 rounds up
  EXPECT_EQ(s[4].asked_grains, 7200);
  EXPECT_THROW(cell_sizes({0}, 4800, 5280), Error);
}

ThroughputSample sample(double rate, std::int64_t rss) {
  ThroughputSample s;
  s.particle_steps_per_second = rate;
  s.peak_rss_bytes = rss;
  return s;
}

TEST(SizeTable, BytesPerParticleAndThroughputOverTheSmallestCell) {
  // 5280 particles at 8e6 with 52.8 MB; 52800 at 7e6 with 105.6 MB: 10000 and 2000 bytes per
  // particle, 0.875 of the smallest's throughput.
  const auto sizes = cell_sizes({5000, 50000}, 4800, 5280);
  std::vector<SizeSeries> series{
      {sizes[0], {"gouge", "0.1.0", 1, {sample(8e6, 52800000)}, "", WorkerKind::threads}},
      {sizes[1], {"gouge", "0.1.0", 1, {sample(7e6, 105600000), sample(6e6, 1), sample(7.5e6, 2)}, "",
                  WorkerKind::threads}},
  };
  const std::string table = size_table(series);
  EXPECT_NE(table.find("10000"), std::string::npos) << table;
  EXPECT_NE(table.find("2000"), std::string::npos) << table;
  EXPECT_NE(table.find("0.88"), std::string::npos) << table;
  const auto json = to_json(series);
  EXPECT_DOUBLE_EQ(json[0]["bytes_per_particle"].get<double>(), 10000.0);
  EXPECT_DOUBLE_EQ(json[1]["bytes_per_particle"].get<double>(), 2000.0);
  EXPECT_DOUBLE_EQ(json[0]["throughput_over_smallest"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(json[1]["throughput_over_smallest"].get<double>(), 7e6 / 8e6);
  EXPECT_EQ(json[1]["copies"], 10);
}

}  // namespace
}  // namespace gouge::bench
