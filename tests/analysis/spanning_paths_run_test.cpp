// Chain length, backbone and dangling of the K+1 cluster through a run folder: the columns of
// per_snapshot.csv and Table 2 (summary_table2.csv), worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "analysis/run_analysis.h"
#include "io/snapshot_hdf5.h"
#include "network_builder.h"
#include "scratch_folder.h"

namespace gouge::analysis {
namespace {

// A chain of `length` particles between the walls with a side branch of `branch` particles
// hanging from its second particle, every contact as strong as the wall contacts.
Snapshot chain_with_branch(std::int64_t step, int length, int branch) {
  testing::NetworkBuilder b({10, 4, 10});
  b.snapshot.step = step;
  b.snapshot.shear_strain = 0.001 * double(step);
  std::vector<std::int64_t> chain, side;
  for (int k = 0; k < length; ++k) chain.push_back(b.particle({5, 2, 1.0 + 8.0 * k / length}));
  for (int k = 0; k < branch; ++k) side.push_back(b.particle({6.0 + 0.5 * k, 2, 2}));
  b.contact(chain.front(), wall_id::bottom, 4.0);
  b.contact(chain.back(), wall_id::top, 4.0);
  for (int k = 0; k + 1 < length; ++k) b.contact(chain[k], chain[k + 1], 5.0);
  for (int k = 0; k < branch; ++k) b.contact(k == 0 ? chain[1] : side[k - 1], side[k], 6.0);
  return b.snapshot;
}

// per_snapshot.csv's cells by column name, one map per row.
std::vector<std::map<std::string, std::string>> csv_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream c(line);
    for (std::string cell; std::getline(c, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k) row[header[k]] = cells[k];
    rows.push_back(row);
  }
  return rows;
}

// Three snapshots (chain, branch) = (3, 2), (5, 0), (4, 3) through a run folder: the columns of
// per_snapshot.csv and the Table-2 means and standard deviations, worked out by hand.
TEST(SpanningPaths, RunFilesCarryThemPerSnapshotAndInTable2) {
  const auto run = testing::scratch_folder("gouge_spanning_paths_", "run");
  std::filesystem::create_directories(run / "snapshots");
  const int length[] = {3, 5, 4}, branch[] = {2, 0, 3};
  for (int k = 0; k < 3; ++k)
    write_snapshot_hdf5(run / "snapshots" / fmt::format("snapshot_{:012d}.h5", (k + 1) * 100),
                        chain_with_branch((k + 1) * 100, length[k], branch[k]));
  RunOptions options;
  options.threads = 1;
  const RunAnalysis result = analyze_run(run, options);
  const auto rows = csv_rows(run / "analysis" / "per_snapshot.csv");
  ASSERT_EQ(rows.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(rows[k].at("K_plus_1"), std::to_string(length[k] + branch[k]));
    EXPECT_EQ(rows[k].at("chain_length"), std::to_string(length[k]));
    EXPECT_EQ(rows[k].at("backbone"), std::to_string(length[k]));
    EXPECT_EQ(rows[k].at("dangling"), std::to_string(branch[k]));
  }
  const Table2Row& t = result.table2;
  EXPECT_DOUBLE_EQ(t.chain_length_mean, 4.0);  // 3, 5, 4
  EXPECT_DOUBLE_EQ(t.chain_length_std, 1.0);
  EXPECT_DOUBLE_EQ(t.backbone_mean, 4.0);
  EXPECT_DOUBLE_EQ(t.dangling_mean, 5.0 / 3.0);  // 2, 0, 3
  EXPECT_NEAR(t.dangling_std, std::sqrt(7.0 / 3.0), 1e-12);
  const auto table = csv_rows(run / "analysis" / "summary_table2.csv");
  ASSERT_EQ(table.size(), 1u);
  EXPECT_EQ(table[0].at("chain_length_mean"), "4");
  EXPECT_EQ(table[0].at("backbone_std"), "1");
  EXPECT_EQ(table[0].at("dangling_mean"), "1.666666667");
}

}  // namespace
}  // namespace gouge::analysis
