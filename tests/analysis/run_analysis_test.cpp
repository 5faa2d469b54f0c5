#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/correlation.h"
#include "analysis/run_analysis.h"
#include "core/error.h"
#include "io/snapshot_hdf5.h"
#include "network_builder.h"
#include "scratch_folder.h"

namespace gouge::analysis {
namespace {

namespace fs = std::filesystem;
using testing::NetworkBuilder;

fs::path scratch(const std::string& name) { return testing::scratch_folder("gouge_analysis_", name); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A chain of `length` gouge particles between the walls whose weakest link is `weakest`.
Snapshot chain_snapshot(std::int64_t step, int length, double weakest) {
  NetworkBuilder b({10, 4, 10});
  b.snapshot.step = step;
  b.snapshot.shear_strain = 0.01 * double(step) / 1000.0;
  std::vector<std::int64_t> ids;
  for (int k = 0; k < length; ++k) ids.push_back(b.particle({5, 2, 1.0 + 8.0 * k / length}));
  b.contact(ids[0], wall_id::bottom, 10.0);
  for (int k = 0; k + 1 < length; ++k) b.contact(ids[k], ids[k + 1], k == length / 2 ? weakest : 8.0);
  b.contact(ids.back(), wall_id::top, 10.0);
  const auto loose = b.particle({1, 2, 5});
  b.contact(loose, ids[1], 0.5);
  return b.snapshot;
}

TEST(RunAnalysis, RunFolderGivesEveryFileWithKnownNumbers) {
  const fs::path run = scratch("run");
  fs::create_directories(run / "snapshots");
  const int lengths[] = {3, 5, 7, 9, 4};
  const double weakest[] = {6.0, 5.0, 4.0, 3.0, 5.5};
  for (int k = 0; k < 5; ++k)
    write_snapshot_hdf5(run / "snapshots" / fmt::format("snapshot_{:012d}.h5", (k + 1) * 1000),
                        chain_snapshot((k + 1) * 1000, lengths[k], weakest[k]));
  std::ofstream(run / "timeseries.csv")
      << "step,time_s,stage,shear_strain,friction,friction_top,friction_bottom\n"
      << "0,0,compaction,0,0.1,0.1,0.1\n"
      << "990,1,shear,0.01,0.40,0.4,0.4\n2010,2,shear,0.02,0.38,0.38,0.38\n"
      << "3000,3,shear,0.03,0.36,0.36,0.36\n4000,4,shear,0.03,0.34,0.34,0.34\n"
      << "5001,5,shear,0.05,0.39,0.39,0.39\n";
  RunOptions options;
  options.threads = 2;
  const RunAnalysis result = analyze_run(run, options);
  ASSERT_EQ(result.snapshots.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    const auto& a = result.snapshots[k].analysis;
    EXPECT_EQ(a.step, (k + 1) * 1000);
    EXPECT_DOUBLE_EQ(a.sweep.F_c, weakest[k]);
    EXPECT_EQ(a.sweep.K_plus_1(), std::uint32_t(lengths[k]));
  }
  EXPECT_EQ(result.snapshots[1].timeseries->step, 2010);  // nearest by step
  EXPECT_DOUBLE_EQ(result.snapshots[1].timeseries->friction, 0.38);

  const fs::path out = run / "analysis";
  for (const char* f : {"per_snapshot.csv", "snapshots.jsonl", "summary_table2.csv",
                        "summary_table2.md", "correlations.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // per_snapshot.csv: a header and 5 rows; K_plus_1 column holds the chain lengths.
  std::istringstream csv(slurp(out / "per_snapshot.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto col = std::find(header.begin(), header.end(), "K_plus_1") - header.begin();
  ASSERT_LT(std::size_t(col), header.size());
  EXPECT_NE(std::find(header.begin(), header.end(), "spanning_clusters_0.9Fc"), header.end());
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    for (std::stringstream c(line); std::getline(c, line, ',');) cells.push_back(line);
    ASSERT_EQ(cells.size(), header.size());
    EXPECT_EQ(cells[std::size_t(col)], std::to_string(lengths[rows]));
    ++rows;
  }
  EXPECT_EQ(rows, 5);
  // snapshots.jsonl: 5 objects with the contract's keys.
  std::istringstream jsonl(slurp(out / "snapshots.jsonl"));
  int objects = 0;
  while (std::getline(jsonl, line)) {
    const auto j = nlohmann::json::parse(line);
    for (const char* key : {"F_mean", "F_max", "F_c", "F_c_rel", "K_plus_1", "spanning_clusters_at_F_c",
                            "n_contacts", "n_particles", "percolation_curve", "thresholds", "orientation"})
      EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["K_plus_1"], lengths[objects]);
    EXPECT_EQ(j["percolation_curve"]["F_t"].size(), 401u);
    ++objects;
  }
  EXPECT_EQ(objects, 5);
  // The network file: labels per threshold; the chain's contacts are spanning label 0 at 1Fc.
  const auto net = nlohmann::json::parse(slurp(out / "network" / "snapshot_000000004000.json"));
  EXPECT_EQ(net["format"], "gouge-network");
  const auto& contacts = net["contacts"];
  const std::size_t n = contacts["F"].size();
  EXPECT_EQ(n, 10u);  // 2 wall contacts + 8 links; the 0.5 N one is below 0.5 F_c
  EXPECT_EQ(contacts["p0"].size(), 3 * n);
  ASSERT_EQ(contacts["labels"].size(), net["thresholds"].size());
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(contacts["labels"][0][k], 0);
  // Table 2: 5 snapshots, K+1 mean 5.6.
  const std::string table = slurp(out / "summary_table2.csv");
  EXPECT_NE(table.find("run,5,1000,"), std::string::npos) << table;
  EXPECT_NEAR(result.table2.Kp1_mean, 5.6, 1e-12);
  EXPECT_NEAR(result.table2.Fc_abs_mean, 4.7, 1e-12);
  // correlations.csv: 5 metrics x 7 lags x 2 methods.
  const std::string corr = slurp(out / "correlations.csv");
  EXPECT_EQ(std::count(corr.begin(), corr.end(), '\n'), 1 + 5 * 7 * 2);
  // friction_drops.csv: friction 0.40, 0.38, 0.36, 0.34, 0.39 drops three times; K+1 (3, 5, 7,
  // 9, 4) rises at each, F_c (6, 5, 4, 3, 5.5) falls at each: a 3-0 split, p = 2 / 2^3.
  const std::string drops = slurp(out / "friction_drops.csv");
  EXPECT_NE(drops.find("\nF_c,3,0,3,0.25,4,"), std::string::npos) << drops;
  EXPECT_NE(drops.find("\nK_plus_1,3,3,0,0.25,4,"), std::string::npos) << drops;
  ASSERT_EQ(result.friction_drops.size(), 3u);
  EXPECT_GT(result.friction_drops[0].increments.r, 0.9);  // d F_c = -1,-1,-1,+2.5 with d mu
  // Same output for one thread.
  const std::string jsonl_two_threads = slurp(out / "snapshots.jsonl");
  options.threads = 1;
  analyze_run(run, options);
  EXPECT_EQ(slurp(out / "snapshots.jsonl"), jsonl_two_threads);
}

// The snapshot gouge writes when compaction ends is at strain 0, where the nearest row of
// timeseries.csv may already say "shear" (with output.snapshot_every_strain): it is not one of
// Table 2's shear-stage snapshots.
TEST(RunAnalysis, TheCompactionEndSnapshotIsLeftOutOfTable2) {
  const fs::path run = scratch("compaction_end");
  fs::create_directories(run / "snapshots");
  for (int k = 0; k < 3; ++k) {
    Snapshot s = chain_snapshot(k * 1000, 5, 4.0);
    s.source = "gouge";  // (another code's snapshot at strain 0 may be of its shear stage)
    write_snapshot_hdf5(run / "snapshots" / fmt::format("snapshot_{:012d}.h5", k * 1000), s);
  }
  std::ofstream(run / "timeseries.csv") << "step,time_s,stage,shear_strain,friction,friction_top,friction_bottom\n"
                                        << "0,0,shear,0,0.1,0.1,0.1\n1000,1,shear,0.01,0.40,0.4,0.4\n"
                                        << "2000,2,shear,0.02,0.38,0.38,0.38\n";
  const RunAnalysis result = analyze_run(run, RunOptions{});
  ASSERT_EQ(result.snapshots.size(), 3u);
  EXPECT_FALSE(result.snapshots[0].selected);
  EXPECT_TRUE(result.snapshots[1].selected);
  EXPECT_TRUE(result.snapshots[2].selected);
}

TEST(RunAnalysis, BadSnapshotIsNamedInTheError) {
  const fs::path run = scratch("bad");
  fs::create_directories(run / "snapshots");
  write_snapshot_hdf5(run / "snapshots" / "snapshot_000000000001.h5", chain_snapshot(1, 3, 1.0));
  std::ofstream(run / "snapshots" / "snapshot_000000000002.h5") << "garbage";
  try {
    analyze_run(run, RunOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("snapshot_000000000002.h5"), std::string::npos) << e.what();
  }
}

TEST(RunAnalysis, MalformedTimeseriesNamesFileLineAndColumn) {
  const fs::path dir = scratch("ts");
  std::ofstream(dir / "timeseries.csv") << "step,friction\n1,0.3\n2,abc\n";
  try {
    FrictionSeries::read(dir / "timeseries.csv");
    FAIL();
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("timeseries.csv:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("friction"), std::string::npos) << msg;
  }
}

TEST(RunAnalysis, TimeseriesNeedsIntegerStepsAndSkipsARowBeingWritten) {
  std::istringstream live("step,stage,friction\n20,shear,0.5\n10,compaction,0.1\n30,shear,0.");
  const FrictionSeries t = FrictionSeries::read(live, "live.csv");
  EXPECT_EQ(t.size(), 2u);  // the torn last row is not one
  EXPECT_TRUE(t.has_stage());
  EXPECT_EQ(t.nearest(12)->stage, "compaction");
  EXPECT_EQ(t.nearest(29)->step, 20);
  EXPECT_DOUBLE_EQ(t.nearest(29)->friction, 0.5);
  EXPECT_TRUE(std::isnan(t.nearest(29)->shear_strain));  // no such column
  for (const char* text : {"step,friction\n1,0.3\n2.5,0.3\n", "step,friction\n1,0.3\n,0.3\n"}) {
    std::istringstream in(text);
    try {
      FrictionSeries::read(in, "ts.csv");
      FAIL() << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("ts.csv:3: column 'step'"), std::string::npos) << e.what();
    }
  }
  std::istringstream no_step("time_s,friction\n1,0.3\n");
  EXPECT_THROW(FrictionSeries::read(no_step, "ts.csv"), Error);
}

TEST(Correlation, PValuesMatchClosedFormsOfStudentT) {
  // One degree of freedom is the Cauchy distribution, two have a closed form too.
  for (double t : {0.1, 1.0, 3.0, 20.0}) {
    EXPECT_NEAR(student_t_two_sided_p(t, 1), 1.0 - 2.0 / M_PI * std::atan(t), 1e-12);
    EXPECT_NEAR(student_t_two_sided_p(t, 2), 1.0 - t / std::sqrt(2.0 + t * t), 1e-12);
  }
  // Large dof tends to the normal: p(1.959964) = 0.05.
  EXPECT_NEAR(student_t_two_sided_p(1.959964, 1e6), 0.05, 1e-5);
}

TEST(Correlation, PearsonAndSpearmanOfKnownSeries) {
  const std::vector<double> x{1, 2, 3, 4, 5}, y{2, 4, 6, 8, 10}, z{1, 8, 27, 64, 125};
  EXPECT_NEAR(pearson(x, y).r, 1.0, 1e-15);
  EXPECT_NEAR(spearman(x, z).r, 1.0, 1e-15);  // monotone: rank correlation 1
  EXPECT_LT(pearson(x, z).r, 0.99);
  // r = 0.8 with n = 5: t = 0.8 sqrt(3 / 0.36); p from the closed form check above.
  const std::vector<double> a{1, 2, 3, 4, 5}, b{1, 3, 2, 5, 4};
  EXPECT_NEAR(pearson(a, b).r, 0.8, 1e-12);
  EXPECT_NEAR(pearson(a, b).p_value, 0.10409, 1e-4);
  EXPECT_EQ(ranks({3, 1, 3, 2}), (std::vector<double>{3.5, 1, 3.5, 2}));
  EXPECT_TRUE(std::isnan(pearson({1, 1, 1}, {1, 2, 3}).r));
  EXPECT_EQ(pearson({1, NAN, 3, 4}, {1, 2, 3, 5}).n, 3u);
}

TEST(AnalyzeCommand, JsonForASnapshotFileHasTheDocumentedKeys) {
  const fs::path dir = scratch("cli");
  write_snapshot_hdf5(dir / "s.h5", chain_snapshot(7, 6, 2.5));
  const std::string cmd = std::string(GOUGE_BINARY) + " analyze --json -t 0.8Fc " + (dir / "s.h5").string();
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  ASSERT_EQ(pclose(pipe), 0);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["K_plus_1"], 6);
  EXPECT_DOUBLE_EQ(j["F_c"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(j["F_c_rel"].get<double>(), 0.25);
  EXPECT_EQ(j["spanning_clusters_at_F_c"], 1);
  EXPECT_EQ(j["thresholds"].size(), 2u);
  EXPECT_EQ(j["thresholds"][1]["name"], "0.8Fc");
}

TEST(AnalyzeCommand, BadThresholdIsAnErrorNamingIt) {
  const std::string cmd = std::string(GOUGE_BINARY) + " analyze -t 0.9fc nowhere.h5 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  EXPECT_NE(pclose(pipe), 0);
  EXPECT_NE(out.find("0.9fc"), std::string::npos) << out;
}

}  // namespace
}  // namespace gouge::analysis
