// `gouge analyze RUN_DIR` on a run of breakable grains: fragments.csv and the fragment tables,
// the grains of detached particles from bond_breaks.h5; a run without bonds gets neither.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <fmt/format.h>

#include "analysis/run_analysis.h"
#include "bonded_lattice.h"
#include "io/bond_breaks_hdf5.h"
#include "io/snapshot_hdf5.h"
#include "network_builder.h"
#include "scratch_folder.h"

namespace gouge::analysis {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = testing::scratch_folder("gouge_fragments_", name);
  fs::create_directories(dir / "snapshots");
  return dir;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// A bonded lattice with a contact network (a column of contacts from wall to wall).
Snapshot bonded_snapshot(std::int64_t step, double intact) {
  return testing::bonded_column(step, intact, std::uint64_t(step), {});
}

TEST(FragmentRun, BondedRunGetsFragmentsCsvAndTables) {
  const fs::path run = scratch("bonded");
  const Snapshot a = bonded_snapshot(1000, 1.0), b = bonded_snapshot(2000, 0.6);
  write_snapshot_hdf5(run / "snapshots" / "snapshot_000000001000.h5", a);
  write_snapshot_hdf5(run / "snapshots" / "snapshot_000000002000.h5", b);
  // Every bond of the full lattice that the second snapshot lacks broke in between.
  std::vector<BondBreakRecord> breaks;
  std::set<std::pair<std::int64_t, std::int64_t>> kept;
  for (std::size_t k = 0; k < b.bonds.size(); ++k) kept.emplace(b.bonds.id_i[k], b.bonds.id_j[k]);
  for (std::size_t k = 0; k < a.bonds.size(); ++k)
    if (!kept.count({a.bonds.id_i[k], a.bonds.id_j[k]})) {
      BondBreakRecord r;
      r.step = 1500;
      r.id_i = a.bonds.id_i[k];
      r.id_j = a.bonds.id_j[k];
      r.grain = a.bonds.grain[k];
      r.mode = 1;
      breaks.push_back(r);
    }
  write_bond_breaks(run / "bond_breaks.h5", breaks);
  RunOptions options;
  options.threads = 2;
  const RunAnalysis result = analyze_run(run, options);
  ASSERT_EQ(result.snapshots.size(), 2u);
  ASSERT_TRUE(result.snapshots[0].fragments && result.snapshots[1].fragments);
  const FragmentSummary& whole = *result.snapshots[0].fragments;
  EXPECT_EQ(whole.fragments, 8u);  // 8 grains of 4^3, none broken
  EXPECT_EQ(whole.breakage.grains, 8u);
  EXPECT_EQ(whole.breakage.broken_grains, 0u);
  const FragmentSummary& broken = *result.snapshots[1].fragments;
  EXPECT_GT(broken.fragments, 8u);
  EXPECT_EQ(broken.gouge_particles, 512u);
  EXPECT_EQ(broken.breakage.grains, 8u);  // detached particles keep their grain (bond_breaks.h5)
  EXPECT_GT(broken.breakage.broken_grains, 0u);
  EXPECT_EQ(broken.breakage.splitting + broken.breakage.abrasion, broken.breakage.broken_grains);

  const auto csv = lines_of(run / "analysis" / "fragments.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0].substr(0, 36), "step,time_s,shear_strain,gouge_parti");
  EXPECT_EQ(csv[1].substr(0, 5), "1000,");
  EXPECT_NE(csv[2].find("snapshots/snapshot_000000002000.h5"), std::string::npos);
  const auto table = lines_of(run / "analysis" / "fragments" / "snapshot_000000002000.csv");
  EXPECT_EQ(table.size(), broken.fragments + 1);
  EXPECT_EQ(table[0].substr(0, 28), "rank,particles,volume_m3,dia");
  EXPECT_TRUE(fs::exists(run / "analysis" / "fragments" / "snapshot_000000001000.csv"));
  // The same bytes on one thread.
  const std::string first = [&] { std::ifstream in(run / "analysis" / "fragments.csv"); std::stringstream s; s << in.rdbuf(); return s.str(); }();
  options.threads = 1;
  analyze_run(run, options);
  std::ifstream again(run / "analysis" / "fragments.csv");
  std::stringstream second;
  second << again.rdbuf();
  EXPECT_EQ(second.str(), first);
}

// The fracture events of a run: every break in one event, and the splits the replay finds
// are the fragments gained between the two snapshots, which find_fragments counts on its own.
TEST(FragmentRun, FractureEventsSplitsAreTheFragmentsGained) {
  const fs::path run = scratch("events");
  const Snapshot a = bonded_snapshot(1000, 1.0), b = bonded_snapshot(2000, 0.5);
  write_snapshot_hdf5(run / "snapshots" / "snapshot_000000001000.h5", a);
  write_snapshot_hdf5(run / "snapshots" / "snapshot_000000002000.h5", b);
  std::set<std::pair<std::int64_t, std::int64_t>> kept;
  for (std::size_t k = 0; k < b.bonds.size(); ++k) kept.emplace(b.bonds.id_i[k], b.bonds.id_j[k]);
  std::vector<BondBreakRecord> breaks;
  std::int64_t step = 1001;
  std::size_t at_step = 0;
  const auto position = [&](std::int64_t id) { return a.particles.position_m[std::size_t(id)]; };
  for (std::size_t k = 0; k < a.bonds.size(); ++k)
    if (!kept.count({a.bonds.id_i[k], a.bonds.id_j[k]})) {
      BondBreakRecord r;
      r.step = step;
      if (++at_step % 4 == 0) ++step;  // four breaks a step, in step order
      r.id_i = a.bonds.id_i[k];
      r.id_j = a.bonds.id_j[k];
      r.grain = a.bonds.grain[k];
      r.bond_vector_m = minimum_image(a.box, position(r.id_i), position(r.id_j));
      r.midpoint_m = position(r.id_i) + 0.5 * r.bond_vector_m;
      r.mode = 1 + int(k % 2);
      r.elastic_energy_j = 1.0;
      breaks.push_back(r);
    }
  ASSERT_LT(step, 2000);
  write_bond_breaks(run / "bond_breaks.h5", breaks);
  // A time series in shear and an in-run series every 10 steps whose K+1 is its step / 10.
  std::string timeseries = "step,stage,shear_strain,friction\n", series = "step,time_s,shear_strain,K_plus_1\n";
  for (int k = 100; k <= 200; ++k) {
    timeseries += fmt::format("{},shear,{},0.5\n", 10 * k, 1e-3 * k);
    series += fmt::format("{},0,{},{}\n", 10 * k, 1e-3 * k, k);
  }
  std::ofstream(run / "timeseries.csv") << timeseries;
  std::ofstream(run / "analysis_series.csv") << series;
  RunOptions options;
  options.fracture_events.max_gap_steps = 0;  // only breaks of the same step join
  const RunAnalysis result = analyze_run(run, options);
  ASSERT_TRUE(result.fracture_events);
  const FractureSummary& f = *result.fracture_events;
  EXPECT_EQ(f.breaks, breaks.size());
  EXPECT_GT(f.events, 1u);
  EXPECT_EQ(f.unplaced_events, 0u);
  const auto events = lines_of(run / "analysis" / "fracture_events.csv");
  ASSERT_EQ(events.size(), f.events + 1);
  EXPECT_EQ(events[0].substr(0, 30), "event,first_step,last_step,tim");
  // Columns: breaks is the 10th, energy the 15th, splits the 16th.
  std::size_t break_sum = 0, split_sum = 0;
  double energy = 0;
  for (std::size_t k = 1; k < events.size(); ++k) {
    std::vector<std::string> cells;
    std::stringstream line(events[k]);
    for (std::string c; std::getline(line, c, ',');) cells.push_back(c);
    ASSERT_GE(cells.size(), 16u);
    break_sum += std::stoul(cells[9]);
    energy += std::stod(cells[14]);
    split_sum += std::stoul(cells[15]);
  }
  EXPECT_EQ(break_sum, breaks.size());
  EXPECT_DOUBLE_EQ(energy, double(breaks.size()));
  const std::size_t gained = result.snapshots[1].fragments->fragments - result.snapshots[0].fragments->fragments;
  EXPECT_GT(gained, 0u);
  EXPECT_EQ(split_sum, gained);
  // The network around each split: every splitting event, its samples the nearest outside it.
  ASSERT_TRUE(f.has_series);
  const auto networks = lines_of(run / "analysis" / "fracture_networks.csv");
  ASSERT_EQ(networks.size(), f.splitting_events + 1);
  EXPECT_EQ(networks[0], "event,first_step,last_step,stage,splits,breaks,step_before,step_after,K_plus_1_before,K_plus_1_after");
  for (std::size_t k = 1; k < networks.size(); ++k) {
    std::vector<std::string> c;
    std::stringstream line(networks[k]);
    for (std::string x; std::getline(line, x, ',');) c.push_back(x);
    ASSERT_EQ(c.size(), 10u);
    const long first = std::stol(c[1]), last = std::stol(c[2]), before = std::stol(c[6]), after = std::stol(c[7]);
    EXPECT_EQ(c[3], "shear");
    EXPECT_EQ(before, (first - 1) / 10 * 10);  // the last sample before the first break
    EXPECT_EQ(after, (last / 10 + 1) * 10);    // the first after the last
    EXPECT_EQ(std::stol(c[8]), before / 10);
    EXPECT_EQ(std::stol(c[9]), after / 10);
  }
  ASSERT_EQ(f.network_changes.size(), 1u);
  EXPECT_EQ(f.network_changes[0].rises, f.splitting_events);  // K+1 grows with the step
  const auto summary = lines_of(run / "analysis" / "fracture_summary.csv");
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[1].substr(0, std::to_string(breaks.size()).size() + 1), std::to_string(breaks.size()) + ",");
}

TEST(FragmentRun, RunWithoutBondsGetsNoFragmentFiles) {
  const fs::path run = scratch("plain");
  Snapshot s = bonded_snapshot(1000, 1.0);
  s.bonds = {};
  write_snapshot_hdf5(run / "snapshots" / "snapshot_000000001000.h5", s);
  const RunAnalysis result = analyze_run(run, RunOptions{});
  EXPECT_FALSE(result.snapshots[0].fragments);
  EXPECT_FALSE(fs::exists(run / "analysis" / "fragments.csv"));
  EXPECT_FALSE(fs::exists(run / "analysis" / "fragments"));
  EXPECT_FALSE(result.fracture_events);
  EXPECT_FALSE(fs::exists(run / "analysis" / "fracture_events.csv"));
}

}  // namespace
}  // namespace gouge::analysis
