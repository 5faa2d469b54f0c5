// `gouge analyze RUN_DIR` with --network-level: analysis/network_levels.csv on a bonded lattice
// with a known column of contacts (K+1 counted by hand at each level), the snapshots.jsonl
// objects, and no such file without the option.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/run_analysis.h"
#include "bonded_lattice.h"
#include "io/snapshot_hdf5.h"
#include "scratch_folder.h"

namespace gouge::analysis {
namespace {

namespace fs = std::filesystem;

// 8^3 particles in 8 whole grains of 4^3 (every bond intact), each bond loaded with 2 N; the
// column of 1 N contacts from wall to wall of testing::bonded_column.
Snapshot column_snapshot(std::int64_t step) { return testing::bonded_column(step, 1.0, 7, {0, 0, 2}); }

std::vector<std::vector<std::string>> csv_rows(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    out.push_back(cells);
  }
  return out;
}

TEST(NetworkLevelRun, EveryLevelIsARowOfNetworkLevelsCsv) {
  const fs::path run = testing::scratch_folder("gouge_levels_", "bonded");
  fs::create_directories(run / "snapshots");
  write_snapshot_hdf5(run / "snapshots" / "snapshot_000000001000.h5", column_snapshot(1000));
  RunOptions options;
  options.threads = 1;
  options.network_levels = {NetworkLevel::contacts, NetworkLevel::particles, NetworkLevel::fragments};
  const RunAnalysis result = analyze_run(run, options);
  ASSERT_EQ(result.snapshots.size(), 1u);
  ASSERT_EQ(result.snapshots[0].levels.size(), 3u);

  const auto rows = csv_rows(run / "analysis" / "network_levels.csv");
  ASSERT_EQ(rows.size(), 4u);
  const auto& header = rows[0];
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return std::size_t(it - header.begin());
  };
  EXPECT_EQ(header.front(), "step");
  EXPECT_EQ(header.back(), "file");
  for (std::size_t r = 1; r < rows.size(); ++r) ASSERT_EQ(rows[r].size(), header.size()) << r;
  const std::size_t level = column("level"), fc = column("F_c"), kp1 = column("K_plus_1"),
                    particles = column("K_plus_1_particles"), nodes = column("n_nodes"),
                    bonds = column("bond_edges"), inside = column("internal_contacts");
  // contacts: the column of 8 particles; F_c the column's 1 N.
  EXPECT_EQ(rows[1][level], "contacts");
  EXPECT_EQ(rows[1][fc], "1");
  EXPECT_EQ(rows[1][kp1], "8");
  EXPECT_EQ(rows[1][nodes], "512");
  // particles: the bonds (2 N) join the column's two grains whole: 2 x 64 particles.
  EXPECT_EQ(rows[2][level], "particles");
  EXPECT_EQ(rows[2][fc], "1");
  EXPECT_EQ(rows[2][kp1], "128");
  EXPECT_EQ(rows[2][bonds], std::to_string(column_snapshot(1000).bonds.size()));
  // fragments: 8 grains; the column is the two of them (128 particles); the 6 contacts of the
  // column inside a grain are no edge.
  EXPECT_EQ(rows[3][level], "fragments");
  EXPECT_EQ(rows[3][nodes], "8");
  EXPECT_EQ(rows[3][fc], "1");
  EXPECT_EQ(rows[3][kp1], "2");
  EXPECT_EQ(rows[3][particles], "128");
  EXPECT_EQ(rows[3][inside], "6");
  EXPECT_EQ(rows[3].back(), "snapshots/snapshot_000000001000.h5");

  std::ifstream jsonl(run / "analysis" / "snapshots.jsonl");
  std::string line;
  std::getline(jsonl, line);
  const auto j = nlohmann::json::parse(line);
  ASSERT_EQ(j.at("network_levels").size(), 3u);
  EXPECT_EQ(j["network_levels"][2]["level"], "fragments");
  EXPECT_EQ(j["network_levels"][2]["K_plus_1_particles"], 128);
  EXPECT_EQ(j["network_levels"][1]["K_plus_1"], 128);
}

TEST(NetworkLevelRun, NoOptionNoFile) {
  const fs::path run = testing::scratch_folder("gouge_levels_", "plain");
  fs::create_directories(run / "snapshots");
  write_snapshot_hdf5(run / "snapshots" / "snapshot_000000001000.h5", column_snapshot(1000));
  RunOptions options;
  options.threads = 1;
  const RunAnalysis result = analyze_run(run, options);
  EXPECT_TRUE(result.snapshots[0].levels.empty());
  EXPECT_FALSE(fs::exists(run / "analysis" / "network_levels.csv"));
  std::ifstream jsonl(run / "analysis" / "snapshots.jsonl");
  std::string line;
  std::getline(jsonl, line);
  EXPECT_FALSE(nlohmann::json::parse(line).contains("network_levels"));
}

}  // namespace
}  // namespace gouge::analysis
